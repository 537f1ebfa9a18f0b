// The curtain scene (seed §5.3) as a viewer would see it: the steered sphere moves, hits
// the curtain and dents it; the scene stays healthy at its defaults.
#include "SceneHarness.h"

#include <QFile>

#include <gtest/gtest.h>

#include <cmath>

using telar::physics::Vec3;
using telar::test::SceneRun;

namespace {

// A smaller curtain keeps the test fast; the behaviour does not depend on the resolution.
telar::ParamValues smallCurtain() {
    return {{QStringLiteral("columns"), 20}, {QStringLiteral("rows"), 18}};
}

} // namespace

TEST(CurtainScene, StaysHealthyForTenSecondsAtDefaults) {
    SceneRun h(QStringLiteral("curtain"));
    ASSERT_TRUE(h.advanceTo(10.0)) << h.issue()->message();
    auto& w = h.world();
    double lowest = 1e9, highest = -1e9;
    for (const Vec3& x : w.state().x) {
        lowest = std::min(lowest, x.y());
        highest = std::max(highest, x.y());
    }
    const double strain = w.maxStrain();
    std::printf("curtain 10 s: y in [%.3f, %.3f] m, max strain %.4f, KE %.4f J, sphere y %.3f\n",
                lowest, highest, strain, w.kineticEnergy(), w.bodies()[0].x.y());
    EXPECT_GT(lowest, -0.01);                    // the hem never goes through the floor
    EXPECT_LT(highest, 2.3);                     // nothing above the rail
    EXPECT_LT(strain, 0.15);                     // a cotton curtain, not rubber
    EXPECT_NEAR(w.bodies()[0].x.y(), 0.3, 0.01); // the sphere rests on the floor
    // The wind moves it: the curtain is not hanging flat in z = 0 any more.
    double maxZ = 0.0;
    for (const Vec3& x : w.state().x)
        maxZ = std::max(maxZ, std::abs(x.z()));
    EXPECT_GT(maxZ, 0.05);
}

TEST(CurtainScene, SteeredSphereHitsAndDentsTheCurtain) {
    SceneRun pushed(QStringLiteral("curtain"), smallCurtain());
    SceneRun still(QStringLiteral("curtain"), smallCurtain());
    ASSERT_TRUE(pushed.advanceTo(1.0));
    ASSERT_TRUE(still.advanceTo(1.0));
    const Vec3 start = pushed.world().bodies()[0].x;
    // Drive it forward along the floor into the curtain's lower part.
    pushed.action(QStringLiteral("forward"), true);
    // Until the sphere's front passes the curtain plane by 0.25 m.
    double t = 1.0;
    while (pushed.world().bodies()[0].x.z() - 0.3 > -0.25 && t < 5.0) {
        t += 0.05;
        ASSERT_TRUE(pushed.advanceTo(t));
        ASSERT_TRUE(still.advanceTo(t));
    }
    const auto& b = pushed.world().bodies()[0];
    std::printf("sphere from (%.2f, %.2f, %.2f) to (%.2f, %.2f, %.2f) at t = %.2f s\n", start.x(),
                start.y(), start.z(), b.x.x(), b.x.y(), b.x.z(), t);
    EXPECT_LT(b.x.z(), start.z() - 1.0); // it moved forward by more than a metre
    // Curtain particles in front of the sphere (within 0.3 m of its axis) are pushed along
    // −z compared with the same curtain without the sphere.
    const auto& xp = pushed.world().state().x;
    const auto& xs = still.world().state().x;
    double sum = 0.0, deepest = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < xp.size(); ++i) {
        const double dx = xs[i].x() - b.x.x(), dy = xs[i].y() - b.x.y();
        if (dx * dx + dy * dy > 0.3 * 0.3)
            continue;
        const double dz = xs[i].z() - xp[i].z();
        sum += dz;
        deepest = std::max(deepest, dz);
        ++n;
    }
    ASSERT_GT(n, 3);
    std::printf("dent: %d particles, mean %.3f m, deepest %.3f m along the push\n", n, sum / n,
                deepest);
    EXPECT_GT(sum / n, 0.15);
    EXPECT_GT(deepest, 0.25);
    // and nothing is inside the sphere
    EXPECT_LT(pushed.world().maxPenetration(), 0.01);
}

