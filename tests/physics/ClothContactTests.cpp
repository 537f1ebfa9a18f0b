// Contact between cloth surfaces (issue 15): the intersection count on known shapes, two
// sheets pushed together, a fast sheet against a still one, a folded strip, threads.
#include "physics/ClothBuilder.h"
#include "physics/ClothContact.h"
#include "physics/ClothIntersections.h"
#include "physics/Parallel.h"
#include "physics/StandardForces.h"
#include "physics/World.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace telar::physics;

/// A horizontal n×n sheet of side `size` centred on (0, y, 0), 0.1 kg.
ClothBuilder sheet(const std::string& name, int n, double size, double y) {
    ClothBuilder b;
    b.name = name;
    b.width = b.height = n;
    b.sizeAlongU(size);
    b.totalMass = 0.1;
    b.origin = Vec3(-0.5 * size, y, -0.5 * size);
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, 0, 1);
    b.structural = {500.0, 0.5};
    b.shear = {250.0, 0.5};
    b.bend = {5.0, 0.05};
    return b;
}

/// The lowest point of cloth `c` minus the highest of cloth `below` over the same x–z.
double gapBetween(const World& w, int upper, int lower) {
    const Cloth& a = w.cloths()[static_cast<std::size_t>(upper)];
    const Cloth& b = w.cloths()[static_cast<std::size_t>(lower)];
    double lowA = 1e9, highB = -1e9;
    for (Index i = 0; i < a.count(); ++i)
        lowA = std::min(lowA, w.state().x[a.first + i].y());
    for (Index i = 0; i < b.count(); ++i)
        highB = std::max(highB, w.state().x[b.first + i].y());
    return lowA - highB;
}

/// A world of a pinned lower sheet at y = 0 and a free upper one at `y`, falling with
/// velocity `vy`, both 15×15 over 0.5 m, contact between cloths on, integrator `id`.
std::unique_ptr<World> twoSheets(double y, double vy, const std::string& id, int n = 15) {
    auto w = std::make_unique<World>();
    ClothBuilder lower = sheet("lower", n, 0.5, 0.0);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            lower.pins.push_back({i, j});
    lower.addTo(*w);
    ClothBuilder upper = sheet("upper", n, 0.45, y); // offset grid: particles over triangles
    upper.addTo(*w);
    const Cloth& up = w->cloths()[1];
    for (Index i = 0; i < up.count(); ++i)
        w->state().v[up.first + i] = Vec3(0, vy, 0);
    w->addForce(std::make_unique<GravityForce>(Vec3(0, -9.81, 0)));
    SolverSettings s;
    s.substeps = 4;
    w->setIntegrator(makeIntegrator(id, s));
    w->setClothContact({false, true, 0.3});
    w->finalize();
    return w;
}

TEST(ClothContact, ASheetDroppedOnAnotherStopsAtTheThickness) {
    // The upper sheet falls 5 cm onto the pinned lower one and comes to rest on it: its
    // lowest point ends between 0.9 and 1.1 × the 4 mm thickness above the lower sheet.
    auto w = twoSheets(0.05, 0.0, "xpbd");
    for (int k = 0; k < 120; ++k)
        ASSERT_FALSE(w->step(1.0 / 60.0));
    const double gap = gapBetween(*w, 1, 0);
    const double thickness = w->cloths()[1].thickness;
    EXPECT_GT(gap, 0.9 * thickness);
    EXPECT_LT(gap, 1.1 * thickness);
    EXPECT_EQ(countIntersections(w->cloths(), w->state().x).total, 0u);
}

TEST(ClothContact, WithoutContactTheSheetFallsThrough) {
    auto w = twoSheets(0.05, 0.0, "xpbd");
    w->setClothContact({false, false, 0.3});
    for (int k = 0; k < 60; ++k)
        ASSERT_FALSE(w->step(1.0 / 60.0));
    EXPECT_LT(gapBetween(*w, 1, 0), -0.1);
}

