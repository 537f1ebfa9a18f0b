#include "TimelineDock.h"

#include "Document.h"
#include "MainWindow.h"
#include "PlaybackController.h"
#include "RecordingScene.h"
#include "RecordingSession.h"
#include "SimulationController.h"
#include "Viewport.h"

#include "io/SafeFile.h"
#include "recording/RecordingReader.h"
#include "runner/Runner.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

#include <atomic>
#include <memory>

namespace telar::desktop {

namespace {
constexpr double kRecordFps = 30.0;
const double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};

QString recordingFilter() {
    return QCoreApplication::translate("TimelineDock",
                                       "Telar recordings (*.telarrec);;All files (*)");
}
} // namespace

TimelineDock::TimelineDock(MainWindow* window)
    : QDockWidget(window), window_(window),
      playback_(new PlaybackController(window->document()->registry(), this)),
      session_(new RecordingSession(window->simulation(), window->document()->registry(), this)) {
    setObjectName(QStringLiteral("timelineDock"));
    auto* w = new QWidget(this);
    auto* row = new QHBoxLayout(w);
    row->setContentsMargins(4, 2, 4, 2);
    auto button = [&](const char* name, QStyle::StandardPixmap icon, bool checkable) {
        auto* b = new QToolButton(w);
        b->setObjectName(QLatin1String(name));
        b->setIcon(style()->standardIcon(icon));
        b->setCheckable(checkable);
        b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
        row->addWidget(b);
        return b;
    };
    record_ = button("timelineRecord", QStyle::SP_DialogNoButton, true);
    record_->setStyleSheet(
        QStringLiteral("QToolButton:checked { color: white; background: #c62828; }"));
    play_ = button("timelinePlay", QStyle::SP_MediaPlay, true);
    slider_ = new QSlider(Qt::Horizontal, w);
    slider_->setObjectName(QStringLiteral("timelineSlider"));
    // The slider is what gives way in a narrow window (the row fits 1024 px in Spanish).
    slider_->setMinimumWidth(120);
    row->addWidget(slider_, 1);
    time_ = new QLabel(w);
    time_->setObjectName(QStringLiteral("timelineTime"));
    time_->setMinimumWidth(90);
    row->addWidget(time_);
    frame_ = new QLabel(w);
    frame_->setObjectName(QStringLiteral("timelineFrame"));
    frame_->setMinimumWidth(110);
    row->addWidget(frame_);
    speedLabel_ = new QLabel(w);
    row->addWidget(speedLabel_);
    speed_ = new QComboBox(w);
    speed_->setObjectName(QStringLiteral("timelineSpeed"));
    for (double s : kSpeeds)
        speed_->addItem(QStringLiteral("%1×").arg(s), s);
    speed_->setCurrentIndex(2);
    row->addWidget(speed_);
    loop_ = new QCheckBox(w);
    loop_->setObjectName(QStringLiteral("timelineLoop"));
    row->addWidget(loop_);
    resume_ = button("timelineResume", QStyle::SP_MediaSeekForward, false);
    live_ = button("timelineLive", QStyle::SP_BrowserReload, false);
    recordings_ = new QComboBox(w);
    recordings_->setObjectName(QStringLiteral("timelineRecordings"));
    // Its items are long ("Recording 2 (from 1 at 3.50 s) · 181 frames · not saved"): the
    // list opens wide, the box stays narrow.
    recordings_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    recordings_->setMinimumContentsLength(12);
    row->addWidget(recordings_);
    setWidget(w);

    askSavePath = [this] {
        return QFileDialog::getSaveFileName(
            this, tr("Save Recording As"), QStringLiteral("recording.telarrec"), recordingFilter());
    };
    askOpenPath = [this] {
        return QFileDialog::getOpenFileName(this, tr("Open Recording"), QString(),
                                            recordingFilter());
    };
    askDiscardRecordings = [this](int unsaved) {
        return QMessageBox::question(
                   this, tr("Unsaved Recordings"),
                   tr("%n recording(s) of this session were never saved and will be lost. "
                      "Close anyway?",
                      nullptr, unsaved),
                   QMessageBox::Discard | QMessageBox::Cancel,
                   QMessageBox::Cancel) == QMessageBox::Discard;
    };

    connect(record_, &QToolButton::clicked, this, [this](bool on) {
        if (on)
            startRecording();
        else
            stopRecording();
    });
    connect(play_, &QToolButton::clicked, this, [this](bool on) {
        if (inPlayback())
            playback_->setPlaying(on);
        else
            window_->setPlaying(on);
    });
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (inPlayback() && std::uint64_t(v) != playback_->frameIndex())
            playback_->seekFrame(std::uint64_t(v));
    });
    connect(speed_, &QComboBox::currentIndexChanged, this,
            [this] { playback_->setSpeed(speed_->currentData().toDouble()); });
    connect(loop_, &QCheckBox::toggled, playback_, &PlaybackController::setLoop);
    connect(resume_, &QToolButton::clicked, this, [this] { resumeHere(); });
    connect(live_, &QToolButton::clicked, this, &TimelineDock::goLive);
    connect(recordings_, &QComboBox::activated, this, [this](int index) {
        const QString path = recordings_->itemData(index).toString();
        if (!path.isEmpty() && path != playback_->path())
            openRecording(path);
    });
    connect(playback_, &PlaybackController::frameChanged, this, &TimelineDock::onFrame);
    connect(playback_, &PlaybackController::playingChanged, this, &TimelineDock::updateControls);
    connect(window_->simulation(), &SimulationController::playingChanged, this,
            &TimelineDock::updateControls);
    connect(session_, &RecordingSession::recordingChanged, this, &TimelineDock::updateControls);
    auto* liveTimer = new QTimer(this);
    connect(liveTimer, &QTimer::timeout, this, [this] {
        if (!inPlayback())
            onFrame();
    });
    liveTimer->start(100);
    retranslateUi();
    updateControls();
}

