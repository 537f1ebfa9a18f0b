// XPBD in motion (issue 13): the swing scenario, the hard stretch limit and the coarse
// levels on pinned cloths, and contacts projected inside every substep. No timing here.
#include "BenchScenario.h"
#include "physics/Parallel.h"
#include "physics/XpbdSolver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using namespace telar::physics;
using telar::bench::BenchConfig;

struct Motion {
    bool healthy = true;
    double peakStrain = 0.0; ///< largest structural strain after any step
    double overshoot = 0.0;  ///< deepest penetration the colliders found, m
};

Motion runXpbd(const std::string& scenario, int grid, const SolverSettings& s, double duration) {
    BenchConfig c;
    c.scenario = scenario;
    c.grid = grid;
    c.integrator = "xpbd";
    c.solver = s;
    auto w = telar::bench::buildScenario(c);
    Motion m;
    const double dt = telar::bench::defaultTimeStep(c);
    const auto steps = static_cast<int>(std::ceil(duration / dt - 1e-9));
    for (int k = 0; k < steps; ++k) {
        if (w->step(dt)) {
            m.healthy = false;
            break;
        }
        m.peakStrain = std::max(m.peakStrain, w->lastMaxStrain());
    }
    m.overshoot = w->collisionStats().maxPenetrationBefore;
    return m;
}

SolverSettings twoSubsteps() {
    SolverSettings s;
    s.substeps = 2;
    return s;
}

TEST(BenchScenario, SwingStartsHorizontalAndPinnedAtTwoCorners) {
    BenchConfig c;
    c.scenario = "swing";
    c.grid = 8;
    c.integrator = "xpbd";
    auto w = telar::bench::buildScenario(c);
    const Cloth& cl = w->cloths().front();
    const auto& s = w->state();
    for (const Vec3& p : s.x) {
        EXPECT_EQ(p.y(), 0.0);
        EXPECT_LE(std::abs(p.x()), 0.5 + 1e-12);
        EXPECT_LE(std::abs(p.z()), 0.5 + 1e-12);
    }
    int pins = 0;
    for (Index i = 0; i < cl.count(); ++i)
        pins += s.isPinned(cl.first + i) ? 1 : 0;
    EXPECT_EQ(pins, 2);
    EXPECT_TRUE(s.isPinned(cl.global(0, 0)));
    EXPECT_TRUE(s.isPinned(cl.global(7, 0)));
    EXPECT_NEAR((s.x[cl.global(0, 0)] - Vec3(-0.5, 0, -0.5)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((s.x[cl.global(7, 0)] - Vec3(0.5, 0, -0.5)).norm(), 0.0, 1e-12);
    EXPECT_TRUE(w->colliders().empty());
}

TEST(XpbdSolver, CoarseLevelsKeepASwingingPinnedClothTogether) {
    // Long-range attachments alone make the swinging cloth a fan of pendulums of
    // different periods that shear apart along v (peak strain 0.66 at N = 64); the coarse
    // levels on the pinned cloth keep it near 0.10. Without the hard stretch limit, so
    // that the coarse levels are what is measured.
    SolverSettings s = twoSubsteps();
    s.stretchLimit = 0.0;
    const Motion with = runXpbd("swing", 64, s, 2.0);
    s.multilevel = false;
    const Motion without = runXpbd("swing", 64, s, 2.0);
    ASSERT_TRUE(with.healthy);
    EXPECT_LT(with.peakStrain, 0.2);
    EXPECT_GT(without.peakStrain, 3.0 * with.peakStrain);
}

TEST(XpbdSolver, HardStretchLimitBoundsTheSwingsPeakStrain) {
    // Without the limit the springs next to the corner pins reach 6.7 % (N = 32); with
    // it no structural spring ends any step beyond the 5 % limit.
    SolverSettings s = twoSubsteps();
    ASSERT_EQ(s.stretchLimit, 0.05);
    const Motion limited = runXpbd("swing", 32, s, 2.0);
    s.stretchLimit = 0.0;
    const Motion free = runXpbd("swing", 32, s, 2.0);
    ASSERT_TRUE(limited.healthy);
    EXPECT_LE(limited.peakStrain, 0.05 + 1e-9);
    EXPECT_GT(free.peakStrain, 0.055);
}

TEST(XpbdSolver, ContactsInsideTheSubstepsLeaveNothingForTheColliders) {
    // The drop hits the sphere at 3.7 m/s, 31 mm per substep of 1/120 s. Contacts after
    // the substep only let the springs pull the cloth about 37 mm into the sphere
    // before the colliders push it out; projected inside the substep, last, they leave
    // nothing.
    SolverSettings s = twoSubsteps();
    const Motion inner = runXpbd("drop", 32, s, 1.0);
    s.innerContacts = false;
    const Motion after = runXpbd("drop", 32, s, 1.0);
    ASSERT_TRUE(inner.healthy);
    ASSERT_TRUE(after.healthy);
    EXPECT_LE(inner.overshoot, 1e-3);
    EXPECT_GT(after.overshoot, 0.02);
}

SolverSettings stiffRounds(int rounds) {
    SolverSettings s;
    s.substeps = 3;
    s.stretchLimit = 0.025;
    s.limitRounds = rounds;
    return s;
}

TEST(XpbdSolver, LimitRoundsCutTheDropsPeakStrainAtImpact) {
    // At impact the sweeps of one substep cannot carry the sphere's stop across the
    // cloth: with a 2.5 % limit the drop (N = 64, 3 substeps) peaks at 17.5 %. Rounds of
    // contacts, coarse levels and limit sweeps while springs stay over 3 % bring it to
    // 7.8 %, and the cloth at rest on the sphere from 5.0 % to 4.1 % at 2 s.
    const Motion plain = runXpbd("drop", 64, stiffRounds(0), 2.0);
    const Motion rounds = runXpbd("drop", 64, stiffRounds(8), 2.0);
    ASSERT_TRUE(plain.healthy);
    ASSERT_TRUE(rounds.healthy);
    EXPECT_GT(plain.peakStrain, 0.15);
    EXPECT_LT(rounds.peakStrain, 0.09);
    EXPECT_LE(rounds.overshoot, 1e-3);
}

TEST(XpbdSolver, LimitRoundsGiveTheSameResultOnOneAndTwoThreads) {
    // The global rounds decide from integer counts summed over the threads and the rounds
    // near the hot springs run serially in colour order: the same positions to the bit.
    auto run = [](int threads) {
        telar::physics::setThreadCount(threads);
        BenchConfig c;
        c.scenario = "drop";
        c.grid = 64;
        c.integrator = "xpbd";
        c.solver = stiffRounds(8);
        auto w = telar::bench::buildScenario(c);
        for (int k = 0; k < 45; ++k) // 0.75 s: the impact and the first rest
            w->step(1.0 / 60.0);
        return w->state().x;
    };
    const int before = telar::physics::threadCount();
    const auto one = run(1);
    const auto two = run(2);
    telar::physics::setThreadCount(before);
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i)
        ASSERT_EQ(one[i], two[i]) << "particle " << i;
}

} // namespace
