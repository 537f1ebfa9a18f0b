#pragma once
#include "FrameSnapshot.h"
#include "scene/SceneDescription.h"

#include <QString>

#include <memory>
#include <optional>

namespace telar {

class PluginRegistry;

/// Summary figures of a run (telar-cli run, tests). steps counts dt steps (each is
/// `substeps` physics steps); wall is the seconds spent inside step(); maxStrain is the
/// largest structural strain seen after any dt since the last (re)build, peakStrain the
/// largest after any physics step (substeps included); maxPenetration the
/// deepest collider penetration left over the run (or now); lowestY/highestY are now.
struct RunSummary {
    std::size_t particles = 0;
    std::uint64_t steps = 0;
    double simulated = 0.0, wall = 0.0;
    double lowestY = 0.0, highestY = 0.0, maxStrain = 0.0, peakStrain = 0.0, kineticEnergy = 0.0,
           maxPenetration = 0.0;
    bool healthy = true;
    QString issue;
    /// The run's largest strain went above simulation.warnStrain (a warning; it goes on).
    bool strainWarning = false;
    double warnStrain = 0.0; ///< the warning level used
    struct ClothSummary {
        QString name;
        physics::Vec3 centroid, boxMin, boxMax;
    };
    std::vector<ClothSummary> cloths;
    std::vector<physics::Vec3> bodies;
};

/// Builds a physics World from a SceneDescription through the plugins, steps it (calling
/// the scene's controller before every step), and applies actions and live edits between
/// steps. Not thread-safe: the app drives it from its simulation thread.
class Runner {
public:
    explicit Runner(const PluginRegistry& registry);
    ~Runner();

    /// Builds the scene. On failure returns false, sets *error, and keeps the old scene.
    bool load(const SceneDescription& d, QString* error);
    /// Rebuilds from the current description (time back to 0).
    bool reset(QString* error);
    const SceneDescription& description() const { return desc_; }

    physics::World& world();
    const physics::World& world() const;
    const SceneLook& look() const;
    const QList<SceneAction>& actions() const { return actions_; }
    double time() const;

    /// One dt (= `substeps` physics steps). Returns the issue if the world became unhealthy
    /// (the world keeps its last healthy state and further steps are refused).
    std::optional<physics::HealthIssue> step();
    /// Steps until time() >= t (the scheduled actions fire at their times).
    std::optional<physics::HealthIssue> advanceTo(double t);
    bool healthy() const { return !issue_.has_value(); }
    const std::optional<physics::HealthIssue>& issue() const { return issue_; }

    /// Queues an action applied before the next step. Unknown id → false + *error.
    bool action(const QString& id, bool on, QString* error = nullptr);
    /// Schedules an action at simulated time t (telar-cli --action T:ID[:on|off]).
    bool scheduleAction(double t, const QString& id, bool on, QString* error = nullptr);

    /// Sets "scene.<key>", "force.<index>.<key>", "force.<index>.enabled" or
    /// "simulation.<key>". Live parameters apply at once, rebuild ones rebuild the scene.
    /// Returns false + *error (naming the key and allowed values) if invalid.
    bool setValue(const QString& path, const QVariant& value, QString* error);
    /// Same from text (command line).
    bool setValueText(const QString& path, const QString& text, QString* error);
    /// Replaces the whole description (undo/redo): live where possible, else rebuild.
    bool applyDescription(const SceneDescription& d, QString* error);

    FrameSnapshot snapshot() const;
    RunSummary summary() const;

    /// Actions taken so far (time, id, on) for recordings.
    struct ActionEvent {
        double time;
        QString id;
        bool on;
    };
    const std::vector<ActionEvent>& actionLog() const { return log_; }

    // --- additions (core branch) ---------------------------------------------------
    /// The scene plugin's controller (may be null), e.g. to save/restore its state.
    SceneController* controller();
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
    struct Impl;
    std::unique_ptr<Impl> d_;
    SceneDescription desc_;
    QList<SceneAction> actions_;
    std::optional<physics::HealthIssue> issue_;
    std::vector<ActionEvent> log_;
};

} // namespace telar