TimelineDock::~TimelineDock() {
    session_->abort();
}

bool TimelineDock::inPlayback() const {
    return playback_->isOpen();
}

void TimelineDock::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDockWidget::changeEvent(event);
}

void TimelineDock::retranslateUi() {
    setWindowTitle(tr("Timeline"));
    record_->setText(tr("Record"));
    record_->setToolTip(tr("Record the simulation to a temporary recording; stop to keep it"));
    play_->setToolTip(tr("Play or pause (the recording when one is shown, else the simulation)"));
    slider_->setToolTip(tr("Scrub through the recording"));
    speedLabel_->setText(tr("Speed:"));
    speed_->setToolTip(tr("Playback speed"));
    loop_->setText(tr("Loop"));
    loop_->setToolTip(tr("Start again at the end of the recording"));
    resume_->setText(tr("Resume Here"));
    resume_->setToolTip(tr("Resume the simulation from this frame with the current parameters "
                           "(and record the new run)"));
    live_->setText(tr("Live"));
    live_->setToolTip(tr("Back to the live simulation"));
    recordings_->setToolTip(tr("The recordings of this session: choose one to show it"));
    updateRecordingList();
    updateControls();
}

void TimelineDock::updateRecordingList() {
    const QSignalBlocker block(recordings_);
    recordings_->clear();
    const auto& list = session_->recordings();
    for (const RecordingSession::Recording& r : list) {
        QString text = r.parent == 0 ? tr("Recording %1").arg(r.number)
                                     : tr("Recording %1 (from %2 at %3 s)")
                                           .arg(r.number)
                                           .arg(r.parent)
                                           .arg(r.branchAt, 0, 'f', 2);
        text += QStringLiteral(" · ") + tr("%n frame(s)", nullptr, int(r.frames));
        if (!r.saved)
            text += QStringLiteral(" · ") + tr("not saved");
        recordings_->addItem(text, r.path);
    }
    recordings_->setVisible(!list.isEmpty());
    // The box is narrow; its list is as wide as its longest item.
    recordings_->view()->setMinimumWidth(recordings_->view()->sizeHintForColumn(0) + 24);
    const int shown = recordings_->findData(playback_->path());
    recordings_->setCurrentIndex(shown >= 0 ? shown : recordings_->count() - 1);
}

bool TimelineDock::maybeDiscardRecordings() {
    if (session_->isRecording())
        stopRecording(); // a recording under way counts as one to keep or drop
    const int unsaved = session_->unsavedCount();
    return unsaved == 0 || !askDiscardRecordings || askDiscardRecordings(unsaved);
}

