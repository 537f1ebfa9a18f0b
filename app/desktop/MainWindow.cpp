#include "MainWindow.h"

#include "Document.h"
#include "ForceListWidget.h"
#include "ObjectsDock.h"
#include "ParamEditor.h"
#include "ParamForm.h"
#include "PluginsDialog.h"
#include "SimulationController.h"
#include "SimulationSchema.h"
#include "TimelineDock.h"
#include "Viewport.h"

#include "params/ParamPath.h"
#include "plugin/PluginRegistry.h"
#include "scene/SceneDescription.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTextEdit>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QWindow>

#include <algorithm>
#include <array>

namespace telar::desktop {

bool showsRecording(const TimelineDock* timeline); // MainWindowTimeline.cpp
FramePtr recordingFrame(const TimelineDock* timeline);

namespace {
constexpr int kMaxRecent = 8;
const char* kRecentKey = "recentFiles";

QString fileFilter() {
    return QCoreApplication::translate("MainWindow", "Telar scenes (*.telar);;All files (*)");
}

/// Undo or redo, as the platform spells them (and Ctrl+Y).
bool isUndoRedoKey(const QKeySequence& key) {
    for (const auto which : {QKeySequence::Undo, QKeySequence::Redo})
        for (const QKeySequence& k : QKeySequence::keyBindings(which))
            if (k == key)
                return true;
    return key == QKeySequence(Qt::CTRL | Qt::Key_Y);
}

/// Keys typed into a text field belong to it, not to the scene.
bool focusIsTextInput() {
    QWidget* w = QApplication::focusWidget();
    return qobject_cast<QLineEdit*>(w) || qobject_cast<QAbstractSpinBox*>(w) ||
           qobject_cast<QTextEdit*>(w);
}
} // namespace

MainWindow::MainWindow(const PluginRegistry& registry, QWidget* parent)
    : QMainWindow(parent), registry_(registry) {
    setObjectName(QStringLiteral("MainWindow"));
    doc_ = new Document(registry_, this);
    sim_ = new SimulationController(registry_, this);
    viewport_ = new Viewport(this);
    viewport_->setFrameSource([sim = sim_] { return sim->latestFrame(); });
    setCentralWidget(viewport_);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    createActions();
    createDocks();
    createTimeline(); // before the menus: its docks go into View
    createMenus();
    addTimelineMenus();
    createStatusBar();

    connect(doc_, &Document::descriptionReplaced, this, [this] {
        updateForceMarkers();
        objects_->refresh();
        rebuildSceneForm();
        simForm_->setValues(simulationFormValues());
        updateSolverKnobs();
        loadSimulation();
        updateTitle();
    });
    connect(doc_, &Document::valueChanged, this, [this](const QString& path, const QVariant& v) {
        sim_->setValue(path, v);
        if (path.startsWith(QLatin1String("force.")))
            updateForceMarkers();
        const Result<ParamPath> p = ParamPath::parse(path);
        if (!p)
            return;
        if (p->root() == ParamPath::Root::Scene && sceneForm_)
            sceneForm_->setValue(p->key(), v);
        else if (p->root() == ParamPath::Root::Simulation) {
            simForm_->setValue(p->key(), v);
            if (p->key() == QLatin1String("integrator"))
                updateSolverKnobs();
        }
    });
    connect(doc_, &Document::structureChanged, this, [this] {
        sim_->applyDescription(doc_->description());
        objects_->refresh();
        updateForceMarkers();
        if (sceneForm_)
            sceneForm_->setValues(doc_->description().values);
        if (doc_->description().hasCamera)
            viewport_->setHomeCamera(doc_->description().camera);
    });
    connect(doc_, &Document::modifiedChanged, this, &QWidget::setWindowModified);
    connect(doc_, &Document::filePathChanged, this, &MainWindow::updateTitle);

    // Queued: the dialog it may open must not run inside Viewport::setScene, which a
    // nested event (another rebuild) could re-enter while the dialog waits.
    connect(viewport_, &Viewport::texturesFailed, this, &MainWindow::onTexturesFailed,
            Qt::QueuedConnection);
    connect(sim_, &SimulationController::sceneChanged, this, &MainWindow::onSceneChanged);
    connect(viewport_, &Viewport::grabStarted, this,
            [this](int cloth, int column, int row, const QVector3D& target) {
                sim_->grab(cloth, column, row, physics::Vec3(target.x(), target.y(), target.z()));
                if (!sim_->isPlaying())
                    statusBar()->showMessage(
                        tr("The cloth follows the mouse while the simulation plays (F5)"), 5000);
            });
    connect(viewport_, &Viewport::grabMoved, this, [this](const QVector3D& target) {
        sim_->moveGrab(physics::Vec3(target.x(), target.y(), target.z()));
    });
    connect(viewport_, &Viewport::grabReleased, sim_, &SimulationController::release);
    connect(viewport_, &Viewport::pinClicked, this, &MainWindow::togglePin);
    connect(sim_, &SimulationController::playingChanged, this, [this](bool playing) {
        const QSignalBlocker block(playAction_);
        playAction_->setChecked(playing);
        playAction_->setText(playing ? tr("&Pause") : tr("&Play"));
        playAction_->setIcon(
            style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    connect(sim_, &SimulationController::healthChanged, this, &MainWindow::onHealthChanged);
    connect(sim_, &SimulationController::errorOccurred, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });

    auto* statusTimer = new QTimer(this);
    connect(statusTimer, &QTimer::timeout, this, &MainWindow::updateStatus);
    statusTimer->start(250);

    qApp->installEventFilter(this);
    readSettings();
    updateTitle();
}

MainWindow::~MainWindow() {
    qApp->removeEventFilter(this);
}

QAction* MainWindow::action(const QString& name) const {
    return findChild<QAction*>(name);
}

// --- construction -------------------------------------------------------------------------

void MainWindow::createActions() {
    auto make = [this](const QString& name, const QString& text, const QKeySequence& key,
                       QStyle::StandardPixmap icon = QStyle::SP_CustomBase) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        if (!key.isEmpty())
            a->setShortcut(key);
        if (icon != QStyle::SP_CustomBase)
            a->setIcon(style()->standardIcon(icon));
        return a;
    };
    connect(make(QStringLiteral("actionOpen"), tr("&Open…"), QKeySequence::Open,
                 QStyle::SP_DialogOpenButton),
            &QAction::triggered, this, [this] {
                const QString path = askOpenPath();
                if (!path.isEmpty())
                    openFile(path);
            });
    connect(make(QStringLiteral("actionSave"), tr("&Save"), QKeySequence::Save,
                 QStyle::SP_DialogSaveButton),
            &QAction::triggered, this, &MainWindow::save);
    connect(make(QStringLiteral("actionSaveAs"), tr("Save &As…"), QKeySequence::SaveAs),
            &QAction::triggered, this, &MainWindow::saveAs);
    connect(make(QStringLiteral("actionRevert"), tr("&Revert"), QKeySequence()),
            &QAction::triggered, this, &MainWindow::revert);
    connect(make(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit),
            &QAction::triggered, this, &QWidget::close);

    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("actionUndo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("actionRedo"));
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(tr("Ctrl+Y"))});
    redo->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));

    playAction_ = make(QStringLiteral("actionPlay"), tr("&Play"), QKeySequence(Qt::Key_F5),
                       QStyle::SP_MediaPlay);
    playAction_->setShortcuts({QKeySequence(Qt::Key_F5), QKeySequence(tr("Ctrl+Space"))});
    playAction_->setCheckable(true);
    playAction_->setToolTip(tr("Play or pause the simulation (F5)"));
    connect(playAction_, &QAction::toggled, this, &MainWindow::setPlaying);
    QAction* step = make(QStringLiteral("actionStep"), tr("S&tep"), QKeySequence(Qt::Key_F6),
                         QStyle::SP_MediaSeekForward);
    step->setToolTip(tr("Pause and advance by one time step (F6)"));
    connect(step, &QAction::triggered, this, [this] {
        wantPlaying_ = false;
        sim_->step();
    });
    QAction* reset = make(QStringLiteral("actionReset"), tr("&Reset"), QKeySequence(tr("Ctrl+R")),
                          QStyle::SP_MediaSkipBackward);
    reset->setToolTip(tr("Restart the scene from time 0 with the current parameters (Ctrl+R)"));
    connect(reset, &QAction::triggered, this, [this] {
        sim_->reset();
        if (wantPlaying_)
            sim_->setPlaying(true);
    });
    QAction* resetView = make(QStringLiteral("actionResetView"), tr("Reset &View"),
                              QKeySequence(tr("Ctrl+0")), QStyle::SP_BrowserReload);
    resetView->setToolTip(tr("Back to the scene's camera (Ctrl+0)"));
    connect(resetView, &QAction::triggered, viewport_, &Viewport::resetView);
    QAction* frameAll =
        make(QStringLiteral("actionFrameAll"), tr("&Frame All"), QKeySequence(Qt::Key_F));
    frameAll->setToolTip(tr("Look at everything in the scene from the current direction (F)"));
    connect(frameAll, &QAction::triggered, viewport_, &Viewport::frameAll);
    QAction* showForces =
        make(QStringLiteral("actionShowForces"), tr("Show &Forces"), QKeySequence());
    showForces->setCheckable(true);
    showForces->setChecked(true);
    showForces->setToolTip(tr("Arrows for the wind, constant forces and attractors"));
    connect(showForces, &QAction::toggled, viewport_, &Viewport::setForceMarkersVisible);
    QAction* frameSelected = make(QStringLiteral("actionFrameSelected"), tr("Frame &Selected"),
                                  QKeySequence(tr("Shift+F")));
    frameSelected->setToolTip(
        tr("Look at the object selected in the Objects dock from the current direction (Shift+F)"));
    connect(frameSelected, &QAction::triggered, this, &MainWindow::frameSelected);
    QAction* grab =
        make(QStringLiteral("actionGrabTool"), tr("&Grab Cloth"), QKeySequence(Qt::Key_G));
    grab->setCheckable(true);
    grab->setToolTip(
        tr("Drag the cloth with the left button while the simulation plays; a drag "
           "beside the cloth still orbits. Ctrl+click pins or unpins a particle. (G)"));
    connect(grab, &QAction::toggled, viewport_, &Viewport::setGrabTool);
    auto* modes = new QActionGroup(this);
    modes->setObjectName(QStringLiteral("viewModes"));
    const std::array<std::pair<ViewMode, QString>, 5> modeNames{
        {{ViewMode::Shaded, tr("&Shaded")},
         {ViewMode::Wireframe, tr("&Wireframe")},
         {ViewMode::Particles, tr("&Particles")},
         {ViewMode::Springs, tr("Sp&rings")},
         {ViewMode::Strain, tr("S&train Map")}}};
    for (std::size_t k = 0; k < modeNames.size(); ++k) {
        const auto [mode, label] = modeNames[k];
        QAction* a = make(QStringLiteral("actionViewMode%1").arg(k), label,
                          QKeySequence(QStringLiteral("Ctrl+%1").arg(k + 1)));
        a->setCheckable(true);
        a->setChecked(mode == ViewMode::Shaded);
        a->setActionGroup(modes);
        connect(a, &QAction::triggered, viewport_,
                [this, mode = mode] { viewport_->setViewMode(mode); });
    }
    QAction* storeCam =
        make(QStringLiteral("actionStoreCamera"), tr("&Store Camera in Scene"), QKeySequence());
    storeCam->setToolTip(tr("Save the current view with the scene as its starting camera"));
    connect(storeCam, &QAction::triggered, this, &MainWindow::storeCamera);
    connect(make(QStringLiteral("actionPlugins"), tr("&Plugins…"), QKeySequence()),
            &QAction::triggered, this, &MainWindow::showPlugins);
    connect(make(QStringLiteral("actionAbout"), tr("&About Telar"), QKeySequence()),
            &QAction::triggered, this, &MainWindow::showAbout);
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    newMenu_ = file->addMenu(style()->standardIcon(QStyle::SP_FileIcon), tr("&New from Template"));
    newMenu_->setObjectName(QStringLiteral("menuNew"));
    for (const PluginInfo& info : registry_.scenes()) {
        // The metadata's name and description in the interface's language.
        const QString name = info.displayName();
        const QString about = info.displayDescription();
        QAction* a = newMenu_->addAction(name);
        a->setObjectName(QStringLiteral("newScene:") + info.id);
        a->setToolTip(about);
        a->setStatusTip(about);
        if (info.id == QLatin1String("flag"))
            a->setShortcut(QKeySequence::New);
        connect(a, &QAction::triggered, this, [this, id = info.id] { newFromTemplate(id); });
    }
    if (newMenu_->isEmpty())
        newMenu_->addAction(tr("No scene plugins loaded"))->setEnabled(false);
    file->addAction(action(QStringLiteral("actionOpen")));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->setObjectName(QStringLiteral("menuRecent"));
    file->addSeparator();
    file->addAction(action(QStringLiteral("actionSave")));
    file->addAction(action(QStringLiteral("actionSaveAs")));
    file->addAction(action(QStringLiteral("actionRevert")));
    file->addSeparator();
    file->addAction(action(QStringLiteral("actionQuit")));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(action(QStringLiteral("actionUndo")));
    edit->addAction(action(QStringLiteral("actionRedo")));

    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    simulation->addAction(playAction_);
    simulation->addAction(action(QStringLiteral("actionStep")));
    simulation->addAction(action(QStringLiteral("actionReset")));

    sceneMenu_ = menuBar()->addMenu(tr("S&cene"));
    sceneMenu_->setObjectName(QStringLiteral("menuScene"));

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->addAction(action(QStringLiteral("actionResetView")));
    viewMenu_->addAction(action(QStringLiteral("actionFrameAll")));
    viewMenu_->addAction(action(QStringLiteral("actionFrameSelected")));
    viewMenu_->addAction(action(QStringLiteral("actionStoreCamera")));
    viewMenu_->addSeparator();
    QMenu* modesMenu = viewMenu_->addMenu(tr("&Draw Cloth As"));
    modesMenu->setObjectName(QStringLiteral("menuViewMode"));
    for (int k = 0; k < 5; ++k)
        modesMenu->addAction(action(QStringLiteral("actionViewMode%1").arg(k)));
    viewMenu_->addAction(action(QStringLiteral("actionShowForces")));
    viewMenu_->addAction(action(QStringLiteral("actionGrabTool")));
    viewMenu_->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        viewMenu_->addAction(dock->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(action(QStringLiteral("actionPlugins")));
    help->addAction(action(QStringLiteral("actionAbout")));

    mainToolBar_ = addToolBar(tr("Main"));
    mainToolBar_->setObjectName(QStringLiteral("mainToolBar"));
    // Every scene type one click away (not only under File ▸ New from Template).
    auto* newButton = new QToolButton(mainToolBar_);
    newButton->setObjectName(QStringLiteral("newSceneButton"));
    newButton->setText(tr("New Scene"));
    newButton->setIcon(style()->standardIcon(QStyle::SP_FileIcon));
    newButton->setToolTip(tr("Start a new scene of any type"));
    newButton->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    newButton->setPopupMode(QToolButton::InstantPopup);
    newButton->setMenu(newMenu_);
    mainToolBar_->addWidget(newButton);
    mainToolBar_->addAction(action(QStringLiteral("actionOpen")));
    mainToolBar_->addAction(action(QStringLiteral("actionSave")));
    mainToolBar_->addSeparator();
    mainToolBar_->addAction(action(QStringLiteral("actionUndo")));
    mainToolBar_->addAction(action(QStringLiteral("actionRedo")));
    mainToolBar_->addSeparator();
    mainToolBar_->addAction(playAction_);
    mainToolBar_->addAction(action(QStringLiteral("actionStep")));
    mainToolBar_->addAction(action(QStringLiteral("actionReset")));
    mainToolBar_->addSeparator();
    mainToolBar_->addAction(action(QStringLiteral("actionGrabTool")));
    mainToolBar_->addAction(action(QStringLiteral("actionResetView")));
    sceneToolBar_ = addToolBar(tr("Scene Actions"));
    sceneToolBar_->setObjectName(QStringLiteral("sceneToolBar"));
    sceneToolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    updateRecentMenu();
}

