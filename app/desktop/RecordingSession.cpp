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

bool RecordingSession::start(double fps, QString* error) {
    if (recording_)
        return true;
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
    sim_->withRunner([&](Runner& r) {
        ok = rec->start(r, registry_, path, fps, &message);
        if (ok)
            frames_ = rec->writer().frameCount();
    });
    if (!ok) {
        recorder_.reset();
        *error = message;
        return false;
    }
    sim_->setStepHook([this, rec](const Runner& r) {
        if (failed_)
            return;
        if (!rec->afterStep(r))
            failed_ = true;
        frames_ = rec->writer().frameCount();
    });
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
    sim_->withRunner([&](Runner& r) { ok = !failed_ && rec->finish(r, &message); });
    if (failed_)
        message = rec->error();
    recorder_.reset();
    recording_ = false;
    Q_EMIT recordingChanged(false);
    if (!ok) {
        *error = message;
        return false;
    }
    finished_ = path;
    return true;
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

bool RecordingSession::saveAs(const QString& path, QString* error) const {
    if (finished_.isEmpty()) {
        *error = tr("there is no finished recording to save");
        return false;
    }
    if (QDir::cleanPath(path) == QDir::cleanPath(finished_))
        return true;
    // Through a fresh temporary, renamed into place: never through a planted link, and a
    // failure leaves `path` as it was.
    return SafeFile::copy(finished_, path, error);
}

} // namespace telar::desktop
