// The flag scene (seed §5.1) as a viewer would see it, headless.
#include "SceneHarness.h"

#include <QFile>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace telar;
using telar::test::SceneRun;

namespace {
/// Free-edge (last column) mean position, averaged over [t0, t1] sampled every dt.
physics::Vec3 meanFreeEdge(SceneRun& r, double t0, double t1) {
    r.advanceTo(t0);
    physics::Vec3 sum = physics::Vec3::Zero();
    int n = 0;
    while (r.time() < t1 - 1e-9) {
        r.step();
        sum += r.columnMean(0, r.cloth().width - 1);
        ++n;
    }
    return sum / n;
}
} // namespace

TEST(FlagScene, DescribesPoleGroundActionsAndTexture) {
    const ScenePlugin* p = test::plugins().scene(QStringLiteral("flag"));
    ASSERT_NE(p, nullptr);
    SceneRun r(QStringLiteral("flag"));
    ASSERT_EQ(r.world().cloths().size(), 1u);
    const physics::Cloth& c = r.cloth();
    EXPECT_EQ(c.width, 20);
    EXPECT_EQ(c.height, 14); // 1 m / (1.5 m / 19) ≈ 12.7 cells → 13
    int pinned = 0;
    for (physics::Index k = 0; k < c.count(); ++k)
        pinned += r.world().state().isPinned(c.first + k);
    EXPECT_EQ(pinned, 4); // four points along the pole edge (seed §5.1)
    for (int j = 0; j < c.height; ++j) {
        const physics::Vec3 p0 = r.at(0, 0, j);
        EXPECT_NEAR(std::hypot(p0.x(), p0.z()), 0.035, 1e-9) << "hoist edge on the pole surface";
    }

    bool pole = false, ground = false;
    for (const Prop& prop : r.look().props) {
        if (prop.kind == Prop::Kind::Cylinder && prop.b.y() - prop.a.y() > 2.5)
            pole = true;
        if (prop.kind == Prop::Kind::Plane && prop.a.y() == 0.0)
            ground = true;
    }
    EXPECT_TRUE(pole);
    EXPECT_TRUE(ground);
    ASSERT_EQ(r.look().cloths.size(), 1u);
    EXPECT_TRUE(QFile::exists(r.look().cloths[0].texture))
        << r.look().cloths[0].texture.toStdString();

    const auto actions = p->actions();
    ASSERT_EQ(actions.size(), 1);
    EXPECT_EQ(actions[0].id, QStringLiteral("cut-wind"));
    EXPECT_EQ(actions[0].defaultKey, QStringLiteral("Space"));
    EXPECT_EQ(actions[0].kind, SceneAction::Kind::Hold);
    QStringList forces;
    for (const ForceRef& f : p->defaultForces())
        forces << f.id;
    EXPECT_EQ(forces, (QStringList{"gravity", "drag", "wind"}));
}

TEST(FlagScene, FreeEdgeFliesDownwindOnceTheWindIsUp) {
    SceneRun r(QStringLiteral("flag"));
    const double length = 1.5, top = r.at(0, 0, 0).y();
    std::printf("t     free-edge x     y      z   gust\n");
    auto* wind = r.findForce<physics::WindForce>();
    for (double t = 0.5; t <= 12.0; t += 0.5) {
        r.advanceTo(t);
        const physics::Vec3 e = r.columnMean(0, r.cloth().width - 1);
        std::printf("%4.1f  %6.3f %6.3f %6.3f  %.2f\n", t, e.x(), e.y(), e.z(),
                    wind->gustFactor(0, t));
    }
    const physics::Vec3 e = meanFreeEdge(r, 12.0, 16.0);
    std::printf("mean 12-16 s: x %.3f y %.3f (top %.3f)\n", e.x(), e.y(), top);
    EXPECT_GT(e.x(), 0.75 * length) << "the free edge lies downwind of the pole";
    EXPECT_GT(e.y(), top - 1.0) << "and flies rather than hangs";
}