void MainWindow::createDocks() {
    auto* sceneDock = new QDockWidget(tr("Scene"), this);
    sceneDock->setObjectName(QStringLiteral("sceneDock"));
    sceneScroll_ = new QScrollArea(sceneDock);
    sceneScroll_->setWidgetResizable(true);
    sceneScroll_->setFrameShape(QFrame::NoFrame);
    // Never a horizontal scroll bar: the dock is kept at least as wide as its form.
    sceneScroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    sceneDock->setWidget(sceneScroll_);
    addDockWidget(Qt::LeftDockWidgetArea, sceneDock);

    auto* objectsDock = new QDockWidget(tr("Objects"), this);
    objectsDock->setObjectName(QStringLiteral("objectsDock"));
    objects_ = new ObjectsDock(doc_, objectsDock);
    objectsDock->setWidget(objects_);
    addDockWidget(Qt::LeftDockWidgetArea, objectsDock);
    tabifyDockWidget(sceneDock, objectsDock);
    sceneDock->raise();
    connect(objects_, &ObjectsDock::problem, this, &MainWindow::showMessage);

    auto* forceDock = new QDockWidget(tr("Forces"), this);
    forceDock->setObjectName(QStringLiteral("forcesDock"));
    forces_ = new ForceListWidget(doc_, forceDock);
    forceDock->setWidget(forces_);
    addDockWidget(Qt::RightDockWidgetArea, forceDock);

    auto* simDock = new QDockWidget(tr("Simulation"), this);
    simDock->setObjectName(QStringLiteral("simulationDock"));
    auto* simWidget = new QWidget(simDock);
    auto* simLayout = new QVBoxLayout(simWidget);
    simLayout->setContentsMargins(2, 2, 2, 2);
    auto* buttons = new QHBoxLayout;
    for (const char* name : {"actionPlay", "actionStep", "actionReset"}) {
        auto* b = new QToolButton(simWidget);
        b->setDefaultAction(name == QLatin1String("actionPlay") ? playAction_
                                                                : action(QLatin1String(name)));
        b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
        buttons->addWidget(b);
    }
    buttons->addStretch(1);
    simLayout->addLayout(buttons);
    simForm_ = new ParamForm(simulationSchema(), QStringLiteral("simulation."), simWidget);
    connect(simForm_, &ParamForm::edited, doc_, &Document::editValue);
    connect(simForm_, &ParamForm::editFinished, doc_, [this] { doc_->endEdit(); });
    simLayout->addWidget(simForm_, 1);
    updateSolverKnobs();
    // Scrolls when the window is short, instead of pushing the docks over the Timeline.
    auto* simScroll = new QScrollArea(simDock);
    simScroll->setObjectName(QStringLiteral("simulationScroll"));
    simScroll->setWidgetResizable(true);
    simScroll->setFrameShape(QFrame::NoFrame);
    simScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    simScroll->setWidget(simWidget);
    simDock->setWidget(simScroll);
    fitDockToForm(simScroll);
    addDockWidget(Qt::RightDockWidgetArea, simDock);
    splitDockWidget(forceDock, simDock, Qt::Vertical);
    resizeDocks({sceneDock, forceDock}, {360, 340}, Qt::Horizontal);
}

