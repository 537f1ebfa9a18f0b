// Analytic checks of the integrators: free fall and the order of convergence measured on a
// two-mass spring oscillator whose exact solution is known.
#include "TestSupport.h"
#include "physics/StandardForces.h"

#include <gtest/gtest.h>

#include <cmath>

namespace telar::physics {
namespace {

using test::TwoMassOscillator;

constexpr double kG = 9.81;

TEST(FreeFall, Rk4MatchesParabolaAfterOneSecond) {
    const double y0 = 10.0;
    auto w = test::particles({Vec3(0, y0, 0)}, {0.7}, "rk4");
    w->addForce(std::make_unique<GravityForce>(Vec3(0, -kG, 0)));
    const int steps = 100; // dt = 0.01 s
    for (int i = 0; i < steps; ++i)
        ASSERT_FALSE(w->step(1.0 / steps));
    EXPECT_NEAR(w->time(), 1.0, 1e-12);
    const double fallen = y0 - w->state().x[0].y();
    const double expected = 0.5 * kG; // y = y0 - g t²/2 at t = 1 s
    EXPECT_NEAR(fallen, expected, 1e-5 * expected);
    EXPECT_NEAR(w->state().v[0].y(), -kG, 1e-5 * kG);
    EXPECT_EQ(w->state().x[0].x(), 0.0);
    EXPECT_EQ(w->state().x[0].z(), 0.0);
}

TEST(FreeFall, PinnedParticleDoesNotFall) {
    auto w = test::particles({Vec3(0, 1, 0), Vec3(1, 1, 0)}, {0.0, 1.0}, "rk4");
    w->addForce(std::make_unique<GravityForce>());
    for (int i = 0; i < 50; ++i)
        ASSERT_FALSE(w->step(0.01));
    EXPECT_EQ(w->state().x[0], Vec3(0, 1, 0));
    EXPECT_LT(w->state().x[1].y(), 0.0);
}

/// |separation(tEnd) - exact| for the oscillator integrated with `id` at step h.
double oscillatorError(const std::string& id, double h, double tEnd) {
    const TwoMassOscillator osc;
    auto w = osc.build(id);
    const int steps = static_cast<int>(std::lround(tEnd / h));
    for (int i = 0; i < steps; ++i)
        if (w->step(h))
            return NAN;
    return std::abs(TwoMassOscillator::separation(*w) - osc.exactSeparation(steps * h));
}

/// log2(e(h) / e(h/2)): the observed order of convergence.
double observedOrder(const std::string& id, double h) {
    // ω tEnd = 1.5 rad: far from a zero of sin(ωt), where first-order errors of the
    // symplectic Euler (a velocity offset of half a step) would vanish.
    const double tEnd = 0.5;
    const double coarse = oscillatorError(id, h, tEnd);
    const double fine = oscillatorError(id, 0.5 * h, tEnd);
    EXPECT_GT(fine, 0.0) << id << ": error below round-off, pick a larger h";
    return std::log2(coarse / fine);
}

// ωh = 0.06 and 0.03: in the asymptotic range (the next term is (ωh)² ≈ 0.4% smaller)
// and the error (~1e-8 m) still far above round-off (~1e-15 m).
TEST(Convergence, Rk4IsFourthOrder) {
    const double order = observedOrder("rk4", 0.02);
    EXPECT_NEAR(order, 4.0, 0.3);
}

TEST(Convergence, SymplecticEulerIsFirstOrder) {
    const double order = observedOrder("symplectic", 1e-3);
    EXPECT_NEAR(order, 1.0, 0.2);
}

TEST(Convergence, ExplicitEulerIsFirstOrder) {
    const double order = observedOrder("euler", 1e-3);
    EXPECT_NEAR(order, 1.0, 0.2);
}

TEST(Convergence, VelocityVerletIsSecondOrder) {
    const double order = observedOrder("verlet", 1e-2);
    EXPECT_NEAR(order, 2.0, 0.2);
}

TEST(Integrators, FactoryKnowsEveryListedId) {
    for (const char* id : integratorIds()) {
        auto integ = makeIntegrator(id);
        ASSERT_TRUE(integ) << id;
        EXPECT_EQ(integ->id(), id);
    }
    EXPECT_FALSE(makeIntegrator("leapfrog"));
}

} // namespace
} // namespace telar::physics
