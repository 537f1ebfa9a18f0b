// What the curtain, theatre and strips scenes promise besides their physics: complete,
// labelled schemas whose defaults build, a look parallel to the world, a camera that
// sees the cloth, actions with keys, and forces that exist.
#include "SceneHarness.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace telar;

namespace {
const char* const kScenes[] = {"curtain", "theatre", "strips"};
}

TEST(StageScenes, SchemasAreCompleteAndLabelled) {
    for (const char* id : kScenes) {
        const ScenePlugin* p = test::plugins().scene(QLatin1String(id));
        ASSERT_NE(p, nullptr) << id;
        const ParamSchema s = p->schema();
        EXPECT_TRUE(s.validateAll(s.defaults()).ok()) << id;
        for (const ParamSpec& spec : s.specs()) {
            EXPECT_FALSE(spec.label.isEmpty()) << id << "." << spec.key.toStdString();
            EXPECT_FALSE(spec.group.isEmpty()) << id << "." << spec.key.toStdString();
        }
        for (const char* key : {"columns", "rows", "width", "height", "totalMass",
                                "structuralStiffness", "structuralDamping", "bendStiffness",
                                "bendDamping", "shearStiffness", "shearDamping"})
            EXPECT_NE(s.find(QLatin1String(key)), nullptr) << id << " has " << key;
        EXPECT_EQ(s.find(QStringLiteral("columns"))->maximum, 256.0) << id;
        const PluginInfo* info = test::plugins().info(QStringLiteral("scene"), QLatin1String(id));
        ASSERT_NE(info, nullptr) << id;
        EXPECT_FALSE(info->name.isEmpty()) << id;
        EXPECT_FALSE(info->names.value(QStringLiteral("es")).isEmpty())
            << id << ": Spanish in the metadata";
        for (const SceneAction& a : p->actions()) {
            EXPECT_FALSE(a.label.isEmpty()) << id << " " << a.id.toStdString();
            EXPECT_FALSE(a.defaultKey.isEmpty()) << id << " " << a.id.toStdString();
        }
        for (const ForceRef& f : p->defaultForces())
            EXPECT_NE(test::plugins().force(f.id), nullptr) << id << " uses " << f.id.toStdString();
        // The fastest solver with the RK4 look (docs/solvers.md, "Default solver per scene"):
        // XPBD at 1/60 s for the curtain (stiff when the sphere hits, issue 13), implicit
        // Euler at 1/60 s for the strips; the theatre keeps RK4.
        const SimulationSettings sim = p->defaultSimulation();
        if (QLatin1String(id) == QLatin1String("theatre")) {
            EXPECT_EQ(sim.integrator, QStringLiteral("rk4")) << id;
            EXPECT_LE(sim.dt / sim.substeps, 1.0 / 600.0 + 1e-12) << id;
        } else if (QLatin1String(id) == QLatin1String("curtain")) {
            EXPECT_EQ(sim.integrator, QStringLiteral("xpbd")) << id;
            EXPECT_LE(sim.dt / sim.substeps, 1.0 / 60.0 + 1e-12) << id;
        } else {
            EXPECT_EQ(sim.integrator, QStringLiteral("implicit")) << id;
            EXPECT_LE(sim.dt / sim.substeps, 1.0 / 60.0 + 1e-12) << id;
        }
    }
}

TEST(StageScenes, LookMatchesTheWorldAndTheCameraSeesTheCloth) {
    for (const char* id : kScenes) {
        test::SceneRun r{QString::fromLatin1(id)};
        EXPECT_EQ(r.look().cloths.size(), r.world().cloths().size()) << id;
        EXPECT_EQ(r.look().bodies.size(), r.world().bodies().size()) << id;
        physics::Vec3 c = physics::Vec3::Zero();
        for (const auto& x : r.world().state().x)
            c += x;
        c /= static_cast<double>(r.world().state().size());
        const auto& cam = r.look().camera;
        const physics::Vec3 view = (cam.target - cam.position).normalized();
        const physics::Vec3 toCloth = (c - cam.position).normalized();
        const double angle = std::acos(view.dot(toCloth)) * 180.0 / 3.14159265358979;
        std::printf("%s: cloth centroid %.1f° off the view axis (fov %.0f°)\n", id, angle,
                    cam.fovDegrees);
        EXPECT_LT(angle, 0.5 * cam.fovDegrees) << id;
        EXPECT_GT(cam.position.y(), 0.0) << id;
        EXPECT_FALSE(r.look().props.empty()) << id;
    }
}
