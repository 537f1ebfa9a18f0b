// Counting cloth triangles that pass through each other (issue 15) on shapes whose answer
// is known.
#include "BenchScenario.h"
#include "physics/ClothBuilder.h"
#include "physics/ClothIntersections.h"
#include "physics/World.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace telar::physics;

/// An n×n square sheet of side `size` with corner `origin`, spanning u and v.
ClothBuilder square(const std::string& name, int n, double size, const Vec3& origin, const Vec3& u,
                    const Vec3& v) {
    ClothBuilder b;
    b.name = name;
    b.width = b.height = n;
    b.sizeAlongU(size);
    b.totalMass = 0.1;
    b.origin = origin;
    b.u = u;
    b.v = v;
    return b;
}

TEST(ClothIntersections, CountsTwoSquaresThroughEachOtherAndNoneApart) {
    // A 1 m square in the plane y = 0 (two triangles) and a 0.5 m square standing
    // vertically through its middle, from y = -0.25 to 0.25 (two triangles): the wall
    // crosses the floor along the segment x in [-0.25, 0.25], z = 0, which runs through
    // both floor triangles (they meet along the diagonal) and both wall triangles. Each
    // of the 2 × 2 pairs meets: 4. Moved 1 m up, the wall meets nothing.
    World w;
    square("floor", 2, 1.0, Vec3(-0.5, 0, -0.5), Vec3(1, 0, 0), Vec3(0, 0, 1)).addTo(w);
    square("wall", 2, 0.5, Vec3(-0.25, -0.25, 0.0), Vec3(1, 0, 0), Vec3(0, 1, 0)).addTo(w);
    const IntersectionCount crossing = countIntersections(w.cloths(), w.state().x);
    EXPECT_EQ(crossing.total, 4u);
    ASSERT_EQ(crossing.perPair.size(), 4u);
    EXPECT_EQ(crossing.perPair[0 * 2 + 1], 4u); // floor with wall
    EXPECT_EQ(crossing.perPair[0 * 2 + 0], 0u); // floor with itself
    EXPECT_EQ(crossing.perPair[1 * 2 + 1], 0u); // wall with itself
    const Cloth& wall = w.cloths()[1];
    for (Index i = 0; i < wall.count(); ++i)
        w.state().x[wall.first + i].y() += 1.0;
    EXPECT_EQ(countIntersections(w.cloths(), w.state().x).total, 0u);
}

TEST(ClothIntersections, AWallBesideTheSquareDoesNotCount) {
    // The same wall moved off the square's edge (x from 0.6 to 1.1): its triangles cross
    // the plane y = 0 but not the square.
    World w;
    square("floor", 2, 1.0, Vec3(-0.5, 0, -0.5), Vec3(1, 0, 0), Vec3(0, 0, 1)).addTo(w);
    square("wall", 2, 0.5, Vec3(0.6, -0.25, 0.0), Vec3(1, 0, 0), Vec3(0, 1, 0)).addTo(w);
    EXPECT_EQ(countIntersections(w.cloths(), w.state().x).total, 0u);
}

TEST(ClothIntersections, AFlatOrFoldedSheetDoesNotIntersectItselfAPassedThroughOneDoes) {
    World w;
    square("s", 20, 1.0, Vec3(-0.5, 0, -0.5), Vec3(1, 0, 0), Vec3(0, 0, 1)).addTo(w);
    auto& x = w.state().x;
    const Cloth& c = w.cloths().front();
    EXPECT_EQ(countIntersections(w.cloths(), x).total, 0u);
    // Rows 10..19 folded back over rows 9..0, 2 cm above them: two layers, no crossing.
    for (int j = 10; j < 20; ++j)
        for (int i = 0; i < 20; ++i)
            x[c.global(i, j)] = x[c.global(i, 19 - j)] + Vec3(0, 0.02, 0);
    EXPECT_EQ(countIntersections(w.cloths(), x).total, 0u);
    // Rows 14..16 of the upper layer pushed 4 cm down, through the lower layer: the
    // triangles of the dent cross the lower layer's.
    for (int j = 14; j <= 16; ++j)
        for (int i = 5; i < 15; ++i)
            x[c.global(i, j)].y() -= 0.04;
    const IntersectionCount dent = countIntersections(w.cloths(), x);
    EXPECT_GT(dent.total, 0u);
    EXPECT_EQ(dent.perPair[0], dent.total);
}

TEST(BenchScenario, FoldStartsTiltedThirtyDegreesAboveAFloor) {
    telar::bench::BenchConfig c;
    c.scenario = "fold";
    c.grid = 9;
    c.integrator = "xpbd";
    auto w = telar::bench::buildScenario(c);
    const Cloth& cl = w->cloths().front();
    const auto& x = w->state().x;
    // Centre 1 m above the floor, the v edge rising at 30°: rows span y = 1 ± 0.25.
    const Vec3 centre = x[cl.global(4, 4)];
    EXPECT_NEAR(centre.x(), 0.0, 1e-12);
    EXPECT_NEAR(centre.y(), 1.0, 1e-12);
    EXPECT_NEAR(x[cl.global(0, 0)].y(), 1.25, 1e-12);
    EXPECT_NEAR(x[cl.global(0, 8)].y(), 0.75, 1e-12);
    const double slope = std::atan2(x[cl.global(0, 0)].y() - x[cl.global(0, 8)].y(),
                                    x[cl.global(0, 8)].z() - x[cl.global(0, 0)].z());
    EXPECT_NEAR(slope * 180.0 / std::numbers::pi, 30.0, 1e-9);
    ASSERT_EQ(w->colliders().size(), 1u);
    EXPECT_EQ(w->colliders().front()->kind(), "floor");
    for (const Vec3& p : x)
        EXPECT_GT(p.y(), 0.5);
}

} // namespace
