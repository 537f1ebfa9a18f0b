#pragma once
#include "Runner.h"

#include <functional>
#include <optional>

namespace telar {

/// Steps `runner` for `duration` simulated seconds from its current time (scheduled actions
/// fire at their times), calling perStep after every dt step (recorders hook in here).
/// Returns the health issue if the simulation became unhealthy (the run stops there).
std::optional<physics::HealthIssue>
runScene(Runner& runner, double duration, const std::function<void(const Runner&)>& perStep = {});

} // namespace telar
