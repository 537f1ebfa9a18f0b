// The row of flags (seed §5.1.2), headless.
#include "SceneHarness.h"

#include <QFile>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

using namespace telar;
using telar::test::SceneRun;

TEST(FlagsScene, FiveFlagsOnFivePolesWithDistinctTextures) {
    SceneRun r(QStringLiteral("flags"));
    ASSERT_EQ(r.world().cloths().size(), 5u);
    ASSERT_EQ(r.look().cloths.size(), 5u);
    std::set<QString> textures;
    for (const ClothLook& cl : r.look().cloths) {
        EXPECT_TRUE(QFile::exists(cl.texture)) << cl.texture.toStdString();
        textures.insert(cl.texture);
    }
    EXPECT_EQ(textures.size(), 5u);
    int poles = 0;
    for (const Prop& p : r.look().props)
        poles += p.kind == Prop::Kind::Cylinder;
    EXPECT_EQ(poles, 5);
    // Same physics for all: identical grids, 2.2 m apart along the wind.
    for (int k = 1; k < 5; ++k) {
        EXPECT_EQ(r.cloth(k).count(), r.cloth(0).count());
        EXPECT_NEAR(r.at(k, 0, 0).x() - r.at(k - 1, 0, 0).x(), 2.2, 1e-9);
    }
    const auto actions = test::plugins().scene("flags")->actions();
    ASSERT_EQ(actions.size(), 1);
    EXPECT_EQ(actions[0].id, QStringLiteral("toggle-wind"));
    EXPECT_EQ(actions[0].defaultKey, QStringLiteral("W"));
    EXPECT_EQ(actions[0].kind, SceneAction::Kind::Toggle);
}

TEST(FlagsScene, EveryFlagHasItsOwnWindHistory) {
    SceneRun r(QStringLiteral("flags"), {{QStringLiteral("windAtStart"), true}});
    auto* wind = r.findForce<physics::WindForce>();
    ASSERT_NE(wind, nullptr);
    // Gust schedules: over a minute, any two flags are in different states (one in a lull,
    // the other not) a good part of the time.
    for (int a = 0; a < 5; ++a)
        for (int b = a + 1; b < 5; ++b) {
            int differ = 0, n = 0;
            for (double t = 0.0; t < 60.0; t += 0.05, ++n)
                differ += std::abs(wind->gustFactor(a, t) - wind->gustFactor(b, t)) > 0.2;
            EXPECT_GT(differ, n / 20) << "flags " << a + 1 << " and " << b + 1;
        }
    // And so the flags move differently: the height of their free edges over 4..12 s.
    std::vector<std::vector<double>> y(5);
    for (double t = 4.0; t <= 12.0; t += 0.1) {
        ASSERT_TRUE(r.advanceTo(t));
        for (int k = 0; k < 5; ++k)
            y[k].push_back(r.columnMean(k, r.cloth(k).width - 1).y());
    }
    for (int a = 0; a < 5; ++a)
        for (int b = a + 1; b < 5; ++b) {
            double sum = 0.0;
            for (std::size_t i = 0; i < y[a].size(); ++i)
                sum += (y[a][i] - y[b][i]) * (y[a][i] - y[b][i]);
            const double rms = std::sqrt(sum / y[a].size());
            std::printf("flags %d,%d: free-edge height rms difference %.3f m\n", a + 1, b + 1, rms);
            EXPECT_GT(rms, 0.03) << "flags " << a + 1 << " and " << b + 1;
        }
}

namespace {
/// How far downwind of its pole flag c's free edge is, averaged over [t0, t1].
double downwind(SceneRun& r, int c, double t0, double t1) {
    r.advanceTo(t0);
    double sum = 0.0;
    int n = 0;
    for (; r.time() < t1 - 1e-9; ++n) {
        r.step();
        sum += r.columnMean(c, r.cloth(c).width - 1).x() - r.at(c, 0, 0).x();
    }
    return sum / n;
}
} // namespace

