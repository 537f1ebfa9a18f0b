#pragma once
#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <cstdint>
#include <memory>

class QTemporaryDir;

namespace telar {
class PluginRegistry;
class RunRecorder;
} // namespace telar

namespace telar::desktop {

class SimulationController;

/// Records the live simulation into a temporary .telarrec (RunRecorder hooked after every
/// step on the simulation thread): frames stream to disk chunk by chunk, so a long
/// recording does not fill memory. stop() finishes the file; saveAs() copies it out.
class RecordingSession : public QObject {
    Q_OBJECT
public:
    RecordingSession(SimulationController* sim, const PluginRegistry& registry,
                     QObject* parent = nullptr);
    ~RecordingSession() override;

    bool start(double fps, QString* error);
    /// Finishes the temporary recording (finishedPath()).
    bool stop(QString* error);
    /// Drops the recording being written.
    void abort();
    bool isRecording() const { return recording_; }
    std::uint64_t frames() const { return frames_.load(); }
    /// The last finished recording, in the temporary folder (empty before the first).
    QString finishedPath() const { return finished_; }
    /// Copies the finished recording to `path` (through a temporary name).
    bool saveAs(const QString& path, QString* error) const;

Q_SIGNALS:
    void recordingChanged(bool recording);

private:
    QPointer<SimulationController> sim_; ///< may go first when the window closes
    const PluginRegistry& registry_;
    std::unique_ptr<QTemporaryDir> dir_;
    std::unique_ptr<RunRecorder> recorder_; ///< touched on the simulation thread only
    std::atomic<std::uint64_t> frames_{0};
    std::atomic<bool> failed_{false};
    bool recording_ = false;
    int serial_ = 0;
    QString finished_;
};

} // namespace telar::desktop