void MainWindow::createStatusBar() {
    auto label = [this](const QString& name, const QString& tip) {
        auto* l = new QLabel(this);
        l->setObjectName(name);
        l->setToolTip(tip);
        l->setMinimumWidth(90);
        statusBar()->addPermanentWidget(l);
        return l;
    };
    warningLabel_ = new QLabel(this);
    warningLabel_->setObjectName(QStringLiteral("healthWarning"));
    warningLabel_->setStyleSheet(QStringLiteral(
        "QLabel { color: white; background: #b71c1c; padding: 1px 6px; border-radius: 3px; }"));
    warningLabel_->setVisible(false);
    statusBar()->addWidget(warningLabel_, 1);
    strainLabel_ = new QLabel(this);
    strainLabel_->setObjectName(QStringLiteral("strainWarning"));
    strainLabel_->setStyleSheet(QStringLiteral(
        "QLabel { color: black; background: #ffb300; padding: 1px 6px; border-radius: 3px; }"));
    strainLabel_->setVisible(false);
    statusBar()->addWidget(strainLabel_);
    timeLabel_ = label(QStringLiteral("timeLabel"), tr("Simulated time"));
    fpsLabel_ = label(QStringLiteral("fpsLabel"), tr("Frames drawn per second"));
    spsLabel_ = label(QStringLiteral("spsLabel"), tr("Simulation steps per second"));
    particlesLabel_ = label(QStringLiteral("particlesLabel"), tr("Particles simulated"));
}

