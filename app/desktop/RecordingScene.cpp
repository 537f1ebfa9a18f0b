#include "RecordingScene.h"

#include "physics/World.h"
#include "plugin/PluginRegistry.h"
#include "recording/RecordingReader.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace telar::desktop {

namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("RecordingScene", s);
}

std::shared_ptr<SceneInfo> infoFromTopology(const RecordingInfo& ri) {
    auto info = std::make_shared<SceneInfo>();
    info->sceneId = ri.sceneId;
    for (const RecordingInfo::Cloth& c : ri.cloths) {
        ClothTopology t;
        t.name = c.name;
        // Not a grid (or unknown): one row, so count() matches the vertex count.
        const bool grid = c.width * c.height == c.vertexCount && c.vertexCount > 0;
        t.width = grid ? int(c.width) : int(c.vertexCount);
        t.height = grid ? int(c.height) : 1;
        t.triangles = c.triangles;
        t.uvs = c.uvs;
        t.uvs.resize(c.vertexCount);
        info->particles += c.vertexCount;
        info->cloths.push_back(std::move(t));
    }
    info->look = ri.look;
    return info;
}
} // namespace

std::optional<SceneDescription> descriptionOfRecording(const RecordingReader& rec,
                                                       const PluginRegistry& reg, QString* error) {
    const Result<SceneFile::Contents> parsed =
        SceneFile::parse(rec.info().sceneDescription, rec.name(), reg);
    if (!parsed) {
        (void)parsed.into(error);
        return std::nullopt;
    }
    return parsed->description;
}

SceneInfoPtr sceneInfoOfRecording(const RecordingReader& rec, const PluginRegistry& reg,
                                  QString* note) {
    auto recorded = infoFromTopology(rec.info());
    const QString id = rec.info().sceneId;
    if (!reg.scene(id)) {
        if (note)
            *note = tr("Scene plugin '%1' is not installed: showing the look stored in the "
                       "recording")
                        .arg(id);
        return recorded;
    }
    QString error;
    const auto desc = descriptionOfRecording(rec, reg, &error);
    Runner runner(reg);
    if (!desc || !runner.load(*desc).into(&error)) {
        if (note)
            *note = tr("The scene '%1' could not be rebuilt (%2): showing the look stored in "
                       "the recording")
                        .arg(id, error);
        return recorded;
    }
    auto built = SceneInfo::fromRunner(runner);
    if (!sameTopology(*built, *recorded) || built->look.bodies.size() != rec.info().bodies.size()) {
        if (note)
            *note = tr("The installed '%1' plugin builds a different mesh: showing the look "
                       "stored in the recording")
                        .arg(id);
        return recorded;
    }
    return built;
}

double positionError(const Runner& runner, const FrameSnapshot& frame) {
    const physics::World& w = runner.world();
    const auto& x = w.state().x;
    double worst = 0.0;
    if (frame.cloths.size() != w.cloths().size())
        return INFINITY;
    for (std::size_t c = 0; c < w.cloths().size(); ++c) {
        const physics::Cloth& cloth = w.cloths()[c];
        const auto& p = frame.cloths[c].positions;
        if (p.size() != cloth.count() * 3)
            return INFINITY;
        for (std::size_t k = 0; k < cloth.count(); ++k)
            for (int d = 0; d < 3; ++d)
                worst = std::max(worst, std::abs(x[cloth.first + k][d] - double(p[k * 3 + d])));
    }
    return worst;
}

namespace {
/// runner.advanceTo(t) in slices, reporting the share of [from, to] done as `from + share`.
/// The same steps as one advanceTo(t): each slice stops at the first step past its end.
void advanceReporting(Runner& runner, double t, double from, double to,
                      const std::function<void(double)>& progress) {
    constexpr int kSlices = 100;
    const double t0 = runner.time();
    for (int i = 1; i <= kSlices && runner.healthy(); ++i) {
        runner.advanceTo(i == kSlices ? t : t0 + (t - t0) * i / kSlices);
        if (progress)
            progress(from + (to - from) * i / kSlices);
    }
}
/// The recording's drag events before time t, scheduled in `runner` (an event naming a
/// particle the scene does not have is dropped, as if not taken).
void scheduleDrags(Runner& runner, const RecordingReader& rec, double t) {
    for (const RecordedDrag& e : rec.drags())
        if (e.time < t - 1e-12)
            (void)runner.scheduleDrag(e);
}
} // namespace

