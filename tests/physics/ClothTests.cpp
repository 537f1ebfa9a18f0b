// Cloth grids: building, a hanging cloth's equilibrium, normals and determinism.
#include "BenchScenario.h"
#include "TestSupport.h"
#include "physics/ClothBuilder.h"
#include "physics/Normals.h"
#include "physics/Parallel.h"
#include "physics/StandardForces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace telar::physics {
namespace {

TEST(ClothBuilder, BuildsGridSpringsAndPins) {
    World w;
    ClothBuilder b;
    b.width = 5;
    b.height = 4;
    b.sizeAlongU(1.0);
    b.origin = Vec3(-0.5, 0, 0);
    b.pins = {{0, 0}, {4, 0}};
    const int c = b.addTo(w);
    ASSERT_EQ(c, 0);
    const Cloth& cloth = w.cloths()[0];
    EXPECT_EQ(cloth.count(), 20u);
    EXPECT_EQ(cloth.triangles.size(), 2u * 4 * 3);
    // structural 4·4 + 5·3, bend 3·4 + 5·2, shear 2·4·3
    EXPECT_EQ(w.springs().size(), std::size_t{31 + 22 + 24});
    EXPECT_TRUE(w.state().isPinned(cloth.global(0, 0)));
    EXPECT_TRUE(w.state().isPinned(cloth.global(4, 0)));
    EXPECT_FALSE(w.state().isPinned(cloth.global(2, 0)));
    EXPECT_DOUBLE_EQ(1.0 / w.state().invMass[cloth.global(2, 2)], 1.0 / 20.0);
    EXPECT_NEAR((w.state().x[cloth.global(4, 3)] - Vec3(0.5, -0.75, 0)).norm(), 0.0, 1e-12);
    for (std::size_t s = 0; s < w.springs().size(); ++s) {
        const double len =
            (w.state().x[w.springs().endB(s)] - w.state().x[w.springs().endA(s)]).norm();
        EXPECT_NEAR(len, w.springs().restLength(s), 1e-12); // built at rest
    }
}

TEST(ClothBuilder, RejectsBadInputNamingTheField) {
    World w;
    ClothBuilder b;
    b.width = 1;
    EXPECT_THROW(b.addTo(w), std::invalid_argument);
    b = ClothBuilder{};
    b.pins = {{16, 0}};
    try {
        b.addTo(w);
        FAIL() << "a pin outside the grid was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("pin"), std::string::npos);
    }
    EXPECT_EQ(w.state().size(), 0u); // nothing was added
}

TEST(HangingCloth, SettlesBelowPinsSymmetrically) {
    // The bench's hang: 1 m × 1 m, 1 kg, pinned at (±0.5, 0, 0), springs damped at 10% of
    // critical; plus still air, dv/dt = -v / (1 s), so that it comes to rest.
    bench::BenchConfig cfg;
    cfg.grid = 16;
    cfg.stiffness = 500.0;
    auto w = bench::buildScenario(cfg);
    w->addForce(std::make_unique<DragForce>(1.0, true));
    const int n = cfg.grid;
    const Cloth& c = w->cloths()[0];
    const Vec3 leftPin = w->state().x[c.global(0, 0)];
    const Vec3 rightPin = w->state().x[c.global(n - 1, 0)];
    ASSERT_EQ(leftPin, Vec3(-0.5, 0, 0));

    // "Settled": the rms speed of the 1 kg cloth below 1 mm/s, i.e. KE < ½ M (1 mm/s)².
    const double settled = 0.5 * 1.0 * 1e-3 * 1e-3;
    const double dt = 1e-3; // half the default step: RK4 far inside its stability limit
    ASSERT_LT(dt, bench::defaultTimeStep(cfg));
    double peak = 0.0, lateMax = 0.0;
    for (int s = 0; s < 15000; ++s) { // 15 s
        ASSERT_FALSE(w->step(dt)) << w->lastIssue()->message();
        peak = std::max(peak, w->kineticEnergy());
        if (s >= 14000) // the whole last second, not one lucky instant
            lateMax = std::max(lateMax, w->kineticEnergy());
    }
    EXPECT_GT(peak, 100.0 * settled); // it did swing
    EXPECT_LT(lateMax, settled);

    const auto& x = w->state().x;
    EXPECT_EQ(x[c.global(0, 0)], leftPin);
    EXPECT_EQ(x[c.global(n - 1, 0)], rightPin);
    double lowest = 1e9;
    for (const Vec3& p : x)
        lowest = std::min(lowest, p.y());
    // Below the pins by more than the cloth's unstretched length (1 m): it hangs and its
    // springs carry its weight; but not torn apart either.
    EXPECT_LT(lowest, leftPin.y() - 1.0);
    EXPECT_GT(lowest, leftPin.y() - 1.3);
    EXPECT_LT(w->maxStrain(), 0.3);
    EXPECT_EQ(w->lastMaxStrain(), w->maxStrain()); // the health check's figure, same number
    EXPECT_LT(bench::mirrorAsymmetry(*w), 1e-4); // left/right symmetric about x = 0
}

TEST(Normals, FlatGridNormalsAreUnitAndPerpendicular) {
    World w;
    ClothBuilder b;
    b.width = 7;
    b.height = 5;
    b.spacing = 0.1;
    b.origin = Vec3(0.3, 1.0, -0.2);
    b.u = Vec3(1, 1, 0).normalized(); // a tilted plane
    b.v = Vec3(0, 0, 1);
    b.addTo(w);
    const Cloth& c = w.cloths()[0];
    std::vector<Vec3> nrm(c.count());
    computeNormals(c, w.state().x, nrm);
    const Vec3 plane = b.u.cross(b.v).normalized();
    const double sign = nrm[0].dot(plane) > 0 ? 1.0 : -1.0;
    for (const Vec3& nn : nrm) {
        EXPECT_NEAR(nn.norm(), 1.0, 1e-12);
        EXPECT_NEAR(nn.dot(b.u), 0.0, 1e-12);
        EXPECT_NEAR(nn.dot(b.v), 0.0, 1e-12);
        EXPECT_NEAR(nn.dot(plane), sign, 1e-12); // all on the same side
    }
    std::vector<double> areas(c.count());
    computeVertexAreas(c, w.state().x, areas);
    double total = 0.0;
    for (double a : areas)
        total += a;
    EXPECT_NEAR(total, 0.6 * 0.4, 1e-12);
}

/// Runs the bench's hang scenario for `steps` steps and returns the positions.
std::vector<Vec3> runHang(int grid, int steps) {
    bench::BenchConfig cfg;
    cfg.scenario = "hang";
    cfg.grid = grid;
    auto w = bench::buildScenario(cfg);
    const double dt = bench::defaultTimeStep(cfg);
    for (int s = 0; s < steps; ++s)
        EXPECT_FALSE(w->step(dt));
    return w->state().x;
}

TEST(Determinism, SameHangRunTwiceIsBitIdentical) {
    setThreadCount(1);
    const auto a = runHang(24, 300);
    const auto b = runHang(24, 300);
    EXPECT_TRUE(test::bitIdentical(a, b));
}

TEST(Determinism, ThreadCountDoesNotChangeResults) {
    TELAR_SKIP_WITHOUT_THREADS();
    const int grid = 80; // 6400 particles > kParallelThreshold: the loops really go parallel
    static_assert(80 * 80 > kParallelThreshold);
    setThreadCount(1);
    const auto one = runHang(grid, 8);
    setThreadCount(2);
    const auto two = runHang(grid, 8);
    setThreadCount(1);
    EXPECT_TRUE(test::bitIdentical(one, two));
    // And the run did move the cloth (the comparison is not of two initial states).
    bench::BenchConfig cfg;
    cfg.grid = grid;
    EXPECT_NE(one[cfg.grid * 2 + 3].y(),
              bench::buildScenario(cfg)->state().x[cfg.grid * 2 + 3].y());
}

} // namespace
} // namespace telar::physics