TEST(ClothContact, AFastSheetDoesNotTunnelThroughAStillOne) {
    // At 10 m/s the upper sheet moves 42 mm per substep (1/240 s), ten times the
    // thickness, and 167 mm per step: still caught, because the pairs come from boxes
    // swept over the whole step and each keeps the side the particle started on.
    auto w = twoSheets(0.1, -10.0, "xpbd");
    for (int k = 0; k < 30; ++k)
        ASSERT_FALSE(w->step(1.0 / 60.0));
    EXPECT_GT(gapBetween(*w, 1, 0), 0.5 * w->cloths()[1].thickness);
    EXPECT_EQ(countIntersections(w->cloths(), w->state().x).total, 0u);
}

TEST(ClothContact, ExplicitIntegratorsStopTheSheetToo) {
    // Symplectic Euler resolves the pairs after its step and changes the velocities by
    // what it moved (a velocity-level impulse). 1/8000 s: these light sheets' springs
    // are unstable at 1/2400 s even without contact.
    auto w = twoSheets(0.05, 0.0, "symplectic");
    const double dt = 1.0 / 8000.0;
    for (int k = 0; k < 8000; ++k)
        ASSERT_FALSE(w->step(dt));
    EXPECT_GT(gapBetween(*w, 1, 0), 0.5 * w->cloths()[1].thickness);
    EXPECT_EQ(countIntersections(w->cloths(), w->state().x).total, 0u);
}

TEST(ClothContact, AFoldedStripStaysFolded) {
    // A 1 m strip folded in two: its upper half 2 cm over its lower half (joined by a
    // bent end), falling onto a floor. Self-contact keeps the halves apart: no
    // intersecting triangles at any step, and the halves never closer than half the
    // thickness.
    World w;
    ClothBuilder b;
    b.name = "strip";
    b.width = 8;
    b.height = 40;
    b.spacing = 0.025;
    b.totalMass = 0.05;
    b.origin = Vec3(-0.0875, 0.2, -0.5);
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, 0, 1);
    b.structural = {500.0, 0.5};
    b.shear = {250.0, 0.5};
    b.bend = {0.5, 0.01};
    b.addTo(w);
    // Fold at row 20: rows 20..39 go back over rows 19..0, 2 cm higher.
    const Cloth& c = w.cloths().front();
    for (int j = 20; j < 40; ++j)
        for (int i = 0; i < 8; ++i) {
            const Vec3 below = w.state().x[c.global(i, 39 - j)];
            w.state().x[c.global(i, j)] = below + Vec3(0, 0.02, 0);
        }
    auto floor = std::make_unique<FloorCollider>();
    floor->y = 0.0;
    floor->xMin = floor->zMin = -5;
    floor->xMax = floor->zMax = 5;
    floor->friction = 0.5;
    w.addCollider(std::move(floor));
    w.addForce(std::make_unique<GravityForce>(Vec3(0, -9.81, 0)));
    SolverSettings s;
    s.substeps = 4;
    w.setIntegrator(makeIntegrator("xpbd", s));
    w.setClothContact({true, false, 0.3});
    w.finalize();
    ASSERT_EQ(countIntersections(w.cloths(), w.state().x).total, 0u);
    for (int k = 0; k < 90; ++k) {
        ASSERT_FALSE(w.step(1.0 / 60.0));
        ASSERT_EQ(countIntersections(w.cloths(), w.state().x).total, 0u) << "step " << k;
    }
    double closest = 1e9;
    for (int j = 22; j < 38; ++j)
        for (int i = 0; i < 8; ++i)
            closest = std::min(closest, w.state().x[c.global(i, j)].y() -
                                            w.state().x[c.global(i, 39 - j)].y());
    EXPECT_GT(closest, 0.5 * c.thickness);
}

TEST(ClothContact, SameResultOnOneAndTwoThreads) {
    auto run = [](int threads) {
        setThreadCount(threads);
        // 2 × 24² particles: enough for the searches to run in parallel (ClothContact.cpp).
        auto w = twoSheets(0.05, -2.0, "xpbd", 24);
        w->setClothContact({true, true, 0.3});
        for (int k = 0; k < 40; ++k)
            EXPECT_FALSE(w->step(1.0 / 60.0));
        return w->state().x;
    };
    const int before = threadCount();
    const auto one = run(1);
    const auto two = run(2);
    setThreadCount(before);
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i)
        ASSERT_EQ(one[i], two[i]) << "particle " << i;
}

} // namespace
