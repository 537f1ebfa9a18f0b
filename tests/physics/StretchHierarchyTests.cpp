// The multilevel stretch limits of XPBD (StretchHierarchy): they remove stretch that spans
// many particles, never touch a cloth that is not stretched, keep pins and mirror symmetry,
// and keep an unpinned cloth dropped on a sphere from tearing at a few substeps.
#include "BenchScenario.h"
#include "TestSupport.h"
#include "physics/Parallel.h"
#include "physics/StretchHierarchy.h"
#include "physics/World.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using namespace telar::physics;

struct Grid {
    Cloth cloth;
    std::vector<Vec3> x;
    std::vector<double> w;
};

/// A flat w×w grid in the x-z plane, stretched by `sx` along x, centred on the origin, so
/// that it is mirror-symmetric bit for bit.
Grid flatGrid(int n, double sx) {
    Grid g;
    g.cloth.width = g.cloth.height = n;
    g.cloth.spacing = 1.0 / (n - 1);
    g.x.resize(static_cast<std::size_t>(n) * n);
    g.w.assign(g.x.size(), 4096.0);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double u = (i - 0.5 * (n - 1)) * g.cloth.spacing;
            const double v = (j - 0.5 * (n - 1)) * g.cloth.spacing;
            g.x[g.cloth.local(i, j)] = Vec3(sx * u, 1.0, v);
        }
    return g;
}

/// Mean and largest strain of the grid's structural neighbours.
std::pair<double, double> strain(const Grid& g) {
    const Cloth& c = g.cloth;
    double sum = 0, worst = -1e300;
    int count = 0;
    for (int j = 0; j < c.height; ++j)
        for (int i = 0; i < c.width; ++i) {
            const Vec3& p = g.x[c.local(i, j)];
            if (i + 1 < c.width) {
                const double s = (g.x[c.local(i + 1, j)] - p).norm() / c.spacing - 1.0;
                sum += s;
                worst = std::max(worst, s);
                ++count;
            }
            if (j + 1 < c.height) {
                const double s = (g.x[c.local(i, j + 1)] - p).norm() / c.spacing - 1.0;
                sum += s;
                worst = std::max(worst, s);
                ++count;
            }
        }
    return {sum / count, worst};
}

StretchHierarchy built(const Grid& g) {
    StretchHierarchy h;
    const std::vector<Cloth> cloths{g.cloth};
    h.build(cloths, g.w, 0.0);
    return h;
}

TEST(StretchHierarchy, BuildsCoarserLevelsForLargerCloth) {
    EXPECT_EQ(built(flatGrid(8, 1.0)).levels(), 0u); // under two cells of 4
    EXPECT_EQ(built(flatGrid(16, 1.0)).levels(), 1u);
    EXPECT_EQ(built(flatGrid(64, 1.0)).levels(), 2u);
    EXPECT_EQ(built(flatGrid(128, 1.0)).levels(), 2u); // strides 4 and 16
    EXPECT_EQ(built(flatGrid(256, 1.0)).levels(), 3u);
}

TEST(StretchHierarchy, RemovesMostOfAUniformStretchInOnePass) {
    // A uniform 20 % stretch across 64 particles: a local sweep moves it by one particle
    // per colour; the coarse levels take most of it out at once.
    Grid g = flatGrid(64, 1.2);
    const StretchHierarchy h = built(g);
    EXPECT_NEAR(strain(g).first, 0.10, 0.005); // half the springs run along x
    h.apply(g.x, g.w);
    const auto [mean, worst] = strain(g);
    EXPECT_LT(mean, 0.025);
    EXPECT_LT(worst, 0.2);
    for (int pass = 0; pass < 5; ++pass)
        h.apply(g.x, g.w);
    EXPECT_LT(strain(g).first, 0.005);
}

TEST(StretchHierarchy, LeavesAnUnstretchedClothAlone) {
    // At rest length, compressed, and folded in half: no chord is longer than its rest
    // distance, so nothing may move (not even by round-off).
    for (double sx : {1.0, 0.7}) {
        Grid g = flatGrid(64, sx);
        const std::vector<Vec3> before = g.x;
        built(g).apply(g.x, g.w);
        EXPECT_EQ(g.x, before) << "scale " << sx;
    }
    Grid g = flatGrid(64, 1.0);
    for (Vec3& p : g.x)
        if (p.x() > 0) // fold the right half over the left, 2 cm above it
            p = Vec3(-p.x(), 1.02, p.z());
    const std::vector<Vec3> before = g.x;
    built(g).apply(g.x, g.w);
    EXPECT_EQ(g.x, before);
}

TEST(StretchHierarchy, NeverMovesPinnedParticles) {
    Grid g = flatGrid(64, 1.3);
    const Index pinA = g.cloth.local(0, 0), pinB = g.cloth.local(63, 0);
    g.w[pinA] = g.w[pinB] = 0.0;
    const Vec3 a = g.x[pinA], b = g.x[pinB];
    const StretchHierarchy h = built(g);
    for (int pass = 0; pass < 3; ++pass)
        h.apply(g.x, g.w);
    EXPECT_EQ(g.x[pinA], a);
    EXPECT_EQ(g.x[pinB], b);
    EXPECT_LT(strain(g).first, 0.15 * 0.5); // the rest still contracts
}

