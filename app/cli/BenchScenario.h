#pragma once
// The three fixed benchmark scenarios of `telar-cli bench`, built straight on telar_physics.
#include "physics/World.h"

#include <memory>
#include <string>

namespace telar::bench {

struct BenchConfig {
    std::string scenario = "hang"; ///< "hang", "drop", "swing" or "fold"
    int grid = 32;                 ///< N: N×N particles
    std::string integrator = "rk4";
    double dt = 0.0;                ///< s; 0 = the scenario's default for (N, K, integrator)
    double stiffness = 2000.0;      ///< structural k, N/m
    double duration = 2.0;          ///< simulated seconds
    physics::SolverSettings solver; ///< substeps, iterations, long range (implicit, xpbd)
    double strainLimit = 0.0;       ///< Provot strain limit after each step (0 = off)
    bool selfCollision = false;     ///< the cloth against itself (ClothContact)
};

/// Builds the world of a scenario: a 1 m × 1 m, 1 kg cloth of N×N particles.
/// hang: vertical in the x-y plane, top edge at y = 0, pinned at its two top corners.
/// drop: horizontal at y = 1, falling onto a fixed sphere (r = 0.3 at the origin) and a
/// floor at y = -0.5.
/// swing: horizontal at y = 0 (x, z in [-0.5, 0.5]), pinned at its two corners x = ±0.5,
/// z = -0.5, released to fall and swing through the vertical; no collider (Provot 1995's
/// test of super-elastic stretch near the pins). fold: centred 1 m above a floor at y = 0,
/// tilted 30° about its x axis, no sphere: its lower edge lands first and the rest folds
/// over it (issue 15's test of self-collision). Gravity 9.81 m/s² in all four.
/// Whether `name` is one of the scenarios above.
bool isScenario(const std::string& name);

std::unique_ptr<physics::World> buildScenario(const BenchConfig& c);

/// The default time step. Explicit integrators: a fraction of the explicit stability
/// limit of the stiffest spring, 2/ω with ω = 2√(k/m) for a particle between two
/// springs. Implicit Euler and XPBD are unconditionally stable: a frame-sized step.
double defaultTimeStep(const BenchConfig& c);

/// The largest difference between the first cloth and its mirror image about the plane
/// x = 0 (grid column i against column width-1-i), m: 0 for a perfectly symmetric hang.
double mirrorAsymmetry(const physics::World& w);

} // namespace telar::bench
