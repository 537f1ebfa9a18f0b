#pragma once
#include "Types.h"

namespace telar::physics {

/// A particle close to an obstacle's surface at the start of a step, for integrators that
/// constrain contacts inside their solve (Baraff & Witkin 1998, §5.1–5.2).
struct Contact {
    Index particle = 0;
    Vec3 normal = Vec3::UnitY(); ///< outward unit surface normal at the particle
    double gap = 0.0; ///< signed distance to the rest surface (incl. skin), m; < 0 inside
    Vec3 velocity = Vec3::Zero(); ///< the obstacle surface's velocity, m/s
    double friction = 0.0;        ///< Coulomb μ of the obstacle
};

} // namespace telar::physics
