#pragma once
#include "Contact.h"
#include "ParticleState.h"

#include <string>
#include <vector>

namespace telar::physics {

/// Running collision figures, kept by the world over a run.
struct CollisionStats {
    double maxPenetrationBefore = 0.0; ///< deepest violation found before projection, m
    double maxPenetrationAfter = 0.0;  ///< deepest violation left after projection, m
    std::size_t contacts = 0;          ///< particle contacts resolved in the last step
};

/// Whether a particle at gap `gap` from an obstacle, approaching it at `approach` m/s, may
/// reach its surface within a step of length h: twice the ballistic reach plus the caller's
/// margin (the band Collider::contacts() reports).
inline bool contactInBand(double gap, double approach, double h, double margin) {
    return gap < margin + 2.0 * h * (approach > 0.0 ? approach : 0.0);
}

/// A constraint applied after each step: moves particles out of the obstacle and fixes
/// their velocities. prevX holds the positions at the start of the step.
class Collider {
public:
    virtual ~Collider() = default;
    virtual std::string kind() const = 0;
    virtual void apply(ParticleState& s, std::span<const Vec3> prevX, double dt,
                       CollisionStats& stats) = 0;
    /// How deep particle position p is inside the obstacle (<= 0 outside).
    virtual double penetration(const Vec3& p) const = 0;
    /// Sets the Coulomb friction of cloth on it; false when it has none.
    virtual bool setFriction(double /*mu*/) { return false; }
    /// The World body this obstacle follows, or -1 (the world then moves it with follow()).
    virtual int followedBody() const { return -1; }
    /// Puts a body-following obstacle where its body is (centre, velocity, radius with margin).
    virtual void follow(const Vec3& /*centre*/, const Vec3& /*velocity*/, double /*radius*/) {}
    /// Keeps a rigid body sphere (centre x, velocity v, centre at the step's start prev) out
    /// of the obstacle after a step of length dt; the default lets bodies through.
    virtual void collideBody(Vec3& /*x*/, Vec3& /*v*/, const Vec3& /*prev*/, double /*radius*/,
                             double /*dt*/) const {}
    /// Appends the free particles of s (positions at the start of a step of length h) that
    /// may touch the obstacle during the step: gap < margin + 2 h · approach speed. For
    /// integrators that constrain contacts inside their solve; the default reports none
    /// (the obstacle then acts only through apply()).
    virtual void contacts(const ParticleState& /*s*/, double /*h*/, double /*margin*/,
                          std::vector<Contact>& /*out*/) const {}
    /// Position-level contact inside a substep of length h, for position-based solvers
    /// (DynamicSystem::projectContacts): free particles of x inside the obstacle go onto
    /// its surface; friction acts on the tangential motion since prevX (Macklin et al.
    /// 2014, "Unified Particle Physics", §6.1). Velocities are not touched. The default
    /// does nothing (the obstacle then acts only through apply()).
    virtual void project(std::span<Vec3> /*x*/, std::span<const Vec3> /*prevX*/,
                         std::span<const double> /*invMass*/, double /*h*/) const {}
};

/// A sphere that cloth cannot enter, following the seed's §3.5.2:
/// 1 d = x - c; 2–4 remove the inward normal component of the velocity; 5–6 put the
/// particle on the surface at c + r d̂; 7–8 for a moving sphere the normal component of
/// the sphere's velocity is given to the particle. We apply 2–4 and 7–8 together on the
/// velocity relative to the sphere, v_n' = max(v·n̂, v_s·n̂): identical for a fixed
/// sphere and for a particle at rest, and never adds energy when the particle is already
/// leaving faster than the sphere.
class SphereCollider final : public Collider {
public:
    SphereCollider(const Vec3& c, double r, const Vec3& vel = Vec3::Zero(), double mu = 0.0)
        : center(c), radius(r), velocity(vel), friction(mu) {}
    std::string kind() const override { return "sphere"; }
    bool setFriction(double mu) override {
        friction = mu;
        return true;
    }
    int followedBody() const override { return bodyIndex; }
    void follow(const Vec3& c, const Vec3& vel, double r) override {
        center = c;
        velocity = vel;
        radius = r;
    }
    void apply(ParticleState& s, std::span<const Vec3> prevX, double dt,
               CollisionStats& stats) override;
    double penetration(const Vec3& p) const override;
    void contacts(const ParticleState& s, double h, double margin,
                  std::vector<Contact>& out) const override;
    void project(std::span<Vec3> x, std::span<const Vec3> prevX, std::span<const double> invMass,
                 double h) const override;

    Vec3 center;
    double radius;
    Vec3 velocity;      ///< m/s, for moving spheres
    double friction;    ///< Coulomb μ on the tangential velocity (0 = frictionless, seed)
    double skin = 1e-4; ///< particles are kept this far outside, m (a thin cloth thickness)
    int bodyIndex = -1; ///< >= 0: follows World body of that index
};

/// A horizontal floor rectangle at height y with Coulomb friction. It has finite edges:
/// a particle outside [xMin,xMax]×[zMin,zMax] is not supported and falls. Only particles
/// that were on or above the surface at the start of the step are caught, so a particle
/// that fell past an edge is never snapped back up.
class FloorCollider final : public Collider {
public:
    std::string kind() const override { return "floor"; }
    bool setFriction(double mu) override {
        friction = mu;
        return true;
    }
    /// A body landing on the floor from above stays on it, with friction.
    void collideBody(Vec3& x, Vec3& v, const Vec3& prev, double radius, double dt) const override;
    void apply(ParticleState& s, std::span<const Vec3> prevX, double dt,
               CollisionStats& stats) override;
    double penetration(const Vec3& p) const override;
    /// Only particles inside the rectangle and at or above the surface (within the catch
    /// tolerance of apply()) at the start of the step: the same 'caught from above' rule.
    void project(std::span<Vec3> x, std::span<const Vec3> prevX, std::span<const double> invMass,
                 double h) const override;
    void contacts(const ParticleState& s, double h, double margin,
                  std::vector<Contact>& out) const override;
    bool contains(const Vec3& p) const {
        return p.x() >= xMin && p.x() <= xMax && p.z() >= zMin && p.z() <= zMax;
    }

    /// The response of a point x (velocity v, at `start` when the step began) that touches
    /// the floor: the inward normal velocity is removed and that impulse feeds Coulomb
    /// friction, |Δv_t| <= μ |Δv_n|. The tangential position is corrected by
    /// positionShare·dt·Δv_t (the share of the step's displacement the integrator computed
    /// from the velocity friction changed: ½ for RK4/Verlet, 1 for semi-implicit Euler), or
    /// reset to `start` when static friction holds it.
    static void contact(Vec3& x, Vec3& v, const Vec3& start, double mu, double dt,
                        double positionShare);

    double y = 0.0;                   ///< m
    double xMin = -1e30, xMax = 1e30; ///< m
    double zMin = -1e30, zMax = 1e30; ///< m
    double friction = 0.3;            ///< Coulomb μ
    double skin = 0.0;                ///< rest height above y, m
};

} // namespace telar::physics
