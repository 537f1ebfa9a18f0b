// Springs: Hooke's law and axial damping (seed §3.7.2), the two-mass period and energy
// conservation of an undamped chain.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace telar::physics {
namespace {

using test::TwoMassOscillator;

StateView viewOf(const World& w) {
    return StateView{w.state().x, w.state().v, w.state().invMass, w.time()};
}

TEST(Spring, HookeForceAlongTheAxis) {
    const Vec3 dir = Vec3(1, 2, -2) / 3.0; // unit
    auto w = test::particles({Vec3(0.1, 0.2, 0.3), Vec3(0.1, 0.2, 0.3) + 1.25 * dir}, {1, 1});
    w->springs().add(0, 1, 1.0, SpringKind::Structural, SpringParams{40.0, 0.0});
    w->finalize();
    std::vector<Vec3> f(2);
    w->forces(viewOf(*w), f);
    const Vec3 expected = 40.0 * 0.25 * dir; // pulls a towards b
    EXPECT_NEAR((f[0] - expected).norm(), 0.0, 1e-12);
    EXPECT_NEAR((f[1] + expected).norm(), 0.0, 1e-12);
    EXPECT_NEAR(w->springs().potentialEnergy(w->state().x), 0.5 * 40.0 * 0.25 * 0.25, 1e-12);
}

TEST(Spring, DampingActsOnlyAlongTheAxis) {
    auto w = test::particles({Vec3::Zero(), Vec3(1, 0, 0)}, {1, 1});
    w->springs().add(0, 1, 1.0, SpringKind::Structural, SpringParams{40.0, 3.0});
    w->finalize();
    std::vector<Vec3> f(2);
    // b moves sideways: no axial relative velocity, no damping force.
    w->state().v[1] = Vec3(0, 2, 5);
    w->forces(viewOf(*w), f);
    EXPECT_NEAR(f[0].norm(), 0.0, 1e-12);
    // b moves away along the axis at 2 m/s: a is pulled along +x by c·2.
    w->state().v[1] = Vec3(2, 2, 5);
    std::fill(f.begin(), f.end(), Vec3::Zero());
    w->forces(viewOf(*w), f);
    EXPECT_NEAR((f[0] - Vec3(6, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((f[1] + Vec3(6, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(TwoMassSpring, PeriodIsTwoPiSqrtReducedMassOverK) {
    const TwoMassOscillator osc;
    const double expected = 2.0 * std::numbers::pi * std::sqrt(osc.reducedMass() / osc.k);
    const double dt = expected / 1000.0;
    auto w = osc.build("rk4");
    // Zero crossings of the extension, linearly interpolated between steps.
    std::vector<double> crossings;
    double prevExt = TwoMassOscillator::separation(*w) - osc.rest;
    while (w->time() < 5.2 * expected) {
        const double t0 = w->time();
        ASSERT_FALSE(w->step(dt));
        const double ext = TwoMassOscillator::separation(*w) - osc.rest;
        if ((prevExt > 0.0) != (ext > 0.0))
            crossings.push_back(t0 + dt * prevExt / (prevExt - ext));
        prevExt = ext;
    }
    ASSERT_GE(crossings.size(), 10u);
    // Consecutive crossings are half a period apart.
    const double measured =
        2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    EXPECT_NEAR(measured, expected, 1e-3 * expected);
    // The centre of mass stays put (no external force).
    const Vec3 com = (osc.m1 * w->state().x[0] + osc.m2 * w->state().x[1]) / (osc.m1 + osc.m2);
    const Vec3 com0 = Vec3(osc.m2 * (osc.rest + osc.stretch) / (osc.m1 + osc.m2), 0, 0);
    EXPECT_NEAR((com - com0).norm(), 0.0, 1e-9);
}

TEST(SpringChain, Rk4ConservesEnergyWithoutDamping) {
    // Ten 0.1 kg beads on nine k = 100 N/m springs, stretched and bent out of line: a
    // nonlinear 3D motion. Stiffest mode ω ≈ 2√(k/m) ≈ 63 rad/s, so ωh ≈ 0.06.
    const int n = 10;
    std::vector<Vec3> x;
    std::vector<double> m(n, 0.1);
    for (int i = 0; i < n; ++i)
        x.emplace_back(0.12 * i, 0.03 * std::sin(1.3 * i), 0.02 * std::cos(0.7 * i));
    auto w = test::particles(x, m, "rk4");
    for (int i = 0; i + 1 < n; ++i)
        w->springs().add(i, i + 1, 0.1, SpringKind::Structural, SpringParams{100.0, 0.0});
    w->finalize();
    auto energy = [&] { return w->kineticEnergy() + w->springs().potentialEnergy(w->state().x); };
    const double e0 = energy();
    ASSERT_GT(e0, 0.01);
    double worst = 0.0, maxKinetic = 0.0;
    const double dt = 1e-3;
    for (int s = 0; s < 10000; ++s) { // 10 s
        ASSERT_FALSE(w->step(dt));
        worst = std::max(worst, std::abs(energy() - e0));
        maxKinetic = std::max(maxKinetic, w->kineticEnergy());
    }
    EXPECT_LT(worst / e0, 1e-3);
    EXPECT_GT(maxKinetic, 0.3 * e0); // it really moved: energy went back and forth
}

} // namespace
} // namespace telar::physics
