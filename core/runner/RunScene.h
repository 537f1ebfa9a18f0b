#pragma once
#include "Runner.h"

#include <QString>

#include <functional>
#include <optional>

namespace telar {

/// Steps `runner` for `duration` simulated seconds from its current time (scheduled actions
/// fire at their times), calling perStep after every dt step (recorders hook in here).
/// Returns the health issue if the simulation became unhealthy (the run stops there).
std::optional<physics::HealthIssue>
runScene(Runner& runner, double duration, const std::function<void(const Runner&)>& perStep = {});

/// Same, but perStep returns false to stop the run there (a recording that failed to write).
std::optional<physics::HealthIssue>
runSceneWhile(Runner& runner, double duration, const std::function<bool(const Runner&)>& perStep);

/// The most physics steps (dt steps times substeps) one run may take: at a few
/// microseconds per step for the smallest scene that is already hours of work.
inline constexpr double kMaxRunPhysicsSteps = 1e8;

/// Empty if a run of `duration` simulated seconds with these settings stays within
/// kMaxRunPhysicsSteps; else a refusal naming dt, substeps, the duration and the count.
QString runLengthProblem(const SimulationSettings& s, double duration);

} // namespace telar