TEST(FlagsScene, ToggleWindSwitchesTheWindOffAndOn) {
    SceneRun r(QStringLiteral("flags"),
               {{QStringLiteral("flagCount"), 2}, {QStringLiteral("windAtStart"), true}});
    const double flying = downwind(r, 0, 5.0, 7.0);
    r.action(QStringLiteral("toggle-wind"), false);
    const double calm = downwind(r, 0, 9.0, 10.0);
    r.action(QStringLiteral("toggle-wind"), true);
    const double again = downwind(r, 0, 14.0, 15.0); // after the 3 s ramp from calm
    ASSERT_TRUE(r.issue() == std::nullopt);
    std::printf("free edge downwind of the pole: flying %.3f, calm %.3f, again %.3f m\n", flying,
                calm, again);
    EXPECT_GT(flying, 1.0);
    EXPECT_LT(calm, 0.6);
    EXPECT_GT(again, 0.9);
}

TEST(FlagsScene, StartsCalmAndTheToggleStateIsTheWinds) {
    // The study starts the flags calm; a key calls the wind (seed §5.1.2).
    SceneRun calm(QStringLiteral("flags"), {{QStringLiteral("flagCount"), 1}});
    ASSERT_TRUE(calm.step());
    EXPECT_FALSE(calm.findForce<physics::WindForce>()->isActive());
    EXPECT_FALSE(calm.runner().actionState(QStringLiteral("toggle-wind")));
    calm.action(QStringLiteral("toggle-wind"), true);
    ASSERT_TRUE(calm.step());
    EXPECT_TRUE(calm.findForce<physics::WindForce>()->isActive());
    EXPECT_TRUE(calm.runner().actionState(QStringLiteral("toggle-wind")));
    // With the wind at start, the toggle's state says so before any press: the first flip
    // (telar-cli --action T:toggle-wind, the first W) switches it off.
    SceneRun windy(QStringLiteral("flags"),
                   {{QStringLiteral("flagCount"), 1}, {QStringLiteral("windAtStart"), true}});
    EXPECT_TRUE(windy.runner().actionState(QStringLiteral("toggle-wind")));
    ASSERT_TRUE(
        windy.runner().scheduleAction(0.05, QStringLiteral("toggle-wind"),
                                      !windy.runner().actionState(QStringLiteral("toggle-wind"))));
    ASSERT_TRUE(windy.advanceTo(0.1));
    EXPECT_FALSE(windy.findForce<physics::WindForce>()->isActive());
}

TEST(FlagsScene, WindAtStartOffKeepsTheFlagsHanging) {
    SceneRun r(QStringLiteral("flags"),
               {{QStringLiteral("windAtStart"), false}, {QStringLiteral("flagCount"), 1}});
    ASSERT_TRUE(r.advanceTo(5.0));
    EXPECT_LT(r.columnMean(0, r.cloth(0).width - 1).x(), 0.6);
}

TEST(FlagsScene, SwitchingTheWindOnRampsItUpFromCalm) {
    SceneRun r(QStringLiteral("flags"),
               {{QStringLiteral("windAtStart"), false}, {QStringLiteral("flagCount"), 1}});
    ASSERT_TRUE(r.advanceTo(4.0));
    r.action(QStringLiteral("toggle-wind"), true);
    ASSERT_TRUE(r.step());
    const auto* wind = r.findForce<physics::WindForce>();
    ASSERT_TRUE(wind->isActive());
    const double full = wind->params().velocity.norm();
    const double ramp = wind->params().rampTime;
    EXPECT_LT(wind->windAt(0, 4.0 + 0.1 * ramp).norm(), 0.2 * full) << "still nearly calm";
    EXPECT_GT(wind->windAt(0, 4.0 + 0.6 * ramp).norm(), 0.4 * full) << "growing";
    const double flying = downwind(r, 0, 4.0 + ramp + 2.0, 4.0 + ramp + 3.0);
    EXPECT_GT(flying, 0.9) << "and flying once ramped up";
}

TEST(FlagsScene, HealthyForTenSecondsAtDefaults) {
    SceneRun r(QStringLiteral("flags"));
    const bool ok = r.advanceTo(10.0);
    ASSERT_TRUE(ok) << (r.issue() ? r.issue()->message() : std::string());
    EXPECT_LT(r.world().maxStrain(), 0.2);
}
