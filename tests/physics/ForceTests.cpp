// Force fields: drag, constant and wind (seed §3.4, §3.6).
#include "TestSupport.h"
#include "physics/ClothBuilder.h"
#include "physics/StandardForces.h"

#include <gtest/gtest.h>

#include <cmath>

namespace telar::physics {
namespace {

constexpr double kG = 9.81;

TEST(Drag, ReachesTerminalVelocityMgOverC) {
    const double m = 0.5, c = 0.8; // kg, N·s/m: v_t = m g / c ≈ 6.13 m/s, τ = m/c = 0.625 s
    auto w = test::particles({Vec3(0, 100, 0)}, {m}, "rk4");
    w->addForce(std::make_unique<GravityForce>(Vec3(0, -kG, 0)));
    w->addForce(std::make_unique<DragForce>(c));
    for (int i = 0; i < 1500; ++i) // 15 s = 24 τ
        ASSERT_FALSE(w->step(0.01));
    const double terminal = m * kG / c;
    EXPECT_NEAR(-w->state().v[0].y(), terminal, 5e-3 * terminal);
}

TEST(Drag, MassProportionalDragGivesGOverC) {
    const double m = 2.0, c = 0.5; // 1/s: dv/dt = g - c v, v_t = g / c
    auto w = test::particles({Vec3(0, 0, 0)}, {m}, "rk4");
    w->addForce(std::make_unique<GravityForce>(Vec3(0, -kG, 0)));
    w->addForce(std::make_unique<DragForce>(c, true));
    for (int i = 0; i < 4000; ++i) // 40 s = 20 τ
        ASSERT_FALSE(w->step(0.01));
    EXPECT_NEAR(-w->state().v[0].y(), kG / c, 5e-3 * kG / c);
}

TEST(ConstantForce, AcceleratesByFOverM) {
    auto w = test::particles({Vec3::Zero()}, {4.0}, "rk4");
    w->addForce(std::make_unique<ConstantForce>(Vec3(2, 0, 0)));
    for (int i = 0; i < 100; ++i)
        ASSERT_FALSE(w->step(0.01));
    EXPECT_NEAR(w->state().x[0].x(), 0.5 * 0.5 * 1.0, 1e-12); // ½ (F/m) t²
}

WindForce::Params steadyWind(const Vec3& velocity) {
    WindForce::Params p;
    p.velocity = velocity;
    p.gusts = false;
    p.turbulence = 0.0;
    p.rampTime = 1.0;
    return p;
}

TEST(Wind, SameSeedGivesTheSameGustSchedule) {
    WindForce::Params p;
    p.seed = 42;
    const WindForce a(p), b(p);
    // b is queried backwards first: the schedule must not depend on the query order.
    for (double t = 60.0; t >= 0.0; t -= 0.37)
        (void)b.gustFactor(0, t);
    int lulls = 0;
    for (int i = 0; i <= 6000; ++i) {
        const double t = 0.01 * i;
        const double fa = a.gustFactor(0, t);
        ASSERT_EQ(fa, b.gustFactor(0, t)) << "t = " << t;
        ASSERT_EQ(a.windAt(0, t), b.windAt(0, t)) << "t = " << t;
        ASSERT_GE(fa, p.gustFloor - 1e-12);
        ASSERT_LE(fa, 1.0);
        lulls += fa < 0.5;
    }
    EXPECT_GT(lulls, 100); // a minute of wind has lulls (mean interval 3 s)
}

TEST(Wind, DifferentClothsHaveDifferentGustSchedules) {
    const WindForce wind{WindForce::Params{}};
    int differ = 0;
    const int samples = 6000;
    for (int i = 0; i < samples; ++i) {
        const double t = 0.01 * i;
        differ += std::abs(wind.gustFactor(0, t) - wind.gustFactor(1, t)) > 0.05;
    }
    EXPECT_GT(differ, samples / 20);
    // And a different seed changes the schedule of the same cloth.
    WindForce::Params other;
    other.seed = 2;
    const WindForce wind2(other);
    int differSeed = 0;
    for (int i = 0; i < samples; ++i)
        differSeed += std::abs(wind.gustFactor(0, 0.01 * i) - wind2.gustFactor(0, 0.01 * i)) > 0.05;
    EXPECT_GT(differSeed, samples / 20);
}

TEST(Wind, RampReachesFullSpeed) {
    const Vec3 full(6, 0, 1);
    const WindForce wind(steadyWind(full));
    EXPECT_NEAR(wind.windAt(0, 0.0).norm(), 0.0, 1e-12);
    EXPECT_NEAR((wind.windAt(0, 0.5) - 0.5 * full).norm(), 0.0, 1e-12); // smoothstep(½) = ½
    double prev = 0.0;
    for (int i = 1; i <= 100; ++i) {
        const double speed = wind.windAt(0, 0.01 * i).norm();
        EXPECT_GT(speed, prev);
        prev = speed;
    }
    EXPECT_NEAR((wind.windAt(0, 1.0) - full).norm(), 0.0, 1e-12);
    EXPECT_NEAR((wind.windAt(0, 7.5) - full).norm(), 0.0, 1e-12);
}

TEST(Wind, PushesAClothFacingItDownwind) {
    ClothBuilder b; // 16×16, 1 m, 1 kg, in the x-y plane facing ±z
    b.origin = Vec3(-0.5, 0, 0);
    b.pins = {{0, 0}, {b.width - 1, 0}};
    b.sizeAlongU(1.0);
    World w;
    b.addTo(w);
    w.addForce(std::make_unique<GravityForce>());
    w.addForce(std::make_unique<WindForce>(steadyWind(Vec3(0, 0, 5))));
    const double dt = 1e-3;
    for (int i = 0; i < 1000; ++i)
        ASSERT_FALSE(w.step(dt));
    double meanZ = 0.0, minZ = 1e9;
    for (const Vec3& p : w.state().x) {
        meanZ += p.z();
        minZ = std::min(minZ, p.z());
    }
    meanZ /= static_cast<double>(w.state().size());
    EXPECT_GT(meanZ, 0.05);  // blown several centimetres downwind in 1 s
    EXPECT_GE(minZ, -1e-12); // and no part upwind
    // Without the wind the cloth stays in its plane.
    World still;
    b.addTo(still);
    still.addForce(std::make_unique<GravityForce>());
    for (int i = 0; i < 200; ++i)
        ASSERT_FALSE(still.step(dt));
    for (const Vec3& p : still.state().x)
        ASSERT_EQ(p.z(), 0.0);
}

} // namespace
} // namespace telar::physics
