#pragma once
#include "SceneInfo.h"

#include <QElapsedTimer>
#include <QObject>

#include <memory>

class QTimer;

namespace telar {
class PluginRegistry;
class RecordingReader;
} // namespace telar

namespace telar::desktop {

/// Plays a .telarrec: a playhead in simulated time moved by wall time × speed, optionally
/// looping. Frames are read on demand (RecordingReader seeks to one frame), so a long
/// recording costs one frame of memory.
class PlaybackController : public QObject {
    Q_OBJECT
public:
    explicit PlaybackController(const PluginRegistry& registry, QObject* parent = nullptr);
    ~PlaybackController() override;

    /// Opens a recording and shows its first frame. *note: a remark for the status bar.
    bool open(const QString& path, QString* error, QString* note = nullptr);
    void close();
    bool isOpen() const;
    QString path() const { return path_; }
    const RecordingReader& reader() const { return *reader_; }
    SceneInfoPtr scene() const { return scene_; }

    FramePtr frame() const { return frame_; }
    std::uint64_t frameIndex() const { return index_; }
    std::uint64_t frameCount() const;
    double time() const { return time_; }
    double startTime() const;
    double endTime() const;

    void seek(double t);
    void seekFrame(std::uint64_t k);
    void setPlaying(bool playing);
    bool isPlaying() const { return playing_; }
    void setSpeed(double speed) { speed_ = speed; }
    double speed() const { return speed_; }
    void setLoop(bool loop) { loop_ = loop; }
    bool loops() const { return loop_; }

Q_SIGNALS:
    void frameChanged();
    void playingChanged(bool playing);
    void opened();
    void closed();

private:
    void tick();
    void show(std::uint64_t k, double t);

    const PluginRegistry& registry_;
    std::unique_ptr<RecordingReader> reader_;
    QString path_;
    SceneInfoPtr scene_;
    FramePtr frame_;
    std::uint64_t index_ = 0;
    double time_ = 0.0;
    double speed_ = 1.0;
    bool loop_ = false;
    bool playing_ = false;
    QTimer* timer_ = nullptr;
    QElapsedTimer wall_;
};

} // namespace telar::desktop