// --- documents ----------------------------------------------------------------------------

void MainWindow::startWith(const SceneDescription& d) {
    doc_->startNew(d);
}

bool MainWindow::newFromTemplate(const QString& sceneId) {
    if (!maybeSave())
        return false;
    QString error;
    if (!doc_->newScene(sceneId, &error)) {
        showMessage(tr("New Scene"), error);
        return false;
    }
    return true;
}

bool MainWindow::openFile(const QString& path) {
    if (!maybeSave())
        return false;
    QString error;
    QStringList warnings;
    if (!doc_->open(path, &error, &warnings)) {
        showMessage(tr("Open"), error);
        return false;
    }
    addRecentFile(doc_->filePath());
    if (!warnings.isEmpty())
        statusBar()->showMessage(warnings.join(QStringLiteral("; ")), 10000);
    return true;
}

bool MainWindow::save() {
    if (doc_->filePath().isEmpty())
        return saveAs();
    QString error;
    if (!doc_->save(doc_->filePath(), &error)) {
        showMessage(tr("Save"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(doc_->filePath()), 4000);
    return true;
}

bool MainWindow::saveAs() {
    QString path = askSavePath();
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".telar");
    QString error;
    if (!doc_->save(path, &error)) {
        showMessage(tr("Save As"), error);
        return false;
    }
    addRecentFile(doc_->filePath());
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(doc_->filePath()), 4000);
    return true;
}

