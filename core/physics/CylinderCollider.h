#pragma once
#include "Collider.h"

namespace telar::physics {

/// A solid finite cylinder (a flag pole) that cloth cannot enter: a particle inside it
/// between its end caps is moved radially back onto its surface, the inward radial part
/// of its velocity removed, with Coulomb friction on the rest — the sphere treatment of
/// the seed's §3.5.2 applied to the distance from the axis. The caps do not collide:
/// cloth is pinned to poles, not dropped on them.
class CylinderCollider final : public Collider {
public:
    CylinderCollider(const Vec3& a, const Vec3& b, double r, double mu = 0.2)
        : radius(r), friction(mu), a_(a), b_(b) {}
    std::string kind() const override { return "cylinder"; }
    bool setFriction(double mu) override {
        friction = mu;
        return true;
    }
    void apply(ParticleState& s, std::span<const Vec3> prevX, double dt,
               CollisionStats& stats) override;
    double penetration(const Vec3& p) const override;
    /// Particles between the caps near the mantle (radial normal; the caps do not collide).
    void contacts(const ParticleState& s, double h, double margin,
                  std::vector<Contact>& out) const override;

    const Vec3& endA() const { return a_; }
    const Vec3& endB() const { return b_; }
    double radius;      ///< m
    double friction;    ///< Coulomb μ on the velocity along the surface
    double skin = 1e-4; ///< particles are kept this far outside, m

private:
    /// Axial coordinate s in [0, L] and radial offset of p; false outside the caps.
    bool project(const Vec3& p, double* s, Vec3* radial) const;
    Vec3 a_, b_;
};

} // namespace telar::physics
