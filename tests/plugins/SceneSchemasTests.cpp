// What every scene of plugins-a promises besides its physics: a complete, documented
// schema whose defaults build, a look matching the world, sane default settings.
#include "SceneHarness.h"

#include <gtest/gtest.h>

using namespace telar;

namespace {
const char* const kScenes[] = {"flag", "flags", "drop"};
}

TEST(SceneSchemas, DefaultsValidateAndEveryParameterIsLabelledAndGrouped) {
    for (const char* id : kScenes) {
        const ScenePlugin* p = test::plugins().scene(QLatin1String(id));
        ASSERT_NE(p, nullptr) << id;
        const ParamSchema s = p->schema();
        EXPECT_TRUE(s.validateAll(s.defaults()).ok()) << id;
        for (const ParamSpec& spec : s.specs()) {
            EXPECT_FALSE(spec.label.isEmpty()) << id << "." << spec.key.toStdString();
            EXPECT_FALSE(spec.group.isEmpty()) << id << "." << spec.key.toStdString();
            if (spec.type == ParamType::Int && spec.key == QLatin1String("columns")) {
                EXPECT_EQ(spec.maximum, 256.0) << id;
            }
        }
        for (const char* key :
             {"columns", "totalMass", "structuralStiffness", "bendDamping", "shearStiffness"})
            EXPECT_NE(s.find(QLatin1String(key)), nullptr) << id << " has " << key;
        const PluginInfo* info = test::plugins().info(QStringLiteral("scene"), QLatin1String(id));
        ASSERT_NE(info, nullptr);
        EXPECT_FALSE(info->name.isEmpty());
        EXPECT_FALSE(info->names.value(QStringLiteral("es")).isEmpty())
            << ": Spanish in the metadata";
    }
}

TEST(SceneSchemas, LookMatchesTheWorldAndTheCameraSeesTheCloth) {
    for (const char* id : kScenes) {
        test::SceneRun r{QString::fromLatin1(id)};
        EXPECT_EQ(r.look().cloths.size(), r.world().cloths().size()) << id;
        EXPECT_EQ(r.look().bodies.size(), r.world().bodies().size()) << id;
        // The camera looks towards the cloth: the centroid is within 25° of the view axis.
        physics::Vec3 c = physics::Vec3::Zero();
        for (const auto& x : r.world().state().x)
            c += x;
        c /= static_cast<double>(r.world().state().size());
        const physics::Vec3 view = (r.look().camera.target - r.look().camera.position).normalized();
        const physics::Vec3 toCloth = (c - r.look().camera.position).normalized();
        EXPECT_GT(view.dot(toCloth), std::cos(25.0 * 3.14159265 / 180.0)) << id;
        EXPECT_GT(r.look().camera.position.y(), 0.0) << id << ": camera above the ground";
    }
}

TEST(SceneSchemas, DefaultSimulationIsXpbdWithSmallSubsteps) {
    // XPBD is the fastest solver that keeps these scenes' look (docs/solvers.md, "Default
    // solver per scene"); its stiffness comes from small substeps: 1/480 s for the flags,
    // 1/1920 s for the drop, whose cloth slides off the spheres at 1/960 s.
    const double maxSubstep[] = {1.0 / 480.0, 1.0 / 480.0, 1.0 / 1920.0};
    for (int i = 0; i < 3; ++i) {
        const char* id = kScenes[i];
        const SimulationSettings s = test::plugins().scene(QLatin1String(id))->defaultSimulation();
        EXPECT_EQ(s.integrator, QStringLiteral("xpbd")) << id;
        EXPECT_TRUE(s.longRange) << id;
        EXPECT_LE(s.dt / s.substeps / s.solverSubsteps, maxSubstep[i] + 1e-12) << id;
        EXPECT_LE(s.dt, 1.0 / 60.0 + 1e-12) << id;
    }
}

TEST(SceneSchemas, NoSceneTurnsClothContactOnYet) {
    // Issue 15: the switches exist; which scenes start with them is decided once the
    // contact is fast enough for them.
    const QList<PluginInfo> scenes = test::plugins().scenes();
    EXPECT_GE(scenes.size(), 6);
    for (const PluginInfo& info : scenes) {
        const SimulationSettings s = test::plugins().scene(info.id)->defaultSimulation();
        EXPECT_FALSE(s.selfCollision) << info.id.toStdString();
        EXPECT_FALSE(s.clothCollision) << info.id.toStdString();
    }
}

TEST(SceneSchemas, ARebuildParameterRebuildsTheScene) {
    test::SceneRun r(QStringLiteral("flag"));
    ASSERT_TRUE(r.advanceTo(0.5));
    QString error;
    ASSERT_TRUE(r.runner().setValue(QStringLiteral("scene.columns"), 12).into(&error))
        << error.toStdString();
    EXPECT_EQ(r.cloth().width, 12);
    EXPECT_LT(r.time(), 1e-9) << "rebuilt from the start";
}
