#pragma once
#include "Types.h"

#include <string>

namespace telar::physics {

/// Why a state is not trustworthy, and where.
struct HealthIssue {
    enum class Reason { NotFinite, OverStretched, TooFast } reason = Reason::NotFinite;
    double time = 0.0;  ///< simulated time of the failed step, s
    Index particle = 0; ///< world particle index
    std::string cloth;  ///< cloth name ("" for a body)
    int i = -1, j = -1; ///< grid coordinates in that cloth
    double value = 0.0; ///< the offending stretch ratio or speed
    std::string message() const;
};

/// Thresholds of the health check.
struct HealthLimits {
    double maxStretchRatio = 10.0; ///< |d| / L0 of any structural spring
    double maxSpeed = 1.0e4;       ///< m/s
};

} // namespace telar::physics