void TimelineDock::updateControls() {
    const bool pb = inPlayback();
    const bool playing = pb ? playback_->isPlaying() : window_->simulation()->isPlaying();
    {
        const QSignalBlocker b1(play_), b2(record_);
        play_->setChecked(playing);
        play_->setText(playing ? tr("Pause") : tr("Play"));
        play_->setIcon(
            style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
        record_->setChecked(session_->isRecording());
        record_->setText(session_->isRecording() ? tr("Stop") : tr("Record"));
    }
    record_->setEnabled(!pb && !branching_);
    slider_->setEnabled(pb && !branching_);
    speed_->setEnabled(pb);
    loop_->setEnabled(pb);
    resume_->setEnabled(pb && !branching_);
    live_->setEnabled(pb && !branching_);
    recordings_->setEnabled(!branching_ && !session_->isRecording());
    if (pb) {
        const QSignalBlocker b(slider_);
        slider_->setRange(0, int(playback_->frameCount()) - 1);
    }
    onFrame();
}

void TimelineDock::onFrame() {
    if (inPlayback()) {
        time_->setText(tr("%1 s").arg(playback_->time(), 0, 'f', 2));
        frame_->setText(
            tr("frame %1 / %2").arg(playback_->frameIndex() + 1).arg(playback_->frameCount()));
        const QSignalBlocker b(slider_);
        slider_->setValue(int(playback_->frameIndex()));
        return;
    }
    const FramePtr f = window_->simulation()->latestFrame();
    time_->setText(tr("%1 s").arg(f ? f->time : 0.0, 0, 'f', 2));
    frame_->setText(session_->isRecording() ? tr("● %n frame(s)", nullptr, int(session_->frames()))
                                            : tr("live"));
}

bool TimelineDock::startRecording() {
    if (inPlayback())
        goLive();
    QString error;
    if (!session_->start(kRecordFps, &error)) {
        Q_EMIT message(tr("Cannot record: %1").arg(error));
        updateControls();
        return false;
    }
    Q_EMIT message(tr("Recording…"));
    return true;
}

bool TimelineDock::stopRecording() {
    if (!session_->isRecording())
        return false;
    QString error;
    if (!session_->stop(&error)) {
        Q_EMIT message(tr("The recording failed: %1").arg(error));
        return false;
    }
    window_->setPlaying(false);
    updateRecordingList();
    if (!openRecording(session_->finishedPath()))
        return false;
    // No question here: the recording stays in the session's list until the window closes.
    Q_EMIT message(tr("Recorded %n frame(s) — File ▸ Save Recording As… keeps it", nullptr,
                      int(playback_->frameCount())));
    return true;
}

bool TimelineDock::openRecording(const QString& givenPath) {
    const QString path = givenPath.isEmpty() && askOpenPath ? askOpenPath() : givenPath;
    if (path.isEmpty())
        return false;
    if (session_->isRecording())
        stopRecording();
    const bool wasPlayback = inPlayback();
    QString error, note;
    if (!playback_->open(path, &error, &note)) {
        Q_EMIT message(tr("Cannot open the recording: %1").arg(error));
        return false;
    }
    if (!wasPlayback) {
        wasPlayingLive_ = window_->simulation()->isPlaying();
        window_->simulation()->setPlaying(false);
    }
    Viewport* view = window_->viewport();
    view->setScene(playback_->scene(), !wasPlayback);
    view->setFrameSource([pb = playback_] { return pb->frame(); });
    view->setFrame(playback_->frame());
    show();
    raise();
    if (!note.isEmpty())
        Q_EMIT message(note);
    updateRecordingList();
    updateControls();
    Q_EMIT modeChanged(true);
    return true;
}

bool TimelineDock::saveRecordingAs(const QString& givenPath) {
    if (session_->finishedPath().isEmpty() && !inPlayback()) {
        Q_EMIT message(tr("There is no recording to save: record one first"));
        return false;
    }
    QString path = givenPath.isEmpty() && askSavePath ? askSavePath() : givenPath;
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".telarrec");
    QString error;
    // The recording shown (opened or just recorded); else the last one recorded.
    bool ok = false;
    if (inPlayback() && session_->recording(playback_->path())) {
        ok = session_->saveAs(playback_->path(), path, &error);
    } else if (inPlayback() && playback_->path() != session_->finishedPath()) {
        ok = SafeFile::copy(playback_->path(), path).into(&error);
    } else {
        ok = session_->saveAs(path, &error);
    }
    if (!ok) {
        Q_EMIT message(tr("Cannot save the recording: %1").arg(error));
        return false;
    }
    updateRecordingList();
    Q_EMIT message(tr("Saved %1").arg(path));
    return true;
}