// Issue 13: at its defaults (the full-size curtain, its own solver) the steered sphere pushed
// into the curtain stretches it by at most 10 % (5.2 % under XPBD). Under implicit Euler at
// 1/60 s, the default before, the same run peaked at 56 %, and RK4 runs four times slower.
TEST(CurtainScene, TheSphereHittingTheCurtainStretchesItLessThanTenPercent) {
    SceneRun h(QStringLiteral("curtain"));
    ASSERT_TRUE(h.advanceTo(1.0));
    h.action(QStringLiteral("forward"), true);
    ASSERT_TRUE(h.advanceTo(3.0));
    h.action(QStringLiteral("forward"), false);
    h.action(QStringLiteral("up"), true);
    ASSERT_TRUE(h.advanceTo(5.0));
    h.action(QStringLiteral("up"), false);
    ASSERT_TRUE(h.advanceTo(8.0));
    const telar::RunSummary r = h.runner().summary();
    std::printf("curtain (%s): peak strain %.3f, penetration %.4f m\n",
                h.simulation().integrator.toUtf8().constData(), r.peakStrain, r.maxPenetration);
    EXPECT_TRUE(r.healthy);
    EXPECT_LE(r.peakStrain, 0.10);
    EXPECT_LT(r.maxPenetration, 0.01);
}

TEST(CurtainScene, UpLiftsTheSphereAndItFallsBackToTheFloor) {
    SceneRun h(QStringLiteral("curtain"), smallCurtain());
    ASSERT_TRUE(h.advanceTo(0.5));
    const double y0 = h.world().bodies()[0].x.y();
    h.action(QStringLiteral("up"), true);
    ASSERT_TRUE(h.advanceTo(1.5));
    const double y1 = h.world().bodies()[0].x.y();
    h.action(QStringLiteral("up"), false);
    ASSERT_TRUE(h.advanceTo(4.0));
    const double y2 = h.world().bodies()[0].x.y();
    std::printf("sphere y: %.3f → %.3f (1 s of lift) → %.3f (2.5 s later)\n", y0, y1, y2);
    EXPECT_GT(y1, y0 + 0.4);
    EXPECT_NEAR(y2, 0.3, 0.01);
}

TEST(CurtainScene, BackAndSidewaysMoveTheSphere) {
    SceneRun h(QStringLiteral("curtain"), smallCurtain());
    const Vec3 x0 = h.world().bodies()[0].x;
    h.action(QStringLiteral("back"), true);
    h.action(QStringLiteral("right"), true);
    ASSERT_TRUE(h.advanceTo(1.0));
    const Vec3 x1 = h.world().bodies()[0].x;
    EXPECT_GT(x1.z() - x0.z(), 0.3);
    EXPECT_GT(x1.x() - x0.x(), 0.3);
    h.action(QStringLiteral("reset-sphere"), true);
    ASSERT_TRUE(h.step());
    EXPECT_LT((h.world().bodies()[0].x - x0).norm(), 0.01);
}

TEST(CurtainScene, LooksLikeACurtainOnARail) {
    SceneRun h(QStringLiteral("curtain"));
    const auto& look = h.look();
    ASSERT_EQ(look.cloths.size(), 1u);
    EXPECT_TRUE(QFile::exists(look.cloths[0].texture)) << look.cloths[0].texture.toStdString();
    ASSERT_EQ(look.bodies.size(), 1u);
    bool rail = false, floor = false;
    for (const telar::Prop& p : look.props) {
        rail |= p.kind == telar::Prop::Kind::Cylinder && std::abs(p.a.y() - 2.3) < 1e-9 &&
                std::abs(p.b.x() - p.a.x()) > 2.4;
        floor |= p.kind == telar::Prop::Kind::Plane && p.a.y() == 0.0;
    }
    EXPECT_TRUE(rail);
    EXPECT_TRUE(floor);
    // Nine hooks on the rail, the rest of the top row hangs free.
    const auto& c = h.world().cloths()[0];
    int pins = 0;
    for (int i = 0; i < c.width; ++i)
        pins += h.world().state().invMass[c.global(i, 0)] == 0.0 ? 1 : 0;
    EXPECT_EQ(pins, 9);
    // The camera looks at the curtain from the sphere's side.
    EXPECT_GT(look.camera.position.z(), 1.0);
}

TEST(CurtainScene, GridResolutionDoesNotChangeTheCurtainsSize) {
    SceneRun coarse(QStringLiteral("curtain"),
                    {{QStringLiteral("columns"), 12}, {QStringLiteral("rows"), 7}});
    const auto& w = coarse.world();
    const auto& c = w.cloths()[0];
    const Vec3 a = w.state().x[c.global(0, 0)];
    const Vec3 b = w.state().x[c.global(c.width - 1, c.height - 1)];
    EXPECT_NEAR(b.x() - a.x(), 2.4, 1e-9);
    EXPECT_NEAR(a.y() - b.y(), 2.1, 1e-9);
    // Every spring rests at its length in the flat grid (non-square cells: 0.218 × 0.35 m).
    const auto& sp = w.springs();
    for (std::size_t s = 0; s < sp.size(); ++s)
        ASSERT_NEAR(sp.restLength(s), (w.state().x[sp.endB(s)] - w.state().x[sp.endA(s)]).norm(),
                    1e-12);
    ASSERT_TRUE(coarse.advanceTo(2.0));
    EXPECT_LT(coarse.world().maxStrain(), 0.1);
}
