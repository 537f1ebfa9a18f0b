#include "RunRecorder.h"

#include "RecordingReader.h"
#include "runner/RunScene.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace telar {
namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("RunRecorder", s);
}
} // namespace

RecordingInfo RunRecorder::infoFor(const Runner& runner, const PluginRegistry& reg, double fps) {
    RecordingInfo info = RecordingInfo::fromWorld(runner.world(), runner.look());
    info.appVersion = QStringLiteral(TELAR_VERSION);
    info.sceneId = runner.description().sceneId;
    info.fps = fps;
    info.dt = runner.description().simulation.dt;
    // About one chunk per simulated second, but at most ~4 MiB per chunk so that a crash
    // loses little and the writer's buffer stays small.
    const std::uint64_t perChunkCap = std::max<std::uint64_t>(1, (4u << 20) / info.frameSize());
    info.framesPerChunk =
        std::uint32_t(std::clamp<std::uint64_t>(std::uint64_t(std::ceil(fps)), 1, perChunkCap));
    info.sceneDescription = SceneFile::serialize(runner.description(), reg);
    return info;
}

double RunRecorder::recordableFps(double fps, double dt) {
    if (!(dt > 0.0) || !(fps > 0.0))
        return fps;
    // A relative tolerance: 1 / (1/60) need not give back exactly 60.
    return fps * dt > 1.0 + 1e-9 ? 1.0 / dt : fps;
}

Status RunRecorder::start(const Runner& runner, const PluginRegistry& reg, const QString& path,
                          double fps) {
    fps = recordableFps(fps, runner.description().simulation.dt);
    fps_ = fps;
    if (Status s = writer_.open(path, infoFor(runner, reg, fps)); !s)
        return s;
    return begin(runner);
}

Status RunRecorder::start(const Runner& runner, const PluginRegistry& reg, QIODevice* device,
                          double fps) {
    fps = recordableFps(fps, runner.description().simulation.dt);
    fps_ = fps;
    if (Status s = writer_.open(device, infoFor(runner, reg, fps)); !s)
        return s;
    return begin(runner);
}

Failure RunRecorder::failure() const {
    return Failure{error_, writer_.ioError() ? Failure::Kind::Io : Failure::Kind::Invalid};
}

Status RunRecorder::begin(const Runner& runner) {
    error_.clear();
    t0_ = runner.time();
    nextFrame_ = 0;
    actionsSeen_ = runner.actionLog().size();
    dragsSeen_ = runner.dragLog().size();
    if (!afterStep(runner)) {
        const Failure f = failure();
        writer_.abort();
        return f;
    }
    return Status::success();
}

void RunRecorder::logActions(const Runner& runner) {
    const auto& log = runner.actionLog();
    if (log.size() < actionsSeen_) // the scene was rebuilt: its log starts again
        actionsSeen_ = 0;
    for (; actionsSeen_ < log.size(); ++actionsSeen_) {
        const auto& a = log[actionsSeen_];
        // Fails only when the writer is not open; the next addFrame() or finish() says so.
        (void)writer_.addAction({a.time, a.id, a.on});
    }
    const auto& drags = runner.dragLog();
    if (drags.size() < dragsSeen_)
        dragsSeen_ = 0;
    for (; dragsSeen_ < drags.size(); ++dragsSeen_)
        (void)writer_.addDrag(drags[dragsSeen_]);
}

bool RunRecorder::afterStep(const Runner& runner) {
    if (!error_.isEmpty() || !writer_.isOpen())
        return false;
    logActions(runner);
    // Frame n is due at t0 + n/fps; a small tolerance absorbs the rounding of t += dt.
    const double eps = 1e-6 * std::max(runner.description().simulation.dt, 1e-9);
    const double t = runner.time();
    if (t + eps < t0_ + double(nextFrame_) / fps_)
        return true;
    if (Status s = writer_.addFrame(runner.snapshot()); !s) {
        error_ = s.error();
        return false;
    }
    // Skip frame times already passed (fps above 1/dt): at most one frame per step.
    while (t + eps >= t0_ + double(nextFrame_) / fps_)
        ++nextFrame_;
    return true;
}

Status RunRecorder::finish(const Runner& runner) {
    if (!error_.isEmpty()) {
        const Failure f = failure();
        writer_.abort();
        return f;
    }
    logActions(runner);
    return writer_.finish();
}

Status RunRecorder::resimulate(const RecordingReader& rec, const PluginRegistry& reg,
                               QIODevice* out) {
    const Result<SceneFile::Contents> parsed =
        SceneFile::parse(rec.info().sceneDescription, rec.name(), reg);
    if (!parsed)
        return Failure{
            tr("%1: its scene description cannot be used: %2").arg(rec.name(), parsed.error())};
    Runner runner(reg);
    if (Status s = runner.load(parsed->description); !s)
        return s;
    double end = rec.lastTime();
    for (const RecordedAction& a : rec.actions()) {
        if (Status s = runner.scheduleAction(a.time, a.id, a.on); !s)
            return s;
        end = std::max(end, a.time);
    }
    for (const RecordedDrag& e : rec.drags()) {
        if (Status s = runner.scheduleDrag(e); !s)
            return Failure{tr("%1: recorded %2").arg(rec.name(), s.error())};
        end = std::max(end, e.time);
    }
    RunRecorder recorder;
    if (Status s = recorder.start(runner, reg, out, rec.info().fps); !s)
        return s;
    runScene(runner, end - runner.time(), [&](const Runner& r) { recorder.afterStep(r); });
    return recorder.finish(runner);
}

} // namespace telar
