#include "RecordingSession.h"

#include "SimulationController.h"

#include "io/SafeFile.h"
#include "recording/RunRecorder.h"
#include "runner/Runner.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

namespace telar::desktop {

RecordingSession::RecordingSession(SimulationController* sim, const PluginRegistry& registry,
                                   QObject* parent)
    : QObject(parent), sim_(sim), registry_(registry) {}

RecordingSession::~RecordingSession() {
    if (recording_)
        abort();
}

bool RecordingSession::start(double fps, QString* error, int parent, double branchAt) {
    if (recording_)
        return true;
    parent_ = parent;
    branchAt_ = branchAt;
    if (!dir_) {
        dir_ = std::make_unique<QTemporaryDir>(QDir::tempPath() + QStringLiteral("/telar-XXXXXX"));
        if (!dir_->isValid()) {
            *error = tr("cannot create a temporary folder for the recording: %1")
                         .arg(dir_->errorString());
            dir_.reset();
            return false;
        }
    }
    const QString path = dir_->filePath(QStringLiteral("recording-%1.telarrec").arg(++serial_));
    recorder_ = std::make_unique<RunRecorder>();
    bool ok = false;
    QString message;
    frames_ = 0;
    failed_ = false;
    RunRecorder* rec = recorder_.get();
    // The hook goes in first, disarmed, and is armed on the simulation thread by the call
    // that writes frame 0: no step runs between the two unrecorded (a tick in between
    // would skip the frames due meanwhile and put every later frame off its 1/fps slot).
    armed_ = false;
    sim_->setStepHook([this, rec](const Runner& r) {
        if (!armed_ || failed_)
            return;
        if (!rec->afterStep(r))
            failed_ = true;
        frames_ = rec->writer().frameCount();
    });
    sim_->withRunner([&](Runner& r) {
        ok = rec->start(r, registry_, path, fps).into(&message);
        if (ok) {
            frames_ = rec->writer().frameCount();
            armed_ = true;
        }
    });
    if (!ok) {
        sim_->setStepHook({});
        recorder_.reset();
        *error = message;
        return false;
    }
    recording_ = true;
    Q_EMIT recordingChanged(true);
    return true;
}

bool RecordingSession::stop(QString* error) {
    if (!recording_)
        return false;
    sim_->setStepHook({});
    bool ok = false;
    QString message;
    RunRecorder* rec = recorder_.get();
    const QString path = rec->writer().path();
    sim_->withRunner([&](Runner& r) { ok = !failed_ && rec->finish(r).into(&message); });
    if (failed_)
        message = rec->error();
    recorder_.reset();
    recording_ = false;
    Q_EMIT recordingChanged(false);
    if (!ok) {
        *error = message;
        return false;
    }
    finished_ = path; // the writer renamed its temporary to it
    Recording r;
    r.path = path;
    r.number = serial_;
    r.parent = parent_;
    r.branchAt = branchAt_;
    r.frames = frames_.load();
    finishedList_.append(r);
    return true;
}

const RecordingSession::Recording* RecordingSession::recording(const QString& path) const {
    for (const Recording& r : finishedList_)
        if (QDir::cleanPath(r.path) == QDir::cleanPath(path))
            return &r;
    return nullptr;
}

int RecordingSession::unsavedCount() const {
    int n = 0;
    for (const Recording& r : finishedList_)
        n += r.saved ? 0 : 1;
    return n;
}

void RecordingSession::abort() {
    if (!recording_)
        return;
    RunRecorder* rec = recorder_.get();
    if (sim_) {
        sim_->setStepHook({});
        sim_->withRunner([&](Runner&) { rec->abort(); });
    } else {
        rec->abort(); // the simulation thread has ended
    }
    recorder_.reset();
    recording_ = false;
    Q_EMIT recordingChanged(false);
}

bool RecordingSession::saveAs(const QString& path, QString* error) {
    return saveAs(finished_, path, error);
}

bool RecordingSession::saveAs(const QString& fromPath, const QString& path, QString* error) {
    const QString from = fromPath.isEmpty() ? finished_ : fromPath;
    if (from.isEmpty()) {
        *error = tr("there is no finished recording to save");
        return false;
    }
    auto markSaved = [&] {
        for (Recording& r : finishedList_)
            if (QDir::cleanPath(r.path) == QDir::cleanPath(from))
                r.saved = true;
    };
    if (QDir::cleanPath(path) == QDir::cleanPath(from)) {
        markSaved();
        return true;
    }
    // Through a fresh temporary, renamed into place: never through a planted link, and a
    // failure leaves `path` as it was.
    if (!SafeFile::copy(from, path).into(error))
        return false;
    markSaved();
    return true;
}

} // namespace telar::desktop
