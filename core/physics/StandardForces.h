#pragma once
// The standard force fields of the seed (§3.4, §3.6, §3.7.2). The force plugins in
// plugins/forces/ ask the host for these through the SDK (sdk/ForceSpecs.h holds their
// parameters), so that the physics stays testable without Qt.
#include "Force.h"
#include "sdk/ForceSpecs.h"
#include "sdk/Random.h"

#include <vector>

namespace telar::physics {

/// Uniform gravitational acceleration: f = m g (seed §2.5).
class GravityForce final : public Force {
public:
    explicit GravityForce(const Vec3& g = Vec3(0, -9.81, 0)) : g_(g) {}
    std::string kind() const override { return "gravity"; }
    void accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const override;
    bool hasJacobians() const override { return true; }
    bool bodyAcceleration(Vec3* a) const override {
        *a = g_;
        return true;
    }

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
    using Params = AttractorSpec;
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
    using Params = WindSpec;
    explicit WindForce(const Params& p) : p_(p) {}
    std::string kind() const override { return "wind"; }
    void accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const override;

    /// The wind velocity felt by cloth `cloth` at time t (before subtracting particle motion).
    Vec3 windAt(int cloth, double t) const;
    /// The gust multiplier in [gustFloor, 1] for cloth `cloth` at t (1 without gusts).
    double gustFactor(int cloth, double t) const;
    const Params& params() const { return p_; }
    void setParams(const Params& p);
    /// "rampStart" (s): the ramp begins again then (a scene switching the wind back on).
    bool setControl(std::string_view key, double value) override;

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