bool TimelineDock::resumeHere(bool record, bool play) {
    if (!inPlayback() || branching_)
        return false; // a second click while a branch re-simulates does nothing
    playback_->setPlaying(false);
    const std::uint64_t k = playback_->frameIndex();
    const double t = playback_->frame() ? playback_->frame()->time : playback_->time();
    const QString parentPath = playback_->path();
    const RecordingSession::Recording* parentRec = session_->recording(parentPath);
    const int parent = parentRec ? parentRec->number : 0;
    // The branch reads its own copy of the recording on the simulation thread; the
    // playback's reader stays the GUI thread's.
    auto reader = std::make_shared<RecordingReader>();
    if (!reader->open(parentPath)) {
        Q_EMIT message(tr("Cannot resume from frame %1: %2").arg(k + 1).arg(reader->error()));
        return false;
    }
    const SceneDescription current = window_->document()->description();
    const PluginRegistry& reg = window_->document()->registry();

    branching_ = true;
    updateControls();
    struct Outcome {
        std::atomic<double> progress{0.0};
        bool ok = false;
        QString note, error;
    };
    auto outcome = std::make_shared<Outcome>();
    QProgressDialog dialog(
        tr("Re-simulating the recording up to frame %1 (t = %2 s)…").arg(k + 1).arg(t, 0, 'f', 2),
        QString(), 0, 1000, window_);
    dialog.setObjectName(QStringLiteral("timelineBranchProgress"));
    dialog.setWindowTitle(tr("Resume Here"));
    dialog.setWindowModality(Qt::WindowModal); // the rest of the window waits, and answers
    dialog.setCancelButton(nullptr);
    dialog.setMinimumDuration(300);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    dialog.setValue(0);
    QEventLoop loop;
    bool finished = false;
    window_->simulation()->withRunnerAsync(
        [outcome, reader, k, current, &reg](Runner& r) {
            outcome->ok = branchRunner(r, *reader, k, current, reg, &outcome->note, &outcome->error,
                                       [outcome](double f) { outcome->progress = f; });
        },
        true,
        [&finished, &loop] {
            finished = true;
            loop.quit();
        });
    QTimer ticker;
    connect(&ticker, &QTimer::timeout, &dialog, [&] {
        const double f = outcome->progress.load();
        dialog.setValue(int(f * 1000));
        if (onBranchProgress)
            onBranchProgress(f);
    });
    ticker.start(50);
    if (!finished)
        loop.exec();
    ticker.stop();
    dialog.close();
    branching_ = false;
    if (!outcome->ok) {
        updateControls();
        Q_EMIT message(tr("Cannot resume from frame %1: %2").arg(k + 1).arg(outcome->error));
        return false;
    }
    wasPlayingLive_ = false;
    goLive();
    const QString from = parent > 0 ? tr("recording %1 is kept").arg(parent) : QString();
    QString text = outcome->note.isEmpty()
                       ? tr("Resumed from frame %1 (t = %2 s)").arg(k + 1).arg(t, 0, 'f', 2)
                       : outcome->note;
    if (!from.isEmpty())
        text += QStringLiteral("; ") + from;
    Q_EMIT message(text);
    if (record) {
        QString recError;
        if (!session_->start(kRecordFps, &recError, parent, t))
            Q_EMIT message(tr("Cannot record: %1").arg(recError));
    }
    window_->setPlaying(play);
    updateControls();
    return true;
}

void TimelineDock::goLive() {
    if (!inPlayback())
        return;
    playback_->close();
    Viewport* view = window_->viewport();
    SimulationController* sim = window_->simulation();
    if (sim->scene())
        view->setScene(sim->scene(), false);
    view->setFrameSource([sim] { return sim->latestFrame(); });
    if (sim->latestFrame())
        view->setFrame(sim->latestFrame());
    if (wasPlayingLive_)
        window_->setPlaying(true);
    updateControls();
    Q_EMIT modeChanged(false);
}

} // namespace telar::desktop
