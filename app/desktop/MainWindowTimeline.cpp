// MainWindow's timeline, recording, export, diagnostics and language parts (kept apart from
// MainWindow.cpp).
#include "MainWindow.h"

#include "DiagnosticsDock.h"
#include "Document.h"
#include "ForceListWidget.h"
#include "ParamForm.h"
#include "SimulationSchema.h"

#include "ExportDialog.h"
#include "Language.h"
#include "PlaybackController.h"
#include "RecordingSession.h"
#include "SimulationController.h"
#include "TimelineDock.h"
#include <QLayout>

#include <QDockWidget>
#include <QEvent>
#include <QMenuBar>
#include <QScrollArea>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

#include <algorithm>

namespace telar::desktop {

bool showsRecording(const TimelineDock* timeline) {
    return timeline && timeline->inPlayback();
}

FramePtr recordingFrame(const TimelineDock* timeline) {
    return timeline->playback()->frame();
}

void MainWindow::createTimeline() {
    timeline_ = new TimelineDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, timeline_);
    connect(timeline_, &TimelineDock::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 10000); });
    diagnostics_ = new DiagnosticsDock(sim_, timeline_->playback(), this);
    addDockWidget(Qt::RightDockWidgetArea, diagnostics_);
    if (auto* forces = findChild<QDockWidget*>(QStringLiteral("forcesDock")))
        tabifyDockWidget(forces, diagnostics_);
    if (auto* forces = findChild<QDockWidget*>(QStringLiteral("forcesDock")))
        forces->raise();
}

void MainWindow::addTimelineMenus() {
    QMenu* file = menuBar()->actions().value(0) ? menuBar()->actions().value(0)->menu() : nullptr;
    QAction* quit = action(QStringLiteral("actionQuit"));
    if (!file || !quit)
        return;
    auto* open = new QAction(tr("Open Rec&ording…"), this);
    open->setObjectName(QStringLiteral("actionOpenRecording"));
    open->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
    connect(open, &QAction::triggered, this, [this] { timeline_->openRecording(QString()); });
    auto* save = new QAction(tr("Save Recording &As…"), this);
    save->setObjectName(QStringLiteral("actionSaveRecording"));
    connect(save, &QAction::triggered, this, [this] { timeline_->saveRecordingAs(); });
    auto* exp = new QAction(tr("&Export Recording…"), this);
    exp->setObjectName(QStringLiteral("actionExportRecording"));
    connect(exp, &QAction::triggered, this, &MainWindow::exportRecording);
    auto* record = new QAction(tr("&Record"), this);
    record->setObjectName(QStringLiteral("actionRecord"));
    record->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
    connect(record, &QAction::triggered, this, [this] {
        if (timeline_->recorder()->isRecording())
            timeline_->stopRecording();
        else
            timeline_->startRecording();
    });
    file->insertSeparator(quit);
    file->insertAction(quit, open);
    file->insertAction(quit, save);
    file->insertAction(quit, exp);
    file->insertSeparator(quit);
    if (QMenu* sim =
            menuBar()->actions().value(2) ? menuBar()->actions().value(2)->menu() : nullptr) {
        sim->addSeparator();
        sim->addAction(record);
    }
    viewMenu_->addSeparator();
    viewMenu_->addMenu(Language::createMenu(this));
}

void MainWindow::exportRecording() {
    QString path = timeline_->playback()->path();
    if (path.isEmpty())
        path = timeline_->recorder()->finishedPath();
    if (path.isEmpty()) {
        if (!timeline_->openRecording(QString()))
            return;
        path = timeline_->playback()->path();
    }
    ExportDialog dialog(registry_, path, this);
    if (const RecordingSession::Recording* r = timeline_->recorder()->recording(path))
        dialog.setRecordingName(tr("Recording %1").arg(r->number));
    dialog.exec();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        // Rebuilt once the event (and the menu action that caused it) has finished.
        QTimer::singleShot(0, this, &MainWindow::retranslateUi);
    }
    QMainWindow::changeEvent(event);
}

void MainWindow::retranslateUi() {
    if (!playAction_)
        return;
    // Menus, toolbars and actions are rebuilt with the new language; docks keep their widgets.
    const bool playing = playAction_->isChecked();
    const bool healthy = playAction_->isEnabled();
    for (QToolBar* bar : {mainToolBar_, sceneToolBar_}) {
        removeToolBar(bar);
        bar->deleteLater();
    }
    for (QAction* a : findChildren<QAction*>(QString(), Qt::FindDirectChildrenOnly)) {
        a->setObjectName(QString());
        a->deleteLater();
    }
    for (QMenu* m : menuBar()->findChildren<QMenu*>(QString(), Qt::FindDirectChildrenOnly))
        m->deleteLater();
    menuBar()->clear();
    createActions();
    createMenus();
    addTimelineMenus();
    {
        const QSignalBlocker block(playAction_);
        playAction_->setChecked(playing);
        playAction_->setText(playing ? tr("&Pause") : tr("&Play"));
        playAction_->setIcon(
            style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    }
    onHealthChanged(healthy, sim_->healthMessage());
    if (auto* simDock = findChild<QDockWidget*>(QStringLiteral("simulationDock"))) {
        const QStringList names = {QStringLiteral("actionPlay"), QStringLiteral("actionStep"),
                                   QStringLiteral("actionReset")};
        const auto buttons = simDock->findChildren<QToolButton*>();
        for (int i = 0; i < std::min<int>(int(buttons.size()), int(names.size())); ++i)
            buttons[i]->setDefaultAction(action(names[i]));
        simDock->setWindowTitle(tr("Simulation"));
    }
    if (auto* d = findChild<QDockWidget*>(QStringLiteral("forcesDock")))
        d->setWindowTitle(tr("Forces"));
    // The forms: schemas carry translated labels, so they are fetched and built again.
    doc_->clearSchemaCache();
    rebuildSceneForm();
    forces_->rebuild();
    if (simForm_) {
        retranslateSimulationSchema();
        QWidget* parent = simForm_->parentWidget();
        auto* form = new ParamForm(simulationSchema(), QStringLiteral("simulation."), parent);
        form->setObjectName(simForm_->objectName());
        form->setValues(simulationFormValues());
        connect(form, &ParamForm::edited, doc_, &Document::editValue);
        connect(form, &ParamForm::editFinished, doc_, [this] { doc_->endEdit(); });
        if (parent && parent->layout())
            delete parent->layout()->replaceWidget(simForm_, form);
        simForm_->deleteLater();
        simForm_ = form;
        updateSolverKnobs();
        // Spanish rows are wider: the dock grows to the new form (the Scene dock's form is
        // refitted by rebuildSceneForm, the Forces dock's when its form is rebuilt).
        fitDockToForm(findChild<QScrollArea*>(QStringLiteral("simulationScroll")));
    }
    actionIds_.clear();
    if (sim_->scene())
        rebuildSceneActions(sim_->scene());
    updateTitle();
    updateStatus();
}

} // namespace telar::desktop
