#pragma once
#include "EditPlan.h"
#include "FrameSnapshot.h"
#include "RunSummary.h"
#include "SceneAssembly.h"
#include "params/ParamPath.h"
#include "scene/SceneDescription.h"

#include <QString>

#include <memory>
#include <optional>

namespace telar {

class PluginRegistry;

/// Builds a physics World from a SceneDescription through the plugins, steps it (calling
/// the scene's controller before every step), and applies actions and live edits between
/// steps. Not thread-safe: the app drives it from its simulation thread.
///
/// The runner steps and keeps the state; its other jobs are parts of their own, each tested
/// alone: SceneAssembly builds (plugins → world, forces, solver), EditPlan routes edits (what
/// an edit changes and needs), ActionSchedule schedules actions, RunSummary takes snapshots and
/// summaries.
class Runner {
public:
    explicit Runner(const PluginRegistry& registry);
    ~Runner();

    /// Builds the scene. On failure the old scene stays.
    Status load(const SceneDescription& d);
    /// Rebuilds from the current description (time back to 0).
    Status reset();
    const SceneDescription& description() const;

    physics::World& world();
    const physics::World& world() const;
    const SceneLook& look() const;
    const QList<SceneAction>& actions() const;
    double time() const;

    /// One dt (= `substeps` physics steps). Returns the issue if the world became unhealthy
    /// (the world keeps its last healthy state and further steps are refused).
    std::optional<physics::HealthIssue> step();
    /// Steps until time() >= t (the scheduled actions fire at their times).
    std::optional<physics::HealthIssue> advanceTo(double t);
    bool healthy() const;
    const std::optional<physics::HealthIssue>& issue() const;

    /// Queues an action applied before the next step. Unknown id → a failure naming the
    /// scene's actions.
    Status action(const QString& id, bool on);
    /// Schedules an action at simulated time t (telar-cli --action T:ID[:on|off]).
    Status scheduleAction(double t, const QString& id, bool on);

    /// Sets one value. What it needs follows the parameter's apply mode (live, forces,
    /// solver, rebuild) and the result says what was done; a failure names the key and the
    /// allowed values, and leaves the scene as it was.
    Result<EditEffect> edit(const ParamPath& path, const QVariant& value);
    /// Same from text (command line: "0.5", "on", "[1,2,3]", "rk4").
    Result<EditEffect> editText(const ParamPath& path, const QString& text);
    /// Replaces the whole description (undo/redo): live where possible, else rebuild.
    Result<EditEffect> apply(const SceneDescription& d);
    /// edit() and editText() with the path as text ("scene.gridWidth", "force.0.strength");
    /// a malformed force path names the scene's forces.
    Result<EditEffect> setValue(const QString& path, const QVariant& value);
    Result<EditEffect> setValueText(const QString& path, const QString& text);

    /// Drags (scene/Authoring.h): grabs particle (column, row) of cloth `cloth` and pulls it
    /// to `target` (m) from the next step on; a failure names what is not in the scene.
    Status grab(int cloth, int column, int row, const physics::Vec3& target);
    /// Moves the target of the particle held (nothing when none is held by then).
    Status moveGrab(const physics::Vec3& target);
    /// Lets go of the particle held, from the next step on.
    void release();
    bool holding() const;
    /// World index of the particle held, -1 when none.
    long heldParticle() const;
    /// A drag event at its time (re-simulating a recording); stays across rebuilds.
    Status scheduleDrag(const DragEvent& e);
    /// Drag events applied since the last load/rebuild that the description does not hold
    /// (the user's, the scheduled ones), with the times of the steps they came before.
    const std::vector<DragEvent>& dragLog() const;

    FrameSnapshot snapshot() const;
    RunSummary summary() const;

    /// Actions taken so far (time, id, on) for recordings.
    struct ActionEvent {
        double time;
        QString id;
        bool on;
    };
    const std::vector<ActionEvent>& actionLog() const;

    /// The scene plugin's controller (may be null), e.g. to save/restore its state.
    SceneController* controller();
    /// What the controller works through (null before a scene is loaded).
    SceneContext* context();
    /// The state of action `id`: what the scene's controller reports for a Toggle
    /// (SceneController::toggleState), else the last state sent (false before any). Lets a
    /// caller flip a Toggle and a check mark mirror the scene.
    bool actionState(const QString& id) const;
    /// dt steps taken since the last load/rebuild.
    std::uint64_t steps() const;
    /// Warnings of the last load (unknown keys kept, newer plugin versions).
    const QStringList& warnings() const;
    /// World force slot of description force `index`, or -1 when it is disabled / out of range.
    int worldForceSlot(int index) const;

private:
    /// Carries out a planned edit (EditPlan): live, new forces, new solver or a rebuild.
    Result<EditEffect> carryOut(const Result<EditPlan>& plan);
    /// Installs a freshly built scene (time back to 0).
    void install(BuiltScene&& b);
    /// Builds next and installs it; on failure the old scene stays.
    Result<EditEffect> rebuild(const SceneDescription& next);

    struct Impl;
    std::unique_ptr<Impl> d_;
};

} // namespace telar