TEST(FlagScene, FreeEdgeDropsWhileTheWindIsCut) {
    SceneRun r(QStringLiteral("flag"));
    const physics::Vec3 flying = meanFreeEdge(r, 6.0, 7.0);
    r.action(QStringLiteral("cut-wind"), true);
    r.advanceTo(9.0);
    const physics::Vec3 cut = meanFreeEdge(r, 9.0, 9.5);
    r.action(QStringLiteral("cut-wind"), false);
    const physics::Vec3 back = meanFreeEdge(r, 11.0, 12.0);
    std::printf("flying x %.3f y %.3f | cut x %.3f y %.3f | back x %.3f y %.3f\n", flying.x(),
                flying.y(), cut.x(), cut.y(), back.x(), back.y());
    EXPECT_LT(cut.y(), flying.y() - 0.3) << "the flag drops without wind";
    EXPECT_LT(cut.x(), flying.x() - 0.3) << "and falls back towards the pole";
    EXPECT_GT(back.x(), flying.x() - 0.2) << "releasing brings the wind back";
}

TEST(FlagScene, HealthyForTenSecondsAtDefaults) {
    SceneRun r(QStringLiteral("flag"));
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = r.advanceTo(10.0);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("flag: %llu physics steps in %.2f s wall = %.0f steps/s, max strain %.4f\n",
                static_cast<unsigned long long>(r.physicsSteps()), wall, r.physicsSteps() / wall,
                r.world().maxStrain());
    ASSERT_TRUE(ok) << (r.issue() ? r.issue()->message() : std::string());
    EXPECT_LT(r.world().maxStrain(), 0.2);
}

TEST(FlagScene, CutWindSurvivesARebuiltWindForce) {
    SceneRun r(QStringLiteral("flag"));
    ASSERT_TRUE(r.advanceTo(5.0));
    r.action(QStringLiteral("cut-wind"), true);
    ASSERT_TRUE(r.step());
    QString error;
    // A live edit replaces the wind force with a fresh one (active by default)...
    ASSERT_TRUE(r.runner()
                    .setValue(QStringLiteral("force.2.velocity"), QVariantList{9.0, 0.0, 0.0})
                    .into(&error))
        << error.toStdString();
    ASSERT_TRUE(r.step());
    auto* wind = r.findForce<physics::WindForce>();
    ASSERT_NE(wind, nullptr);
    EXPECT_DOUBLE_EQ(wind->params().velocity.x(), 9.0);
    EXPECT_FALSE(wind->isActive()) << "...and the controller switches it off again";
    EXPECT_GT(r.time(), 5.0) << "live: no rebuild";
    r.action(QStringLiteral("cut-wind"), false);
    ASSERT_TRUE(r.step());
    EXPECT_TRUE(r.findForce<physics::WindForce>()->isActive());
}

TEST(FlagScene, SpringsAndMassAreLive) {
    SceneRun r(QStringLiteral("flag"));
    ASSERT_TRUE(r.advanceTo(1.0));
    QString error;
    ASSERT_TRUE(
        r.runner().setValue(QStringLiteral("scene.structuralStiffness"), 800.0).into(&error))
        << error.toStdString();
    ASSERT_TRUE(r.runner().setValue(QStringLiteral("scene.totalMass"), 0.4).into(&error))
        << error.toStdString();
    EXPECT_GE(r.time(), 1.0) << "applied without a rebuild";
    const auto& springs = r.world().springs();
    for (std::size_t s = 0; s < springs.size(); ++s)
        if (springs.kind(s) == physics::SpringKind::Structural) {
            ASSERT_DOUBLE_EQ(springs.stiffness(s), 800.0);
        }
    const physics::Index free = r.cloth().global(10, 5);
    EXPECT_DOUBLE_EQ(r.world().state().invMass[free], r.cloth().count() / 0.4);
    EXPECT_TRUE(r.world().state().isPinned(r.cloth().global(0, 0))) << "pins stay pinned";
    ASSERT_TRUE(r.advanceTo(2.0));
}

TEST(FlagScene, SameSeedSameFlightOtherSeedOtherGusts) {
    auto run = [](quint64 seed) {
        SimulationSettings sim = test::plugins().scene("flag")->defaultSimulation();
        sim.seed = seed;
        SceneRun r(QStringLiteral("flag"), {}, sim);
        r.advanceTo(2.0);
        return r.world().state().x;
    };
    const auto a = run(1), b = run(1), c = run(2);
    ASSERT_EQ(a.size(), b.size());
    double diffAB = 0.0, diffAC = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        diffAB = std::max(diffAB, (a[i] - b[i]).norm());
        diffAC = std::max(diffAC, (a[i] - c[i]).norm());
    }
    EXPECT_EQ(diffAB, 0.0) << "bit for bit";
    EXPECT_GT(diffAC, 1e-3) << "the seed drives the gusts and turbulence";
}
