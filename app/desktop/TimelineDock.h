#pragma once
#include <QDockWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace telar::desktop {

class MainWindow;
class PlaybackController;
class RecordingSession;

/// The Timeline dock: Record (toggle), Play/Pause, a scrub slider, time and frame, speed
/// (0.25× to 4×), loop, and "Resume Here" (branch the simulation from the frame shown).
///
/// Live mode: the viewport shows the simulation; Record streams it to a temporary
/// .telarrec. Playback mode (after Stop, or File ▸ Open Recording): the viewport shows the
/// recording's frames; "Live" goes back to the simulation.
class TimelineDock : public QDockWidget {
    Q_OBJECT
public:
    explicit TimelineDock(MainWindow* window);
    ~TimelineDock() override;

    PlaybackController* playback() const { return playback_; }
    RecordingSession* recorder() const { return session_; }
    bool inPlayback() const;

    bool startRecording();
    /// Stops and opens the recording for playback; nothing modal: the status bar says how
    /// to keep it, and closing the window asks about recordings never saved.
    bool stopRecording();
    bool openRecording(const QString& path);
    bool saveRecordingAs(const QString& path = QString());
    /// Branch: resume the simulation from the frame shown, with the document's parameters;
    /// a new recording starts from there when `record` (the recording branched from is
    /// kept, as its parent); it plays at once when `play`. The re-simulation runs on the
    /// simulation thread with a progress dialog while the window keeps answering; a second
    /// call while one runs is refused (false).
    bool resumeHere(bool record = true, bool play = true);
    bool isBranching() const { return branching_; }
    /// Back to the live simulation (closes the playback).
    void goLive();

    /// Asked for paths (tests replace them).
    std::function<QString()> askSavePath;
    std::function<QString()> askOpenPath;
    /// Closing with recordings never saved: true = drop them (the default asks).
    std::function<bool(int unsaved)> askDiscardRecordings;
    /// True when the window may close: no unsaved recording, or the user lets them go.
    bool maybeDiscardRecordings();
    /// Called while a branch re-simulates (tests); the share done, 0 to 1.
    std::function<void(double)> onBranchProgress;

Q_SIGNALS:
    void message(const QString& text);
    void modeChanged(bool playback);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void updateControls();
    void onFrame();
    void updateRecordingList();

    MainWindow* window_;
    PlaybackController* playback_;
    RecordingSession* session_;
    QToolButton* record_ = nullptr;
    QToolButton* play_ = nullptr;
    QToolButton* resume_ = nullptr;
    QToolButton* live_ = nullptr;
    QSlider* slider_ = nullptr;
    QLabel* time_ = nullptr;
    QLabel* frame_ = nullptr;
    QLabel* speedLabel_ = nullptr;
    QComboBox* speed_ = nullptr;
    QCheckBox* loop_ = nullptr;
    QComboBox* recordings_ = nullptr;
    bool wasPlayingLive_ = false;
    bool branching_ = false;
};

} // namespace telar::desktop
