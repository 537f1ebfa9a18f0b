#pragma once
#include "Types.h"

#include <string>

namespace telar::physics {

/// A rigid sphere: a particle with a radius. It moves under gravity, drag and a control
/// force a scene may set (steering), and pushes cloth out of itself (one-way coupling).
/// A fixed body never moves unless a scene sets its position (kinematic).
struct Body {
    std::string name;
    Vec3 x = Vec3::Zero(); ///< centre, m
    Vec3 v = Vec3::Zero(); ///< m/s
    double radius = 0.25;  ///< m
    /// Extra radius the cloth keeps from the sphere, m. Collisions act on particles only,
    /// so a triangle between two contact particles cuts into the sphere by its sagitta;
    /// about half the cloth's spacing keeps the drawn surface outside the drawn sphere.
    double clothMargin = 0.0;
    double mass = 1.0;                ///< kg
    double drag = 0.0;                ///< N·s/m: f = -drag v
    bool fixed = true;                ///< true: ignores forces (static or scene-driven)
    bool gravity = true;              ///< falls under the world's gravity when not fixed
    Vec3 controlForce = Vec3::Zero(); ///< N, set by scenes (e.g. steering)
};

} // namespace telar::physics
