// Colliders: the seed's sphere response (§3.5.2, fixed and moving) and the floor with
// Coulomb friction and finite edges.
#include "TestSupport.h"
#include "physics/ClothBuilder.h"
#include "physics/StandardForces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace telar::physics {
namespace {

constexpr double kG = 9.81;

TEST(Sphere, DroppedClothNeverPenetrates) {
    World w;
    ClothBuilder b;
    b.width = b.height = 20;
    b.sizeAlongU(1.0);
    b.origin = Vec3(-0.5, 0.6, -0.5);
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, 0, 1);
    b.addTo(w);
    w.addForce(std::make_unique<GravityForce>());
    auto& sphere = static_cast<SphereCollider&>(
        w.addCollider(std::make_unique<SphereCollider>(Vec3(0.05, 0, 0.03), 0.3)));
    std::size_t contacts = 0;
    double deepestBefore = 0.0;
    for (int s = 0; s < 1500; ++s) { // 1.5 s at 1 ms: falls 0.3 m, drapes, slides
        ASSERT_FALSE(w.step(1e-3));
        contacts += w.collisionStats().contacts;
        double worst = -1.0;
        for (const Vec3& p : w.state().x)
            worst = std::max(worst, sphere.penetration(p));
        ASSERT_LE(worst, 1e-6) << "step " << s;
        deepestBefore = std::max(deepestBefore, w.collisionStats().maxPenetrationBefore);
    }
    EXPECT_GT(contacts, 1000u);     // the test is not vacuous: the cloth lay on the sphere
    EXPECT_GT(deepestBefore, 1e-5); // and the integrator did push particles inside
    EXPECT_LE(w.maxPenetration(), 1e-6);
}

TEST(Sphere, FixedSphereRemovesOnlyTheInwardNormalVelocity) {
    // A particle just above a unit sphere, moving down and sideways, no forces.
    const Vec3 v0(2.0, -1.0, 0.5);
    auto w = test::particles({Vec3(0, 1.005, 0)}, {0.2}, "rk4");
    auto& sphere = static_cast<SphereCollider&>(
        w->addCollider(std::make_unique<SphereCollider>(Vec3::Zero(), 1.0)));
    w->state().v[0] = v0;
    ASSERT_FALSE(w->step(0.01)); // lands at (0.02, 0.995, 0.005): inside
    ASSERT_GT(w->collisionStats().contacts, 0u);
    const Vec3 x = w->state().x[0];
    const Vec3 n = x.normalized();
    // On the surface (plus the skin), along the ray from the centre through the particle.
    EXPECT_NEAR(x.norm(), sphere.radius + sphere.skin, 1e-12);
    EXPECT_NEAR((n - Vec3(0.02, 0.995, 0.005).normalized()).norm(), 0.0, 1e-12);
    const Vec3 v = w->state().v[0];
    const Vec3 tangential0 = v0 - v0.dot(n) * n;
    EXPECT_NEAR(v.dot(n), 0.0, 1e-12);                 // the inward part is gone...
    EXPECT_NEAR((v - tangential0).norm(), 0.0, 1e-12); // ...the tangential part kept
    EXPECT_NEAR((v0 - v).dot(n), v0.dot(n), 1e-12);    // lost exactly v0·n̂ (< 0)
}

TEST(Sphere, LeavingParticleIsNotSlowed) {
    // Inside but already moving outwards: position fixed, velocity untouched.
    const Vec3 v0(0.3, 2.0, 0.0);
    auto w = test::particles({Vec3(0, 0.99, 0)}, {1.0}, "rk4");
    w->addCollider(std::make_unique<SphereCollider>(Vec3::Zero(), 1.2));
    w->state().v[0] = v0;
    ASSERT_FALSE(w->step(0.01));
    EXPECT_EQ(w->state().v[0], v0);
    EXPECT_GE(w->state().x[0].norm(), 1.2);
}

TEST(Sphere, MovingSpherePushesARestingParticleAlong) {
    World w;
    w.addParticles(1);
    w.state().x[0] = Vec3(0.6, 0.0, 0.0);
    w.state().invMass[0] = 1.0 / 0.05;
    Body ball;
    ball.x = Vec3::Zero();
    ball.v = Vec3(1.0, 0, 0); // kinematic, 1 m/s along +x
    ball.radius = 0.5;
    ball.fixed = true;
    w.addBody(ball);
    const double dt = 1e-3;
    for (int s = 0; s < 1000; ++s) // 1 s: contact after 0.1 s, then pushed for 0.9 s
        ASSERT_FALSE(w.step(dt));
    const Body& after = w.bodies()[0];
    EXPECT_NEAR(after.x.x(), 1.0, 1e-9);
    const Vec3 p = w.state().x[0];
    EXPECT_NEAR(p.x(), after.x.x() + ball.radius, 1e-3); // rides on the front of the ball
    EXPECT_NEAR(p.y(), 0.0, 1e-12);
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    EXPECT_NEAR(w.state().v[0].x(), 1.0, 1e-9); // moves with the sphere's normal speed
}

/// A particle of mass m on an infinite floor at y = 0 with friction μ, under gravity.
std::unique_ptr<World> onFloor(double mu, const Vec3& v0, double xMax = 1e30) {
    auto w = test::particles({Vec3(0, 0, 0)}, {0.3}, "rk4");
    w->state().v[0] = v0;
    w->addForce(std::make_unique<GravityForce>(Vec3(0, -kG, 0)));
    auto floor = std::make_unique<FloorCollider>();
    floor->y = 0.0;
    floor->friction = mu;
    floor->xMax = xMax;
    w->addCollider(std::move(floor));
    return w;
}