bool MainWindow::revert() {
    if (doc_->isModified() && !askRevert())
        return false;
    QString error;
    if (!doc_->revert(&error)) {
        showMessage(tr("Revert"), error);
        return false;
    }
    return true;
}

bool MainWindow::maybeSave() {
    if (!doc_->isModified())
        return true;
    switch (askSaveChanges()) {
    case SaveChoice::Save:
        return save();
    case SaveChoice::Discard:
        return true;
    case SaveChoice::Cancel:
        return false;
    }
    return false;
}

MainWindow::SaveChoice MainWindow::askSaveChanges() {
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved Changes"),
        tr("%1 has unsaved changes. Save them first?").arg(doc_->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    return answer == QMessageBox::Save      ? SaveChoice::Save
           : answer == QMessageBox::Discard ? SaveChoice::Discard
                                            : SaveChoice::Cancel;
}

QString MainWindow::askOpenPath() {
    return QFileDialog::getOpenFileName(this, tr("Open Scene"), QString(), fileFilter());
}

QString MainWindow::askSavePath() {
    QString start = doc_->filePath();
    if (start.isEmpty())
        start = doc_->description().sceneId + QStringLiteral(".telar");
    return QFileDialog::getSaveFileName(this, tr("Save Scene"), start, fileFilter());
}

bool MainWindow::askRevert() {
    return QMessageBox::question(
               this, tr("Revert"),
               tr("Discard every change since %1 was last saved?").arg(doc_->displayName())) ==
           QMessageBox::Yes;
}

void MainWindow::showMessage(const QString& title, const QString& text) {
    QMessageBox::warning(this, title, text);
}

QStringList MainWindow::recentFiles() const {
    return QSettings().value(QLatin1String(kRecentKey)).toStringList();
}

void MainWindow::addRecentFile(const QString& path) {
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent)
        files.removeLast();
    QSettings().setValue(QLatin1String(kRecentKey), files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString& path = files[i];
        QAction* a = recentMenu_->addAction(
            QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        a->setToolTip(path);
        a->setStatusTip(path);
        a->setEnabled(QFileInfo::exists(path));
        connect(a, &QAction::triggered, this, [this, path] { openFile(path); });
    }
    if (files.isEmpty()) {
        recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
    } else {
        recentMenu_->addSeparator();
        connect(recentMenu_->addAction(tr("&Clear List")), &QAction::triggered, this, [this] {
            QSettings().remove(QLatin1String(kRecentKey));
            updateRecentMenu();
        });
    }
}

// --- document ↔ simulation ----------------------------------------------------------------

void MainWindow::rebuildSceneForm() {
    const SceneDescription& d = doc_->description();
    sceneForm_ = new ParamForm(doc_->sceneSchema(), QStringLiteral("scene."));
    sceneForm_->setObjectName(QStringLiteral("sceneForm"));
    sceneForm_->setValues(d.values);
    connect(sceneForm_, &ParamForm::edited, doc_, &Document::editValue);
    connect(sceneForm_, &ParamForm::editFinished, doc_, [this] { doc_->endEdit(); });
    if (QWidget* old = sceneScroll_->takeWidget())
        old->deleteLater();
    sceneScroll_->setWidget(sceneForm_);
    fitDockToForm(sceneScroll_);
    if (auto* dock = findChild<QDockWidget*>(QStringLiteral("sceneDock"))) {
        dock->setWindowTitle(
            registry_.scene(d.sceneId)
                ? tr("Scene: %1").arg(registry_.displayName(QStringLiteral("scene"), d.sceneId))
                : tr("Scene"));
    }
}

void MainWindow::fitDockToForm(QScrollArea* scroll) {
    // The form's narrowest layout (long labels above their editors) plus a vertical scroll
    // bar: no editor is ever clipped and no horizontal scroll bar appears.
    fitScrollAreaToWidget(scroll);
}

void MainWindow::loadSimulation() {
    QString error;
    releaseHeldKeys();
    if (!sim_->load(doc_->description(), &error)) {
        showMessage(tr("Scene"), error);
        return;
    }
    onHealthChanged(true, QString());
    if (wantPlaying_)
        sim_->setPlaying(true);
}

void MainWindow::setPlaying(bool playing) {
    wantPlaying_ = playing;
    sim_->setPlaying(playing);
}

void MainWindow::onSceneChanged(const SceneInfoPtr& info, bool fresh) {
    if (!showsRecording(timeline_)) { // a recording on show keeps its own scene
        viewport_->setScene(info, fresh);
        if (viewport_->textureProblems().isEmpty())
            toldTextureProblems_.clear(); // fixed: a new problem later is said again
    }
    if (fresh && doc_->description().hasCamera) {
        viewport_->setHomeCamera(doc_->description().camera);
        viewport_->resetView();
    }
    rebuildSceneActions(info);
    objects_->setScene(info);
}

void MainWindow::onTexturesFailed(const QStringList& problems) {
    const QString text = tr("%1. It is drawn in its plain colour until the texture is fixed.")
                             .arg(problems.join(QStringLiteral("; ")));
    statusBar()->showMessage(text, 15000);
    // Asked once per problem: a rebuild for another edit does not ask again.
    QStringList fresh;
    for (const QString& p : problems)
        if (!toldTextureProblems_.contains(p))
            fresh << p;
    if (fresh.isEmpty())
        return;
    toldTextureProblems_ += fresh;
    showMessage(tr("Texture"),
                tr("%1.\n\nThe surface is drawn in its plain colour until the texture is fixed.")
                    .arg(fresh.join(QStringLiteral(";\n"))));
}

void MainWindow::rebuildSceneActions(const SceneInfoPtr& info) {
    QStringList ids;
    for (const SceneAction& a : info->actions)
        ids << a.id + QLatin1Char('/') + a.defaultKey + QLatin1Char('/') + actionKindName(a.kind);
    if (ids == actionIds_) { // a rebuild of the same scene: the check marks follow its state
        syncToggleChecks(info);
        return;
    }
    actionIds_ = ids;
    releaseHeldKeys();
    for (QAction* old : sceneMenu_->actions())
        old->deleteLater();
    sceneMenu_->clear();
    sceneToolBar_->clear();
    holdKeys_.clear();
    // Labels in the current language: the plugin's actions, asked now (the SceneInfo's were
    // translated when the scene was built).
    QHash<QString, SceneAction> current;
    if (const ScenePlugin* plugin = registry_.scene(info->sceneId))
        for (const SceneAction& a : plugin->actions())
            current.insert(a.id, a);
    for (SceneAction sa : info->actions) {
        if (const auto it = current.constFind(sa.id); it != current.cend()) {
            sa.label = it->label;
            sa.tooltip = it->tooltip;
        }
        auto* a = new QAction(sa.label, this);
        a->setObjectName(QStringLiteral("sceneAction:") + sa.id);
        const QKeySequence key(sa.defaultKey);
        QString tip = sa.tooltip.isEmpty() ? sa.label : sa.tooltip;
        if (!key.isEmpty())
            tip += QStringLiteral(" (%1)").arg(key.toString(QKeySequence::NativeText));
        a->setToolTip(tip);
        a->setStatusTip(tip);
        const QString id = sa.id;
        switch (sa.kind) {
        case SceneAction::Kind::Press:
            a->setShortcut(key);
            connect(a, &QAction::triggered, this, [this, id] { sim_->action(id, true); });
            break;
        case SceneAction::Kind::Toggle:
            a->setShortcut(key);
            a->setCheckable(true);
            connect(a, &QAction::toggled, this, [this, id](bool on) { sim_->action(id, on); });
            break;
        case SceneAction::Kind::Hold:
            // Shortcuts only see presses: the key is handled in eventFilter (press and
            // release); the menu shows it without owning it.
            if (!key.isEmpty()) {
                a->setText(sa.label + QLatin1Char('\t') + key.toString(QKeySequence::NativeText));
                holdKeys_.append({key, id});
            }
            connect(a, &QAction::triggered, this, [this, id] {
                // From the menu: a short press.
                sim_->action(id, true);
                QTimer::singleShot(250, this, [this, id] { sim_->action(id, false); });
            });
            break;
        }
        sceneMenu_->addAction(a);
        if (sa.kind != SceneAction::Kind::Hold) {
            sceneToolBar_->addAction(a);
            continue;
        }
        // Held with the mouse: on while the button is down.
        auto* button = new QToolButton(sceneToolBar_);
        button->setObjectName(QStringLiteral("holdButton:") + id);
        button->setText(sa.label);
        button->setToolTip(tip);
        connect(button, &QToolButton::pressed, this, [this, id] { sim_->action(id, true); });
        connect(button, &QToolButton::released, this, [this, id] { sim_->action(id, false); });
        sceneToolBar_->addWidget(button);
    }
    if (info->actions.isEmpty())
        sceneMenu_->addAction(tr("This scene has no actions"))->setEnabled(false);
    sceneToolBar_->setVisible(!info->actions.isEmpty());
    syncToggleChecks(info);
}

void MainWindow::syncToggleChecks(const SceneInfoPtr& info) {
    for (auto it = info->toggles.cbegin(); it != info->toggles.cend(); ++it)
        if (QAction* a = action(QStringLiteral("sceneAction:") + it.key())) {
            const QSignalBlocker block(a); // mirrors the scene: nothing to send
            a->setChecked(it.value());
        }
}

void MainWindow::releaseHeldKeys() {
    for (const QString& id : std::as_const(held_))
        sim_->action(id, false);
    held_.clear();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    const QEvent::Type type = event->type();
    if (type == QEvent::ShortcutOverride && handleEditorUndo(watched, event))
        return true;
    if (type == QEvent::ApplicationDeactivate) {
        releaseHeldKeys(); // a key released in another window must not stay held here
        return false;
    }
    if ((type != QEvent::KeyPress && type != QEvent::KeyRelease) || holdKeys_.isEmpty())
        return false;
    // Key events reach the window first, then the focus widget: act once, on the window.
    // Only keys for this window or the 3D view inside it (not for a dialog on top).
    QWindow* window = qobject_cast<QWindow*>(watched);
    while (window && window != windowHandle())
        window = window->parent();
    if (!window)
        return false;
    auto* e = static_cast<QKeyEvent*>(event);
    if (e->isAutoRepeat()) {
        for (const HoldKey& h : std::as_const(holdKeys_))
            if (h.key == QKeySequence(e->keyCombination()))
                return true; // swallow repeats of held keys
        return false;
    }
    if (focusIsTextInput())
        return false;
    for (const HoldKey& h : std::as_const(holdKeys_)) {
        if (h.key != QKeySequence(e->keyCombination()) &&
            !(type == QEvent::KeyRelease && held_.contains(h.id) && h.key[0].key() == e->key()))
            continue;
        if (type == QEvent::KeyPress && !held_.contains(h.id)) {
            held_.insert(h.id);
            sim_->action(h.id, true);
        } else if (type == QEvent::KeyRelease && held_.contains(h.id)) {
            held_.remove(h.id);
            sim_->action(h.id, false);
        }
        return true;
    }
    return false;
}

bool MainWindow::handleEditorUndo(QObject* watched, QEvent* event) {
    // A spin box or line edit in a dock claims Ctrl+Z for its own text (after Enter it has
    // nothing left to undo, so the key did nothing). In the docks undo is the document's:
    // a value typed and not yet entered is entered first, so Ctrl+Z takes it back.
    auto* e = static_cast<QKeyEvent*>(event);
    if (!isUndoRedoKey(QKeySequence(e->keyCombination())))
        return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || widget->window() != this)
        return false;
    bool inDock = false;
    for (QWidget* w = widget; w && !inDock; w = w->parentWidget())
        inDock = qobject_cast<QDockWidget*>(w) != nullptr;
    if (!inDock)
        return false;
    if (auto* edit = qobject_cast<QLineEdit*>(widget); edit && edit->isModified())
        return false; // typing under way in a text field: its own undo first
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(widget))
        spin->interpretText();
    e->ignore(); // not claimed: the window's Undo/Redo shortcut runs
    return true;
}

