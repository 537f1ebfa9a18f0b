#pragma once
// What the user does by hand, a part of the runner: pins set or cleared on particles and
// particles dragged, applied to the built world (see scene/Authoring.h for what they mean).
#include "physics/Types.h"
#include "scene/SceneDescription.h"
#include "util/Result.h"

#include <map>
#include <vector>

namespace telar {

namespace physics {
class World;
}
class SceneContext;

class ManualInput {
public:
    /// Whether d's pins and grabs name particles of the built world w; a failure names the
    /// entry and what the world has: "pins[1].column: 40 is outside cloth 0 (columns 0 to 31)".
    static Status check(const SceneDescription& d, const physics::World& w);
    /// Same for one grab (path: what the message calls it).
    static Status checkGrab(const DragEvent& e, const physics::World& w, const QString& path);

    /// After a (re)build: remembers the scene's own masses, applies d's pins (checked) and
    /// arms d's scripted drags; drops what is held and queued. Extra scheduled events stay.
    void install(physics::World& w, SceneContext& ctx, const SceneDescription& d);
    /// Live: the world's pins become the scene's own with `pins` on top. A pinned particle
    /// stops where it is; a cleared pin gives the particle its mass back.
    void applyPins(physics::World& w, SceneContext& ctx, const QList<PinEdit>& pins);

    /// A drag event for the next step (the user's mouse).
    void queue(const DragEvent& e) { queue_.push_back(e); }
    /// A drag event at its time (re-simulation of a recording); kept across rebuilds.
    void schedule(const DragEvent& e);
    /// Before the step from t to t + dt: fires the events due (scripted, scheduled, then
    /// queued) and steers the held particle to its target.
    void beforeStep(physics::World& w, double t, double dt, double eps);

    bool holding() const { return held_.active; }
    /// World index of the held particle (-1 when none) and its target.
    long heldParticle() const { return held_.active ? static_cast<long>(held_.particle) : -1; }
    const physics::Vec3& heldTarget() const { return held_.target; }
    /// Events taken since install() that the description does not hold (queued and
    /// scheduled ones), each with the time of the step it was applied before.
    const std::vector<DragEvent>& log() const { return log_; }

private:
    void fire(physics::World& w, const DragEvent& e);
    void release(physics::World& w);

    struct Held {
        bool active = false;
        physics::Index particle = 0;
        double invMass = 0.0; ///< what it had before it was grabbed
        physics::Vec3 target = physics::Vec3::Zero();
    };
    struct Timed {
        DragEvent event;
        bool fired = false;
    };
    std::vector<double> base_;                ///< the scene's own inverse masses after the build
    std::map<physics::Index, bool> applied_;  ///< particle → pinned, as set from the pins
    std::vector<Timed> scripted_, scheduled_; ///< in time order (stable)
    std::vector<DragEvent> queue_, log_;
    Held held_;
};

} // namespace telar
