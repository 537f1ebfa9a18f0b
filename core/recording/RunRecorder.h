#pragma once
// Records a Runner's run into a .telarrec: hooked after every dt step (runScene's perStep,
// or the app's simulation thread), it writes a frame whenever the next frame time (one per
// 1/fps simulated seconds, the first at the start) has been reached, and every action the
// runner applied since the last step. The scene description at the start is stored with
// the recording (SceneFile::serialize), so a recording can be re-simulated: same
// description + same actions at the same times = the same frames (resimulate()).
#include "RecordingWriter.h"

#include <QString>

#include <cstdint>

class QIODevice;

namespace telar {

class PluginRegistry;
class RecordingReader;
class Runner;

class RunRecorder {
public:
    /// The recording's header for the runner's current scene (topology, look, description).
    static RecordingInfo infoFor(const Runner& runner, const PluginRegistry& reg, double fps);

    /// The frame rate a recording can have: at most one frame per dt step, so `fps` above
    /// 1/dt gives 1/dt (the file's label then matches its frames).
    static double recordableFps(double fps, double dt);

    /// Starts recording into `path` and writes the current state as frame 0. An fps above
    /// 1/dt records at 1/dt (recordableFps; writer().info().fps says which).
    Status start(const Runner& runner, const PluginRegistry& reg, const QString& path, double fps);
    /// Same into a caller-owned device.
    Status start(const Runner& runner, const PluginRegistry& reg, QIODevice* device, double fps);
    /// Call after every step. False once writing failed (error() says why).
    bool afterStep(const Runner& runner);
    /// Writes the actions not yet written and closes the recording.
    Status finish(const Runner& runner);
    void abort() { writer_.abort(); }

    QString error() const { return error_; }
    /// True when recording failed for an OS reason (a write failed, the file cannot be made).
    bool ioError() const { return writer_.ioError(); }
    const RecordingWriter& writer() const { return writer_; }

    /// Re-runs a recording from its own scene description and actions and records the
    /// result into `out`, with the same fps and frame count. With a deterministic
    /// simulation the bytes equal the original's.
    static Status resimulate(const RecordingReader& rec, const PluginRegistry& reg, QIODevice* out);

private:
    Status begin(const Runner& runner);
    /// error_ as a Failure (Io when the writer's was the OS's).
    Failure failure() const;
    void logActions(const Runner& runner);

    RecordingWriter writer_;
    double fps_ = 30.0;
    double t0_ = 0.0;
    std::uint64_t nextFrame_ = 0;
    std::size_t actionsSeen_ = 0;
    std::size_t dragsSeen_ = 0;
    QString error_;
};

} // namespace telar