void MainWindow::onHealthChanged(bool healthy, const QString& message) {
    warningLabel_->setVisible(!healthy);
    warningLabel_->setText(
        tr("⚠ Simulation stopped: %1 — change a parameter or Reset").arg(message));
    warningLabel_->setToolTip(message);
    playAction_->setEnabled(healthy);
    action(QStringLiteral("actionStep"))->setEnabled(healthy);
}

void MainWindow::updateStatus() {
    const FramePtr frame =
        showsRecording(timeline_) ? recordingFrame(timeline_) : sim_->latestFrame();
    const double t = frame ? frame->time : 0.0;
    // Over-stretched but still running: cloth tears long before the unhealthy level.
    const double warn = doc_->value(QStringLiteral("simulation.warnStrain")).toDouble();
    const bool stretched = frame && warn > 0.0 && frame->maxStrain > warn;
    strainLabel_->setVisible(stretched);
    if (stretched) {
        strainLabel_->setText(tr("⚠ stretched %1 % (warning above %2 %)")
                                  .arg(frame->maxStrain * 100.0, 0, 'f', 0)
                                  .arg(warn * 100.0, 0, 'f', 0));
        strainLabel_->setToolTip(tr("The largest spring strain is above simulation.warnStrain: "
                                    "no real cloth stretches this far"));
    }
    timeLabel_->setText(tr("t = %1 s").arg(t, 0, 'f', 2));
    fpsLabel_->setText(tr("%1 fps").arg(viewport_->framesPerSecond(), 0, 'f', 0));
    spsLabel_->setText(tr("%1 steps/s").arg(sim_->stepsPerSecond(), 0, 'f', 0));
    spsLabel_->setStyleSheet(sim_->behindRealTime() ? QStringLiteral("color: #b06000;")
                                                    : QString());
    spsLabel_->setToolTip(sim_->behindRealTime()
                              ? tr("Simulation steps per second — slower than real time")
                              : tr("Simulation steps per second"));
    const SceneInfoPtr info = sim_->scene();
    particlesLabel_->setText(tr("%n particle(s)", nullptr, info ? int(info->particles) : 0));
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] — Telar").arg(doc_->displayName()));
    setWindowModified(doc_->isModified());
    setWindowFilePath(doc_->filePath());
    action(QStringLiteral("actionRevert"))->setEnabled(!doc_->isEmpty());
}

