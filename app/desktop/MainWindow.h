#pragma once
#include "SceneInfo.h"
#include "ViewMode.h"

#include "scene/SceneDescription.h"

#include <QMainWindow>
#include <QSet>

class QAction;
class QLabel;
class QMenu;
class QScrollArea;
class QToolBar;

namespace telar {
class PluginRegistry;
}

namespace telar::desktop {

class Document;
class ForceListWidget;
class ParamForm;
class DiagnosticsDock;
class SimulationController;
class TimelineDock;
class Viewport;
class ObjectsDock;

/// The main window: viewport in the centre, Scene / Forces / Simulation docks, menus,
/// toolbars and the status bar. It owns the Document and the SimulationController and
/// wires one to the other: document changes go to the simulation thread as messages.
///
/// Every question it asks the user goes through a virtual hook (askSaveChanges, askOpenPath,
/// askSavePath, askRevert, showMessage), so tests answer them without modal dialogs.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    enum class SaveChoice { Save, Discard, Cancel };

    explicit MainWindow(const PluginRegistry& registry, QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return doc_; }
    SimulationController* simulation() const { return sim_; }
    Viewport* viewport() const { return viewport_; }
    ParamForm* sceneForm() const { return sceneForm_; }
    ParamForm* simulationForm() const { return simForm_; }
    ForceListWidget* forceList() const { return forces_; }
    /// An action by object name ("actionSave", "sceneAction:<id>", ...).
    QAction* action(const QString& name) const;

    // --- documents --------------------------------------------------------------------
    /// Starts on a description that did not come from a file (command line, tests).
    void startWith(const SceneDescription& d);
    bool newFromTemplate(const QString& sceneId);
    bool openFile(const QString& path);
    bool save();
    bool saveAs();
    bool revert();
    /// True when it is fine to drop the document (saved, discarded or unchanged).
    bool maybeSave();

    void setPlaying(bool playing);
    /// How the viewport draws cloths (View ▸ Draw Cloth As).
    void setViewMode(ViewMode mode);
    QStringList recentFiles() const;
    /// Dock sizes for the window's size (when no layout was saved, or after --size).
    void sizeDocksForWindow();
    /// Tells the user about a problem in a dialog (showMessage): e.g. the FILE telar was
    /// started with could not be opened.
    void reportProblem(const QString& title, const QString& text) { showMessage(title, text); }

    // --- timeline, exports, diagnostics, language (MainWindowTimeline.cpp) -------------
    TimelineDock* timeline() const { return timeline_; }
    DiagnosticsDock* diagnostics() const { return diagnostics_; }
    /// File ▸ Export Recording for the recording shown (or the last one recorded).
    void exportRecording();

protected:
    // Hooks (overridden by tests).
    virtual SaveChoice askSaveChanges();
    virtual QString askOpenPath();
    virtual QString askSavePath();
    virtual bool askRevert();
    virtual void showMessage(const QString& title, const QString& text);

    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void createStatusBar();
    void rebuildSceneForm();
    void rebuildSceneActions(const SceneInfoPtr& info);
    void syncToggleChecks(const SceneInfoPtr& info);
    void updateTitle();
    void updateStatus();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    void loadSimulation();
    void onSceneChanged(const SceneInfoPtr& info, bool fresh);
    void onHealthChanged(bool healthy, const QString& message);
    void onTexturesFailed(const QStringList& problems);
    /// Ctrl+Z / Ctrl+Shift+Z in an editor of a dock go to the document (eventFilter).
    bool handleEditorUndo(QObject* watched, QEvent* event);
    void readSettings();
    void fitDockToForm(QScrollArea* scroll);
    void writeSettings();
    void showPlugins();
    void showAbout();
    void storeCamera();
    /// Ctrl+click in the view: pins the particle, or unpins it when it is pinned.
    void togglePin(int cloth, int column, int row);
    /// View ▸ Frame Selected: the object selected in the Objects dock.
    void frameSelected();
    /// The viewport's force arrows from the description's forces.
    void updateForceMarkers();
    void releaseHeldKeys();
    void createTimeline();
    void addTimelineMenus();
    void retranslateUi();
    /// The Simulation dock's values, one per simulationKeys() entry.
    ParamValues simulationFormValues() const;
    /// Enables the solver knobs the chosen integrator uses (simulationKeyApplies).
    void updateSolverKnobs();

    const PluginRegistry& registry_;
    Document* doc_ = nullptr;
    SimulationController* sim_ = nullptr;
    Viewport* viewport_ = nullptr;
    ObjectsDock* objects_ = nullptr;
    ForceListWidget* forces_ = nullptr;
    ParamForm* sceneForm_ = nullptr;
    ParamForm* simForm_ = nullptr;
    QScrollArea* sceneScroll_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* newMenu_ = nullptr;
    QMenu* sceneMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QToolBar* mainToolBar_ = nullptr;
    QToolBar* sceneToolBar_ = nullptr;
    QAction* playAction_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QLabel* fpsLabel_ = nullptr;
    QLabel* spsLabel_ = nullptr;
    QLabel* particlesLabel_ = nullptr;
    QLabel* warningLabel_ = nullptr;
    QLabel* strainLabel_ = nullptr; ///< shown while the strain is above simulation.warnStrain

    struct HoldKey {
        QKeySequence key;
        QString id;
    };
    QList<HoldKey> holdKeys_;
    QSet<QString> held_;
    QStringList actionIds_;
    bool wantPlaying_ = true;
    QStringList toldTextureProblems_; ///< texture problems already shown in a dialog
    TimelineDock* timeline_ = nullptr;
    DiagnosticsDock* diagnostics_ = nullptr;
};

} // namespace telar::desktop
