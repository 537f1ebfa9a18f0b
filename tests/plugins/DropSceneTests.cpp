// The cloth dropped onto spheres (seed §5.2), headless.
#include "SceneHarness.h"

#include <QFile>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

using namespace telar;
using telar::test::SceneRun;

namespace {
physics::Vec3 centroid(const physics::World& w) {
    physics::Vec3 c = physics::Vec3::Zero();
    for (const auto& x : w.state().x)
        c += x;
    return c / static_cast<double>(w.state().size());
}
} // namespace

TEST(DropScene, StartsFlatAboveThreeFixedSpheres) {
    SceneRun r(QStringLiteral("drop"));
    ASSERT_EQ(r.world().cloths().size(), 1u);
    ASSERT_EQ(r.world().bodies().size(), 3u);
    ASSERT_EQ(r.look().bodies.size(), 3u);
    std::set<double> heights;
    for (const physics::Body& b : r.world().bodies()) {
        EXPECT_TRUE(b.fixed);
        heights.insert(b.x.y());
    }
    EXPECT_EQ(heights.size(), 3u) << "spheres at different heights";
    double lo = 1e9, hi = -1e9;
    for (const auto& x : r.world().state().x) {
        lo = std::min(lo, x.y());
        hi = std::max(hi, x.y());
    }
    EXPECT_NEAR(lo, 1.6, 1e-9);
    EXPECT_NEAR(hi, 1.6, 1e-9);
    EXPECT_TRUE(QFile::exists(r.look().cloths[0].texture));
}

TEST(DropScene, ClothFallsFreelyBeforeItMeetsTheSpheres) {
    SceneRun r(QStringLiteral("drop"));
    ASSERT_TRUE(r.advanceTo(0.2));
    const double fall = 1.6 - centroid(r.world()).y();
    std::printf("fell %.4f m in 0.2 s (free fall %.4f m)\n", fall, 0.5 * 9.81 * 0.04);
    // Only gravity pulls (seed §5.2); the still air holds the flat cloth back a little.
    EXPECT_LT(fall, 0.5 * 9.81 * 0.04 + 1e-6);
    EXPECT_GT(fall, 0.9 * 0.5 * 9.81 * 0.04);
}

TEST(DropScene, ClothRestsOnTheSpheresWithoutPenetratingThem) {
    SceneRun r(QStringLiteral("drop"));
    const auto& bodies = r.world().bodies();
    double worst = 0.0, lowest = 1e9;
    for (double t = 0.05; t <= 6.0; t += 0.05) {
        ASSERT_TRUE(r.advanceTo(t)) << r.issue()->message();
        worst = std::max(worst, r.world().maxPenetration());
        for (const auto& x : r.world().state().x)
            lowest = std::min(lowest, x.y());
    }
    const auto& xs = r.world().state().x;
    double ke = r.world().kineticEnergy();
    std::printf("after 6 s: deepest penetration %.2e m, lowest point %.4f m, kinetic energy "
                "%.2e J\n",
                worst, lowest, ke);
    EXPECT_LT(worst, 1e-3) << "no particle more than 1 mm inside a sphere or the floor";
    EXPECT_GT(lowest, -1e-3);
    EXPECT_LT(ke, 0.01) << "the cloth has come to rest";
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        int touching = 0;
        double topmost = -1e9;
        for (const auto& x : xs) {
            // the cloth keeps clothMargin from the sphere (its drawn thickness)
            const double gap =
                (x - bodies[k].x).norm() - (bodies[k].radius + bodies[k].clothMargin);
            if (gap < 5e-3) {
                ++touching;
                topmost = std::max(topmost, x.y());
            }
        }
        std::printf("sphere %zu: %d particles resting on it, highest at %.3f (top %.3f)\n", k + 1,
                    touching, topmost, bodies[k].x.y() + bodies[k].radius);
        EXPECT_GT(touching, 3) << "the cloth drapes over sphere " << k + 1;
    }
    // Draped: the part of the cloth over the highest sphere stays up there.
    EXPECT_GT(centroid(r.world()).y(), 0.2);
}

TEST(DropScene, ResetDropPutsTheClothBackUp) {
    SceneRun r(QStringLiteral("drop"));
    ASSERT_TRUE(r.advanceTo(1.0));
    EXPECT_LT(centroid(r.world()).y(), 1.5);
    r.action(QStringLiteral("reset-drop"), true);
    ASSERT_TRUE(r.step());
    EXPECT_NEAR(centroid(r.world()).y(), 1.6, 0.01);
}

TEST(DropScene, RejectsASphereInsideTheStartingCloth) {
    try {
        SceneRun r(QStringLiteral("drop"),
                   {{QStringLiteral("sphere1Center"), QVariantList{0.0, 1.5, 0.0}}});
        FAIL() << "loaded a cloth that starts inside a sphere";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("sphere1Center"), std::string::npos) << e.what();
    }
}

TEST(DropScene, HealthyForTenSecondsAtDefaults) {
    SceneRun r(QStringLiteral("drop"));
    const bool ok = r.advanceTo(10.0);
    ASSERT_TRUE(ok) << (r.issue() ? r.issue()->message() : std::string());
    EXPECT_LT(r.world().maxStrain(), 0.2);
}
