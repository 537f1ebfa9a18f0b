// The pole collider used by the flag scenes (plugins-a).
#include "physics/CylinderCollider.h"

#include <gtest/gtest.h>

#include <vector>

using namespace telar::physics;

namespace {
ParticleState one(const Vec3& x, const Vec3& v, double invMass = 1.0) {
    ParticleState s;
    s.resize(1);
    s.x[0] = x;
    s.v[0] = v;
    s.invMass[0] = invMass;
    return s;
}
} // namespace

TEST(CylinderCollider, PushesAParticleRadiallyOntoTheSurface) {
    CylinderCollider pole(Vec3(0, 0, 0), Vec3(0, 3, 0), 0.05, 0.0);
    ParticleState s = one(Vec3(0.03, 1.0, 0.0), Vec3(-1.0, 0.0, 0.5));
    std::vector<Vec3> prev{Vec3(0.1, 1.0, 0.0)};
    CollisionStats stats;
    pole.apply(s, prev, 1e-3, stats);
    EXPECT_NEAR(std::hypot(s.x[0].x(), s.x[0].z()), 0.05 + pole.skin, 1e-12);
    EXPECT_DOUBLE_EQ(s.x[0].y(), 1.0) << "no axial push";
    EXPECT_NEAR(s.v[0].x(), 0.0, 1e-12) << "inward velocity removed";
    EXPECT_DOUBLE_EQ(s.v[0].z(), 0.5) << "frictionless: tangential velocity kept";
    EXPECT_NEAR(stats.maxPenetrationBefore, 0.02, 1e-12);
    EXPECT_LE(pole.penetration(s.x[0]), 0.0);
}

TEST(CylinderCollider, IgnoresPinsParticlesOutsideAndBeyondTheCaps) {
    CylinderCollider pole(Vec3(0, 0, 0), Vec3(0, 3, 0), 0.05);
    std::vector<Vec3> prev{Vec3::Zero()};
    CollisionStats stats;
    for (const Vec3& x : {Vec3(0.2, 1.0, 0.0), Vec3(0.01, 3.5, 0.0), Vec3(0.01, -0.1, 0.0)}) {
        ParticleState s = one(x, Vec3::Zero());
        pole.apply(s, prev, 1e-3, stats);
        EXPECT_EQ(s.x[0], x);
    }
    ParticleState pinned = one(Vec3(0.01, 1.0, 0.0), Vec3::Zero(), 0.0);
    pole.apply(pinned, prev, 1e-3, stats);
    EXPECT_EQ(pinned.x[0], Vec3(0.01, 1.0, 0.0));
    EXPECT_EQ(stats.contacts, 0u);
}

TEST(CylinderCollider, FrictionSlowsSlidingInContact) {
    CylinderCollider pole(Vec3(0, 0, 0), Vec3(0, 3, 0), 0.05, 0.5);
    ParticleState s = one(Vec3(0.04, 1.0, 0.0), Vec3(-1.0, 0.0, 1.0));
    std::vector<Vec3> prev{Vec3(0.1, 1.0, 0.0)};
    CollisionStats stats;
    pole.apply(s, prev, 1e-3, stats);
    EXPECT_NEAR(s.v[0].z(), 0.5, 1e-12); // |Δv_t| = μ |v_n| = 0.5
}
