#pragma once
// The standard force fields a force plugin can ask the host for (seed §3.4, §3.6, §3.7.2),
// described by plain values. The physics core takes these same structs as its forces'
// parameters, so the SDK and the solver can never disagree on a default. Qt-free.
#include "sdk/Math.h"

#include <cstdint>

namespace telar {

/// Uniform gravitational acceleration: f = m g (seed §2.5).
struct GravitySpec {
    Vec3 acceleration = Vec3(0, -9.81, 0); ///< m/s²
};

/// Linear air drag, the seed's "rozamiento": f = -c v, with c per particle in N·s/m or,
/// when massProportional, in 1/s scaled by each particle's mass (dv/dt = -c v).
struct DragSpec {
    double coefficient = 0.02;
    bool massProportional = false;
};

/// A constant force on every particle, the seed's FuerzaExterna: N per particle or, when
/// perUnitMass, N/kg.
struct ConstantSpec {
    Vec3 force = Vec3::Zero();
    bool perUnitMass = false;
};

/// The seed's Atraccion: a point pulling particles with f = strength · m · r̂ / (r² +
/// ε²)^(falloff/2) (falloff 2 = inverse square, 0 = constant pull), cut off beyond maxRadius.
struct AttractorSpec {
    Vec3 center = Vec3::Zero();
    double strength = 1.0;   ///< N/kg at 1 m (negative repels)
    double falloff = 2.0;    ///< exponent of 1/r
    double softening = 0.05; ///< ε, m: keeps the pull finite at the centre
    double maxRadius = 1e9;  ///< m
};

/// Wind driven by the cloth's surface normals (the seed's FuerzaViento): each vertex feels
/// the wind relative to its own velocity as a pressure along its normal plus a skin friction
/// along the surface; the wind ramps up over rampTime and, with gusts, drops to gustFloor
/// during seeded random lulls, independently per cloth (seed §5.1). Defaults tuned (by trial,
/// not measured) for a 1.5 m flag.
struct WindSpec {
    Vec3 velocity = Vec3(6, 0, 0); ///< full wind velocity, m/s
    double normalCoeff = 0.6;      ///< c_n, kg/m³ (≈ ½ ρ_air C_d)
    double tangentCoeff = 0.02;    ///< c_t, kg/m³ (skin friction)
    double rampTime = 2.0;         ///< s to reach full speed (0 = at once)
    double rampStart = 0.0;        ///< s, when the ramp begins: calm before (a scene that
                                   ///< switches the wind on later moves it: "rampStart")
    bool gusts = true;
    double gustMeanInterval = 3.0; ///< mean time between lulls, s
    double gustDuration = 0.8;     ///< mean lull length, s
    double gustFloor = 0.15;       ///< wind fraction left during a lull
    double turbulence = 0.15;      ///< relative amplitude of the smooth direction wobble
    std::uint64_t seed = 1;
};

} // namespace telar
