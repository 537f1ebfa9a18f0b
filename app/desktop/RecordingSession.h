#pragma once
#include <QList>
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
///
/// Every recording finished in this session stays in the temporary folder until the
/// window closes (recordings()), so recording again or branching never loses one; a
/// branch names its parent.
class RecordingSession : public QObject {
    Q_OBJECT
public:
    struct Recording {
        QString path;        ///< the finished temporary .telarrec
        int number = 0;      ///< 1, 2, ... in this session
        int parent = 0;      ///< the recording it was branched from (0: none)
        double branchAt = 0; ///< s, the parent's time it was branched at
        std::uint64_t frames = 0;
        bool saved = false; ///< copied out with saveAs()
    };

    RecordingSession(SimulationController* sim, const PluginRegistry& registry,
                     QObject* parent = nullptr);
    ~RecordingSession() override;

    /// parent/branchAt: the recording this one continues from (0: a fresh one).
    bool start(double fps, QString* error, int parent = 0, double branchAt = 0.0);
    /// Finishes the temporary recording (finishedPath()).
    bool stop(QString* error);
    /// Drops the recording being written.
    void abort();
    bool isRecording() const { return recording_; }
    std::uint64_t frames() const { return frames_.load(); }
    /// The last finished recording, in the temporary folder (empty before the first).
    QString finishedPath() const { return finished_; }
    /// Every finished recording of this session, oldest first.
    const QList<Recording>& recordings() const { return finishedList_; }
    /// The finished recording at `path` (nullptr when it is not one of this session's).
    const Recording* recording(const QString& path) const;
    /// Finished recordings never saved (they go with the temporary folder).
    int unsavedCount() const;
    /// Copies the finished recording to `path` (through a temporary name).
    bool saveAs(const QString& path, QString* error);
    /// Copies the session's recording `from` (finishedPath() when empty) to `path`.
    bool saveAs(const QString& from, const QString& path, QString* error);

Q_SIGNALS:
    void recordingChanged(bool recording);

private:
    QPointer<SimulationController> sim_; ///< may go first when the window closes
    const PluginRegistry& registry_;
    std::unique_ptr<QTemporaryDir> dir_;
    std::unique_ptr<RunRecorder> recorder_; ///< touched on the simulation thread only
    std::atomic<std::uint64_t> frames_{0};
    std::atomic<bool> failed_{false};
    std::atomic<bool> armed_{false}; ///< the step hook records (set with frame 0)
    bool recording_ = false;
    int serial_ = 0;
    int parent_ = 0;
    double branchAt_ = 0.0;
    QString finished_;
    QList<Recording> finishedList_;
};

} // namespace telar::desktop
