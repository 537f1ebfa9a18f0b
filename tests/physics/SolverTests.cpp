// Behaviour of the solvers of issue 7: implicit Euler (Baraff & Witkin 1998), XPBD
// (Macklin et al. 2016/2019) with long-range attachments (Kim et al. 2012), and Provot
// strain limiting, on the two bench scenarios. No timing assertions here.
#include "BenchScenario.h"
#include "TestSupport.h"
#include "physics/Parallel.h"
#include "physics/XpbdSolver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace {

using namespace telar::physics;
using telar::bench::BenchConfig;

struct RunResult {
    bool healthy = true;
    double maxPenetrationAfter = 0.0; ///< worst over every step, m
};

RunResult run(World& w, double duration, double dt) {
    RunResult r;
    const auto steps = static_cast<int>(std::ceil(duration / dt - 1e-9));
    for (int i = 0; i < steps; ++i) {
        if (w.step(dt)) {
            r.healthy = false;
            break;
        }
        r.maxPenetrationAfter =
            std::max(r.maxPenetrationAfter, w.collisionStats().maxPenetrationAfter);
    }
    return r;
}

BenchConfig config(const std::string& scenario, int grid, const std::string& integrator) {
    BenchConfig c;
    c.scenario = scenario;
    c.grid = grid;
    c.integrator = integrator;
    return c;
}

double lowestY(const World& w) {
    double y = 1e300;
    for (const Vec3& p : w.state().x)
        y = std::min(y, p.y());
    return y;
}

class EverySolver : public ::testing::TestWithParam<const char*> {};

TEST_P(EverySolver, HangingClothSettlesBelowPinsSymmetrically) {
    const BenchConfig c = config("hang", 16, GetParam());
    auto w = telar::bench::buildScenario(c);
    const RunResult r = run(*w, 3.0, telar::bench::defaultTimeStep(c));
    ASSERT_TRUE(r.healthy) << GetParam();
    EXPECT_LT(w->kineticEnergy(), 5e-3) << "still moving";
    const double low = lowestY(*w);
    EXPECT_LT(low, -0.9) << "the lowest point hangs about a cloth length below the pins";
    EXPECT_GT(low, -1.2) << "the cloth is stretched beyond reason";
    EXPECT_LT(telar::bench::mirrorAsymmetry(*w), 1e-4);
}

TEST_P(EverySolver, DroppedClothRestsOnSphereWithoutEnteringIt) {
    const BenchConfig c = config("drop", 16, GetParam());
    auto w = telar::bench::buildScenario(c);
    const RunResult r = run(*w, 2.0, telar::bench::defaultTimeStep(c));
    ASSERT_TRUE(r.healthy) << GetParam();
    EXPECT_LE(r.maxPenetrationAfter, 1e-3);
    EXPECT_LE(w->maxPenetration(), 1e-3);
    // The middle of the cloth lies on top of the sphere (r = 0.3 at the origin).
    const Cloth& cl = w->cloths().front();
    const Vec3& mid = w->state().x[cl.global(cl.width / 2, cl.height / 2)];
    EXPECT_NEAR(mid.norm(), 0.3, 0.02);
    EXPECT_GT(mid.y(), 0.25);
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver,
                         ::testing::Values("symplectic", "rk4", "implicit", "xpbd"),
                         [](const auto& param) { return std::string(param.param); });

TEST(ImplicitEuler, StaysStableAtLargeStepsWhereRk4Explodes) {
    BenchConfig c = config("hang", 16, "rk4");
    c.stiffness = 20000.0; // N/m: ω h ≈ 70 at h = 1/30 s, far past RK4's limit of 2.8
    const double dt = 1.0 / 30.0;
    {
        auto w = telar::bench::buildScenario(c);
        EXPECT_FALSE(run(*w, 2.0, dt).healthy) << "RK4 was expected to blow up";
    }
    c.integrator = "implicit";
    auto w = telar::bench::buildScenario(c);
    ASSERT_TRUE(run(*w, 2.0, dt).healthy);
    EXPECT_LT(w->maxStrain(), 0.05);
    EXPECT_LT(w->kineticEnergy(), 1e-3);
}

