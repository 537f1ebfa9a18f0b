#pragma once
#include "Types.h"

#include <span>
#include <vector>

namespace telar::physics {

/// The runtime state the integrators change: one contiguous array per field.
/// An inverse mass of 0 marks a pinned (kinematic) particle: forces do not move it, but
/// it still moves with its velocity, which is how scenes drive pins.
struct ParticleState {
    std::vector<Vec3> x;         ///< positions, m
    std::vector<Vec3> v;         ///< velocities, m/s
    std::vector<double> invMass; ///< 1/kg; 0 = pinned

    std::size_t size() const { return x.size(); }
    void resize(std::size_t n) {
        x.resize(n, Vec3::Zero());
        v.resize(n, Vec3::Zero());
        invMass.resize(n, 0.0);
    }
    bool isPinned(std::size_t i) const { return invMass[i] == 0.0; }
};

/// Read-only view of a (possibly intermediate, e.g. an RK4 stage) state at time t.
struct StateView {
    std::span<const Vec3> x;
    std::span<const Vec3> v;
    std::span<const double> invMass;
    double t = 0.0;
};

} // namespace telar::physics