TEST(Floor, SlidingParticleDeceleratesAtMuG) {
    const double mu = 0.3;
    auto w = onFloor(mu, Vec3(3, 0, 1));
    const double dt = 1e-3;
    const double speed0 = std::hypot(3.0, 1.0);
    // Measure the deceleration over 0.5 s of sliding (it stops after ~1.07 s).
    for (int s = 0; s < 500; ++s)
        ASSERT_FALSE(w->step(dt));
    const Vec3 v = w->state().v[0];
    const double decel = (speed0 - std::hypot(v.x(), v.z())) / w->time();
    EXPECT_NEAR(decel, mu * kG, 5e-3 * mu * kG);
    // The distance slid matches the velocity: v0 t - ½ μ g t² (no ½ a dt² per step lost).
    const double slid = std::hypot(w->state().x[0].x(), w->state().x[0].z());
    const double expected = speed0 * 0.5 - 0.5 * mu * kG * 0.25;
    EXPECT_NEAR(slid, expected, 1e-6 * expected);
    EXPECT_NEAR(v.x() / v.z(), 3.0, 1e-9);        // friction opposes the motion only
    EXPECT_NEAR(w->state().x[0].y(), 0.0, 1e-12); // stays on the floor
    EXPECT_EQ(v.y(), 0.0);
    // ...and then it stops and stays stopped (no creeping back).
    for (int s = 0; s < 1000; ++s)
        ASSERT_FALSE(w->step(dt));
    EXPECT_EQ(w->state().v[0].x(), 0.0);
    EXPECT_EQ(w->state().v[0].z(), 0.0);
}

TEST(Floor, PushHarderThanMuMgKeepsSliding) {
    const double mu = 0.4, m = 0.3;
    auto w = onFloor(mu, Vec3::Zero());
    const double push = 2.0 * mu * m * kG; // twice the friction limit
    w->addForce(std::make_unique<ConstantForce>(Vec3(push, 0, 0)));
    for (int s = 0; s < 1000; ++s) // 1 s
        ASSERT_FALSE(w->step(1e-3));
    const double accel = push / m - mu * kG; // net: μ g
    EXPECT_NEAR(w->state().v[0].x(), accel * 1.0, 5e-3 * accel);
    EXPECT_NEAR(w->state().x[0].x(), 0.5 * accel, 1e-6 * 0.5 * accel);
}

TEST(Floor, PushWeakerThanMuMgDoesNotMove) {
    const double mu = 0.4, m = 0.3;
    auto w = onFloor(mu, Vec3::Zero());
    w->addForce(std::make_unique<ConstantForce>(Vec3(0.9 * mu * m * kG, 0, 0)));
    for (int s = 0; s < 1000; ++s)
        ASSERT_FALSE(w->step(1e-3));
    EXPECT_EQ(w->state().x[0].x(), 0.0); // static friction holds it: no creep
}

TEST(Floor, ParticlePastTheEdgeFalls) {
    const double mu = 0.2;
    auto w = onFloor(mu, Vec3(3, 0, 0), 1.0); // the floor ends at x = 1
    bool leftFloor = false;
    for (int s = 0; s < 2000; ++s) { // 2 s
        ASSERT_FALSE(w->step(1e-3));
        leftFloor = leftFloor || w->state().x[0].x() > 1.0;
    }
    ASSERT_TRUE(leftFloor);
    const Vec3 p = w->state().x[0];
    // Off the edge after ~0.35 s, then ~1.65 s of free fall: ≈ 13 m below.
    EXPECT_LT(p.y(), -10.0);
    EXPECT_GT(p.x(), 1.0);
    EXPECT_EQ(w->maxPenetration(), 0.0); // far below is not "inside" the floor
}

/// A free 1 kg ball of radius 0.2 resting on a floor at y = 0 with friction μ, steered by
/// a horizontal control force.
World& ballOnFloor(World& w, double mu, double push) {
    w.addForce(std::make_unique<GravityForce>(Vec3(0, -kG, 0)));
    auto floor = std::make_unique<FloorCollider>();
    floor->friction = mu;
    w.addCollider(std::move(floor));
    Body ball;
    ball.x = Vec3(0, 0.2, 0);
    ball.radius = 0.2;
    ball.mass = 1.0;
    ball.fixed = false;
    ball.controlForce = Vec3(push, 0, 0);
    w.addBody(ball);
    return w;
}

TEST(Floor, BodyPushedWeakerThanMuMgDoesNotMove) {
    World w;
    ballOnFloor(w, 0.4, 0.9 * 0.4 * kG);
    for (int s = 0; s < 1000; ++s)
        ASSERT_FALSE(w.step(1e-3));
    EXPECT_EQ(w.bodies()[0].x, Vec3(0, 0.2, 0));
}

TEST(Floor, BodyPushedHarderThanMuMgSlides) {
    World w;
    ballOnFloor(w, 0.4, 2.0 * 0.4 * kG);
    for (int s = 0; s < 1000; ++s)
        ASSERT_FALSE(w.step(1e-3));
    const double accel = 0.4 * kG; // (2 μ m g - μ m g) / m
    EXPECT_NEAR(w.bodies()[0].v.x(), accel, 1e-9 * accel);
    EXPECT_NEAR(w.bodies()[0].x.x(), 0.5 * accel, 2e-3 * 0.5 * accel); // 1st order in dt
    EXPECT_EQ(w.bodies()[0].x.y(), 0.2);
}

} // namespace
} // namespace telar::physics