TEST(XpbdSolver, StretchFallsAsSubstepsRise) {
    double previous = 1e300;
    for (int substeps : {2, 4, 8, 16}) {
        BenchConfig c = config("hang", 32, "xpbd");
        c.solver.substeps = substeps;
        c.solver.longRange = false; // the attachments would hide the trend
        auto w = telar::bench::buildScenario(c);
        ASSERT_TRUE(run(*w, 2.0, telar::bench::defaultTimeStep(c)).healthy) << substeps;
        const double stretch = std::max(0.0, -lowestY(*w) - 1.0);
        EXPECT_LT(stretch, previous) << substeps << " substeps";
        previous = stretch;
    }
}

TEST(XpbdSolver, LongRangeAttachmentsRemoveHangingStretch) {
    BenchConfig c = config("hang", 32, "xpbd");
    c.solver.substeps = 2;
    auto w = telar::bench::buildScenario(c);
    ASSERT_TRUE(run(*w, 2.0, telar::bench::defaultTimeStep(c)).healthy);
    EXPECT_LT(std::max(0.0, -lowestY(*w) - 1.0), 0.01);
    EXPECT_LT(w->maxStrain(), 0.1);
}

TEST(StrainLimiting, KeepsStructuralSpringsWithinTheLimit) {
    BenchConfig c = config("hang", 16, "symplectic");
    c.stiffness = 50.0; // soft: the corners stretch far beyond 10 %
    {
        auto w = telar::bench::buildScenario(c);
        ASSERT_TRUE(run(*w, 2.0, telar::bench::defaultTimeStep(c)).healthy);
        EXPECT_GT(w->maxStrain(), 0.2);
    }
    c.strainLimit = 0.1;
    auto w = telar::bench::buildScenario(c);
    w->setStrainLimit(0.1, 100); // enough Gauss-Seidel sweeps to converge at the pins
    ASSERT_TRUE(run(*w, 2.0, telar::bench::defaultTimeStep(c)).healthy);
    EXPECT_LT(w->maxStrain(), 0.1 + 1e-3);
}

/// Runs a scenario with 1 and with 2 threads and compares every position bit for bit.
void expectThreadCountIndependent(BenchConfig c, int steps, double dt) {
    std::vector<Vec3> results[2];
    for (int t = 0; t < 2; ++t) {
        setThreadCount(t + 1);
        auto w = telar::bench::buildScenario(c);
        for (int i = 0; i < steps; ++i)
            ASSERT_FALSE(w->step(dt)) << c.integrator << " step " << i;
        results[t] = w->state().x;
    }
    setThreadCount(1);
    ASSERT_EQ(results[0].size(), results[1].size());
    EXPECT_EQ(0,
              std::memcmp(results[0].data(), results[1].data(), results[0].size() * sizeof(Vec3)))
        << c.integrator << ": results depend on the thread count";
}

TEST(Determinism, XpbdIsBitIdenticalWithOneAndTwoThreads) {
    TELAR_SKIP_WITHOUT_THREADS();
    for (const char* scenario : {"hang", "drop", "swing"}) {
        BenchConfig c = config(scenario, 96, "xpbd"); // 9216 particles, 54k constraints
        c.solver.substeps = 4;
        // swing: 0.5 s, until the hard stretch limit and its early exit act.
        const int steps = std::string(scenario) == "swing" ? 30 : 10;
        expectThreadCountIndependent(c, steps, telar::bench::defaultTimeStep(c));
    }
}

TEST(Determinism, ImplicitIsBitIdenticalWithOneAndTwoThreads) {
    TELAR_SKIP_WITHOUT_THREADS();
    const BenchConfig c = config("drop", 96, "implicit");
    expectThreadCountIndependent(c, 8, telar::bench::defaultTimeStep(c));
}

TEST(Determinism, StrainLimitingIsBitIdenticalWithOneAndTwoThreads) {
    TELAR_SKIP_WITHOUT_THREADS();
    BenchConfig c = config("hang", 96, "symplectic");
    c.stiffness = 50.0;
    c.strainLimit = 0.1;
    expectThreadCountIndependent(c, 60, telar::bench::defaultTimeStep(c));
}

} // namespace