bool branchRunner(Runner& runner, const RecordingReader& rec, std::uint64_t k,
                  const SceneDescription& current, const PluginRegistry& reg, QString* note,
                  QString* error, const std::function<void(double)>& progress) {
    if (progress)
        progress(0.0);
    FrameSnapshot frame;
    if (Status read = rec.readFrame(k, &frame, false); !read)
        return read.into(error);
    const auto original = descriptionOfRecording(rec, reg, error);
    if (!original)
        return false;
    // Re-run the recording to frame k: exact state when it reproduces the frame.
    Runner rerun(reg);
    if (!rerun.load(*original).into(error))
        return false;
    for (const RecordedAction& a : rec.actions())
        if (a.time < frame.time - 1e-12)
            (void)rerun.scheduleAction(a.time, a.id, a.on); // an unknown id: as if not taken
    scheduleDrags(rerun, rec, frame.time);
    advanceReporting(rerun, frame.time, 0.0, 0.5, progress);
    // Positions are stored as float: a reproduced frame agrees to float rounding.
    const bool reproduced = rerun.healthy() && positionError(rerun, frame) < 1e-5;

    if (reproduced) {
        if (!runner.load(*original).into(error))
            return false;
        for (const RecordedAction& a : rec.actions())
            if (a.time < frame.time - 1e-12)
                (void)runner.scheduleAction(a.time, a.id, a.on);
        scheduleDrags(runner, rec, frame.time);
        advanceReporting(runner, frame.time, 0.5, 1.0, progress);
        if (runner.holding())
            runner.release(); // the branch goes on from here without the recorded hand
        const double t = runner.time();
        if (!runner.apply(current).into(error))
            return false;
        if (runner.time() >= t - 1e-12) {
            if (note)
                note->clear();
            return true; // every change applied live: the exact state, new parameters
        }
        // A rebuild parameter changed: the scene restarted; transfer the state below.
    } else if (!runner.load(current).into(error)) {
        return false;
    }
    if (runner.time() != 0.0 && !runner.load(current).into(error))
        return false;

    physics::World& w = runner.world();
    if (w.cloths().size() != frame.cloths.size()) {
        *error = tr("cannot resume: the scene now has %1 cloth(s), the recording %2")
                     .arg(w.cloths().size())
                     .arg(frame.cloths.size());
        return false;
    }
    FrameSnapshot previous;
    const bool havePrevious = k > 0 && rec.readFrame(k - 1, &previous, false);
    const double dtFrames = havePrevious ? frame.time - previous.time : 0.0;
    auto& x = w.state().x;
    auto& v = w.state().v;
    const auto& rx = rerun.world().state().x;
    const auto& rv = rerun.world().state().v;
    const bool sameParticles = rx.size() == x.size();
    for (std::size_t c = 0; c < w.cloths().size(); ++c) {
        const physics::Cloth& cloth = w.cloths()[c];
        const auto& p = frame.cloths[c].positions;
        if (p.size() != cloth.count() * 3) {
            *error = tr("cannot resume: cloth %1 now has %2 particles, the recording %3 (a "
                        "mesh-size parameter changed)")
                         .arg(c + 1)
                         .arg(cloth.count())
                         .arg(p.size() / 3);
            return false;
        }
        for (std::size_t i = 0; i < cloth.count(); ++i) {
            const std::size_t g = cloth.first + i;
            for (int d = 0; d < 3; ++d) {
                x[g][d] = double(p[i * 3 + d]);
                if (reproduced && sameParticles)
                    v[g][d] = rv[g][d];
                else if (havePrevious && dtFrames > 0.0)
                    v[g][d] =
                        (double(p[i * 3 + d]) - double(previous.cloths[c].positions[i * 3 + d])) /
                        dtFrames;
                else
                    v[g][d] = 0.0;
            }
        }
    }
    for (std::size_t b = 0; b < std::min(w.bodies().size(), frame.bodies.size()); ++b)
        w.bodies()[b].x = frame.bodies[b].position;
    w.setTime(frame.time);
    if (SceneController* from = rerun.controller())
        if (SceneController* to = runner.controller())
            to->restoreState(*runner.context(), from->saveState());
    if (note)
        *note = reproduced ? tr("Resumed with a rebuilt scene: state copied from the frame")
                           : tr("The recording does not re-run to this frame (it had live "
                                "edits): velocities estimated from the frames");
    return true;
}

} // namespace telar::desktop