TEST(StretchHierarchy, KeepsAMirrorSymmetricClothExactlySymmetric) {
    // Odd-cell levels keep nodes in mirror pairs on an even side; colours are closed
    // under the mirrors; bilinear weights of mirrored particles are swapped exactly.
    for (int n : {16, 64, 128}) {
        Grid g = flatGrid(n, 1.25);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) { // a symmetric bump, so that links differ
                const double u = g.x[g.cloth.local(i, j)].x(), v = g.x[g.cloth.local(i, j)].z();
                g.x[g.cloth.local(i, j)].y() += 0.1 * std::cos(3 * u) * std::cos(2 * v);
            }
        const StretchHierarchy h = built(g);
        for (int pass = 0; pass < 3; ++pass)
            h.apply(g.x, g.w);
        double worst = 0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n / 2; ++i) {
                const Vec3& a = g.x[g.cloth.local(i, j)];
                const Vec3& b = g.x[g.cloth.local(n - 1 - i, j)];
                const Vec3& c = g.x[g.cloth.local(i, n - 1 - j)];
                worst = std::max({worst, std::abs(a.x() + b.x()), std::abs(a.y() - b.y()),
                                  std::abs(a.z() - b.z()), std::abs(a.z() + c.z()),
                                  std::abs(a.y() - c.y())});
            }
        EXPECT_EQ(worst, 0.0) << "n = " << n;
    }
}

struct DropResult {
    bool healthy = true;
    double peakStrain = 0.0;
    double penetration = 0.0;
    double asymmetry = 0.0;
};

DropResult drop(int grid, int substeps, bool multilevel, double duration) {
    telar::bench::BenchConfig c;
    c.scenario = "drop";
    c.grid = grid;
    c.integrator = "xpbd";
    c.solver.substeps = substeps;
    c.solver.multilevel = multilevel;
    auto w = telar::bench::buildScenario(c);
    DropResult r;
    const double dt = 1.0 / 60.0;
    for (int i = 0; i < static_cast<int>(std::lround(duration / dt)); ++i) {
        if (w->step(dt)) {
            r.healthy = false;
            break;
        }
        r.peakStrain = std::max(r.peakStrain, w->lastMaxStrain());
        r.penetration = std::max(r.penetration, w->collisionStats().maxPenetrationAfter);
    }
    r.asymmetry = telar::bench::mirrorAsymmetry(*w);
    return r;
}

TEST(StretchHierarchy, KeepsADroppedClothWholeAtTwoSubsteps) {
    // 48×48 cloth hitting the sphere at 3.4 m/s with 2 substeps per 60 Hz frame. Without
    // the coarse levels the contact patch stretches to several times its size (a peak
    // strain of about 4.5); with them it stays under about 0.5 and at rest.
    const DropResult with = drop(48, 2, true, 1.5);
    const DropResult without = drop(48, 2, false, 1.5);
    EXPECT_TRUE(with.healthy);
    EXPECT_LT(with.peakStrain, 0.65);
    EXPECT_GT(without.peakStrain, 3.0 * with.peakStrain);
    EXPECT_LT(with.penetration, 1e-3);
    EXPECT_EQ(with.asymmetry, 0.0);
}

TEST(StretchHierarchy, DropThroughImpactIsBitIdenticalWithOneAndTwoThreads) {
    TELAR_SKIP_WITHOUT_THREADS();
    // 0.6 s: the cloth hits the sphere at 0.38 s, so contacts, the coarse levels and
    // their parallel prolongation (96×96 = 9216 particles) all take part.
    std::vector<Vec3> results[2];
    for (int t = 0; t < 2; ++t) {
        telar::physics::setThreadCount(t + 1);
        telar::bench::BenchConfig c;
        c.scenario = "drop";
        c.grid = 96;
        c.integrator = "xpbd";
        c.solver.substeps = 2;
        auto w = telar::bench::buildScenario(c);
        for (int i = 0; i < 36; ++i)
            ASSERT_FALSE(w->step(1.0 / 60.0)) << "step " << i;
        // On the sphere (r = 0.3 m at the origin): the contacts are projected inside the
        // substeps, so the colliders after the step find none to count; count them here.
        std::size_t touching = 0;
        for (const Vec3& p : w->state().x)
            touching += p.norm() < 0.3 + 0.01 ? 1 : 0;
        EXPECT_GT(touching, 1000u);
        results[t] = w->state().x;
    }
    telar::physics::setThreadCount(1);
    ASSERT_EQ(results[0].size(), results[1].size());
    EXPECT_EQ(0,
              std::memcmp(results[0].data(), results[1].data(), results[0].size() * sizeof(Vec3)));
}

} // namespace
