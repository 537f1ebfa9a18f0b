#pragma once
// The standard force fields of the seed (§3.4, §3.6, §3.7.2). The force plugins in
// plugins/forces/ wrap these so that the physics stays testable without Qt.
#include "Force.h"
#include "Random.h"

#include <vector>

namespace telar::physics {

/// Uniform gravitational acceleration: f = m g (seed §2.5).
class GravityForce final : public Force {
public:
    explicit GravityForce(const Vec3& g = Vec3(0, -9.81, 0)) : g_(g) {}
    std::string kind() const override { return "gravity"; }
    void accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const override;
    bool hasJacobians() const override { return true; }
    const Vec3& acceleration() const { return g_; }
    void setAcceleration(const Vec3& g) { g_ = g; }

private:
    Vec3 g_; ///< m/s²
};

/// Linear air drag, the seed's "rozamiento": f = -c v, with c per particle in N·s/m
/// scaled by the particle's mass share when massProportional (dv/dt = -c v).
class DragForce final : public Force {
public:
    explicit DragForce(double c = 0.02, bool massProportional = false)
        : c_(c), massProportional_(massProportional) {}
    std::string kind() const override { return "drag"; }
    void accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const override;
    bool hasJacobians() const override { return true; }
    void addJacobians(const StateView& s, const ForceContext& ctx,
                      JacobianBlocks& j) const override;
    double coefficient() const { return c_; }
    void setCoefficient(double c) { c_ = c; }

private:
    double c_; ///< N·s/m per particle, or 1/s when massProportional
    bool massProportional_;
};

/// A constant force on every particle, the seed's FuerzaExterna, in N per particle or,
/// when perUnitMass, in N/kg.
class ConstantForce final : public Force {
public:
    explicit ConstantForce(const Vec3& f, bool perUnitMass = false)
        : f_(f), perMass_(perUnitMass) {}
    std::string kind() const override { return "constant"; }
    void accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const override;
    bool hasJacobians() const override { return true; }

private:
    Vec3 f_;
    bool perMass_;
};

/// The seed's Atraccion: a point pulling particles with f = strength · m · r̂ / (r² +
/// ε²)^(falloff/2) (falloff 2 = inverse square, 0 = constant pull), cut off beyond maxRadius.
class AttractorForce final : public Force {
public:
    struct Params {
        Vec3 center = Vec3::Zero();
        double strength = 1.0;   ///< N/kg at 1 m (negative repels)
        double falloff = 2.0;    ///< exponent of 1/r
        double softening = 0.05; ///< ε, m: keeps the pull finite at the centre
        double maxRadius = 1e9;  ///< m
    };
    explicit AttractorForce(const Params& p) : p_(p) {}
    std::string kind() const override { return "attractor"; }
    void accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const override;
    Params& params() { return p_; }

private:
    Params p_;
};

/// Wind on a cloth driven by its surface normals (the seed's FuerzaViento): each vertex
/// feels the wind relative to its own velocity, w_rel = w(t) - v, as a pressure along its
/// normal plus a small skin friction along the surface:
///   f = A (c_n (w_rel·n) n + c_t (w_rel - (w_rel·n) n)),
/// A the vertex's area share. w(t) ramps up smoothly over rampTime and, when gusts are
/// on, drops to gustFloor·w during seeded random lulls (seed §5.1: "racheado"); each
/// cloth has its own independent gust schedule drawn from (seed, cloth index).
class WindForce final : public Force {
public:
    struct Params {
        Vec3 velocity = Vec3(6, 0, 0); ///< full wind velocity, m/s
        double normalCoeff = 0.6;      ///< c_n, kg/m³ (≈ ½ ρ_air C_d)
        double tangentCoeff = 0.02;    ///< c_t, kg/m²/s... (skin friction)
        double rampTime = 2.0;         ///< s to reach full speed (0 = at once)
        double rampStart = 0.0;        ///< s, when the ramp begins: calm before (scenes that
                                       ///< switch the wind on later move it)
        bool gusts = true;
        double gustMeanInterval = 3.0; ///< mean time between lulls, s
        double gustDuration = 0.8;     ///< mean lull length, s
        double gustFloor = 0.15;       ///< wind fraction left during a lull
        double turbulence = 0.15;      ///< relative amplitude of the smooth direction wobble
        std::uint64_t seed = 1;
    };
    explicit WindForce(const Params& p) : p_(p) {}
    std::string kind() const override { return "wind"; }
    void accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const override;

    /// The wind velocity felt by cloth `cloth` at time t (before subtracting particle motion).
    Vec3 windAt(int cloth, double t) const;
    /// The gust multiplier in [gustFloor, 1] for cloth `cloth` at t (1 without gusts).
    double gustFactor(int cloth, double t) const;
    const Params& params() const { return p_; }
    void setParams(const Params& p);

private:
    struct Lull {
        double start, end;
    };
    const std::vector<Lull>& schedule(int cloth, double t) const;

    Params p_;
    mutable std::vector<std::vector<Lull>> lulls_; // per cloth, generated on demand
    mutable std::vector<SplitMix64> rngs_;         // per cloth stream
    mutable std::vector<double> generatedUntil_;
    mutable std::vector<Vec3> normals_; // scratch
    mutable std::vector<double> areas_;
};

} // namespace telar::physics
