#pragma once
// Snapshots and summaries, a part of the runner: what a world shows at one instant (for the
// viewport and the recorder) and the figures of a run (telar-cli run, sweeps, tests).
#include "FrameSnapshot.h"
#include "physics/Health.h"
#include "physics/World.h"

#include <QString>

#include <optional>
#include <vector>

namespace telar {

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

/// What the runner counts while stepping, beyond the world's own state.
struct RunCounters {
    std::uint64_t steps = 0;     ///< dt steps since the last (re)build
    double wall = 0.0;           ///< s spent stepping
    double stepsPerSecond = 0.0; ///< physics steps per wall second, recent average
    double maxStrain = 0.0;      ///< largest structural strain after any dt step
    double peakStrain = 0.0;     ///< largest after any physics step
};

/// The world now, as the viewport and the recorder take it. `normals` is scratch space.
FrameSnapshot takeSnapshot(const physics::World& w, const RunCounters& c,
                           const std::optional<physics::HealthIssue>& issue,
                           std::vector<physics::Vec3>& normals);

/// The run's figures; warnStrain is the level above which it warns.
RunSummary summarize(const physics::World& w, const RunCounters& c,
                     const std::optional<physics::HealthIssue>& issue, double warnStrain);

} // namespace telar