ParamValues MainWindow::simulationFormValues() const {
    ParamValues v;
    for (const QString& k : simulationKeys())
        v.insert(k, doc_->value(QStringLiteral("simulation.") + k));
    return v;
}

void MainWindow::updateSolverKnobs() {
    if (!simForm_)
        return;
    const QString integrator = doc_->value(QStringLiteral("simulation.integrator")).toString();
    for (const QString& k : simForm_->keys())
        if (QWidget* e = simForm_->editor(k))
            e->setEnabled(simulationKeyApplies(k, integrator));
}

void MainWindow::updateForceMarkers() {
    viewport_->setForceMarkers(Viewport::forceMarkers(doc_->description()));
}

void MainWindow::frameSelected() {
    const int k = objects_->selectedObject();
    if (k < 0 || k >= doc_->description().objects.size()) {
        statusBar()->showMessage(tr("Select an added object in the Objects dock first"), 4000);
        return;
    }
    const SceneObject& o = doc_->description().objects[k];
    using T = SceneObject::Type;
    physics::Vec3 half = physics::Vec3::Constant(o.radius);
    physics::Vec3 center = o.center;
    switch (o.type) {
    case T::Box:
        half = o.half;
        break;
    case T::Capsule:
        center = (o.a + o.b) / 2;
        half = (o.b - o.a).cwiseAbs() / 2 + physics::Vec3::Constant(o.radius);
        break;
    case T::Cloth:
        half = o.horizontal ? physics::Vec3(o.width / 2, 0.05, o.height / 2)
                            : physics::Vec3(o.width / 2, o.height / 2, 0.05);
        break;
    case T::Mesh:
        half = physics::Vec3::Constant(0.5 * o.scale);
        break;
    case T::Sphere:
        break;
    }
    viewport_->frameBox(center - half, center + half);
}

void MainWindow::setViewMode(ViewMode mode) {
    viewport_->setViewMode(mode);
    if (QAction* a = action(QStringLiteral("actionViewMode%1").arg(static_cast<int>(mode))))
        a->setChecked(true);
}

void MainWindow::togglePin(int cloth, int column, int row) {
    // Pinned now (in the frame shown) → unpin; else pin.
    bool pinned = false;
    if (const FramePtr frame = sim_->latestFrame();
        frame && static_cast<std::size_t>(cloth) < frame->cloths.size()) {
        const SceneInfoPtr scene = sim_->scene();
        const auto width = scene && static_cast<std::size_t>(cloth) < scene->cloths.size()
                               ? static_cast<std::uint32_t>(scene->cloths[cloth].width)
                               : 0u;
        const std::uint32_t local = static_cast<std::uint32_t>(row) * width + std::uint32_t(column);
        const auto& list = frame->cloths[static_cast<std::size_t>(cloth)].pinned;
        pinned = std::find(list.begin(), list.end(), local) != list.end();
    }
    doc_->setPin(cloth, column, row, !pinned);
    statusBar()->showMessage(pinned ? tr("Unpinned particle (%1, %2)").arg(column).arg(row)
                                    : tr("Pinned particle (%1, %2)").arg(column).arg(row),
                             4000);
}

void MainWindow::storeCamera() {
    doc_->setCamera(viewport_->camera());
}

// --- settings, dialogs ------------------------------------------------------------------

namespace {
/// The saved dock layout's version: 2 since the Objects dock (tabbed with the Scene dock).
constexpr int kDockLayoutVersion = 2;
} // namespace

void MainWindow::readSettings() {
    QSettings s;
    if (!restoreGeometry(s.value(QStringLiteral("geometry")).toByteArray()))
        resize(1280, 800);
    // A layout saved by a build with other docks (before the Objects dock) is not restored:
    // Qt would put the new dock over another one.
    if (!restoreState(s.value(QStringLiteral("windowState")).toByteArray(), kDockLayoutVersion))
        sizeDocksForWindow();
}

void MainWindow::sizeDocksForWindow() {
    // Side docks take about a quarter of the width each (the viewport keeps the rest), and
    // the Simulation dock half of the right column.
    auto* sceneDock = findChild<QDockWidget*>(QStringLiteral("sceneDock"));
    auto* forceDock = findChild<QDockWidget*>(QStringLiteral("forcesDock"));
    auto* simDock = findChild<QDockWidget*>(QStringLiteral("simulationDock"));
    if (!sceneDock || !forceDock || !simDock)
        return;
    const int side = std::clamp(width() / 4, 220, 380);
    resizeDocks({sceneDock, forceDock}, {side, side}, Qt::Horizontal);
    const int column = std::max(200, height() - 260);
    resizeDocks({forceDock, simDock}, {column / 2, column / 2}, Qt::Vertical);
}

void MainWindow::writeSettings() {
    QSettings s;
    s.setValue(QStringLiteral("geometry"), saveGeometry());
    s.setValue(QStringLiteral("windowState"), saveState(kDockLayoutVersion));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave() || !timeline_->maybeDiscardRecordings()) {
        event->ignore();
        return;
    }
    writeSettings();
    sim_->setPlaying(false);
    event->accept();
}

void MainWindow::showPlugins() {
    PluginsDialog dialog(registry_, this);
    dialog.exec();
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About Telar"),
        tr("<h3>Telar %1</h3>"
           "<p>Author and simulate cloth scenes: flags, curtains, strips and cloth dropped "
           "on spheres, as mass-spring systems (Provot 1995; Baraff &amp; Witkin 1998).</p>"
           "<p>Built with Qt %2 and Qt 3D.</p>")
            .arg(QStringLiteral(TELAR_VERSION_STRING), QString::fromLatin1(qVersion())));
}

} // namespace telar::desktop
