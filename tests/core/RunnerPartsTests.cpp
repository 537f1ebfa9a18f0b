// The runner's parts, each alone: SceneAssembly builds a world from a description,
// EditPlan says what an edit changes and needs without touching a world, ActionSchedule hands
// out actions in time order, RunSummary measures a world.
#include "TestSupport.h"

#include "physics/ClothBuilder.h"
#include "runner/ActionSchedule.h"
#include "runner/EditPlan.h"
#include "runner/RunSummary.h"
#include "runner/SceneAssembly.h"

#include <gtest/gtest.h>

using namespace telar;
using telar::test::testRegistry;

using telar::test::str;

using telar::test::testClothDefaults;

// --- SceneAssembly ----------------------------------------------------------------------

TEST(SceneAssembly, BuildsTheSceneItsForcesAndItsSolver) {
    SceneDescription d = testClothDefaults();
    d.simulation.integrator = "xpbd";
    d.simulation.strainLimit = 0.2;
    d.simulation.unhealthyStrain = 4.0;
    const SceneAssembly a(testRegistry());
    Result<BuiltScene> b = a.build(d);
    ASSERT_TRUE(b) << str(b.error());
    const physics::World& w = *b->world;
    EXPECT_EQ(w.state().size(), 6u * 5u);
    ASSERT_EQ(w.forces().size(), 2u);              // the description's, in order: a scene adds none
    EXPECT_EQ(w.forces()[0]->kind(), "test-push"); // the plugin's own field, named by its id
    EXPECT_EQ(w.forces()[1]->kind(), "wind");      // the host's wind, asked for through the SDK
    EXPECT_EQ(b.value().world->integrator().id(), "xpbd");
    EXPECT_EQ(w.strainLimit(), 0.2);
    EXPECT_DOUBLE_EQ(b.value().world->healthLimits().maxStretchRatio, 5.0);
    EXPECT_NE(b->controller, nullptr);
}

TEST(SceneAssembly, NamesWhatItCouldNotBuild) {
    const SceneAssembly a(testRegistry());
    SceneDescription d = testClothDefaults();
    d.sceneId = "nope";
    Result<BuiltScene> b = a.build(d);
    ASSERT_FALSE(b);
    EXPECT_TRUE(b.error().startsWith("scene.id: unknown scene \"nope\" (available: test-cloth"))
        << str(b.error());
    d = testClothDefaults();
    d.forces[1].id = "gone";
    b = a.build(d);
    ASSERT_FALSE(b);
    EXPECT_TRUE(b.error().startsWith("force.1: unknown force \"gone\"")) << str(b.error());
}

TEST(SceneAssembly, ForceSlotsSkipDisabledForces) {
    SceneDescription d = testClothDefaults();
    const SceneAssembly a(testRegistry());
    Result<BuiltScene> b = a.build(d);
    ASSERT_TRUE(b);
    EXPECT_EQ(SceneAssembly::forceSlot(d, 0), 0);
    EXPECT_EQ(SceneAssembly::forceSlot(d, 1), 1);
    EXPECT_EQ(SceneAssembly::forceSlot(d, 2), -1);
    d.forces[0].enabled = false;
    EXPECT_EQ(SceneAssembly::forceSlot(d, 0), -1);
    EXPECT_EQ(SceneAssembly::forceSlot(d, 1), 0);
}

TEST(SceneAssembly, ReplacedForcesKeepTheControllersSwitch) {
    const SceneDescription d = testClothDefaults();
    const SceneAssembly a(testRegistry());
    Result<BuiltScene> b = a.build(d);
    ASSERT_TRUE(b);
    BuiltScene& s = b.value();
    s.world->forces()[1]->setActive(false); // as a controller cutting the wind would
    const physics::Force* before = s.world->forces()[1].get();
    SceneDescription nd = d;
    nd.forces[0].enabled = false;
    const Status st = a.replaceForces(s, d, nd);
    ASSERT_TRUE(st) << str(st.error());
    ASSERT_EQ(s.world->forces().size(), 1u) << "the disabled force left the world";
    EXPECT_NE(s.world->forces()[0].get(), before) << "a fresh force object";
    EXPECT_EQ(s.world->forces()[0]->kind(), "wind");
    EXPECT_FALSE(s.world->forces()[0]->isActive()) << "it is still cut";
}

// --- EditPlan -------------------------------------------------------------------------------

TEST(EditPlan, PlansWithoutTouchingAWorld) {
    const SceneDescription d = testClothDefaults();
    auto p = planEdit(testRegistry(), d, ParamPath::scene("width"), 9);
    ASSERT_TRUE(p) << str(p.error());
    EXPECT_EQ(p->effect, EditEffect::SceneRebuilt);
    EXPECT_EQ(p->next.values.value("width").toInt(), 9);
    EXPECT_EQ(d.values.value("width").toInt(), 6) << "the current description is left alone";

    p = planEdit(testRegistry(), d, ParamPath::scene("liveLift"), 0.5);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->effect, EditEffect::Live);
    EXPECT_EQ(p->liveSceneKey, "liveLift");

    p = planEdit(testRegistry(), d, ParamPath::simulation("integrator"), "verlet");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->effect, EditEffect::SolverRebuilt);
    EXPECT_EQ(p->next.simulation.integrator, "verlet");

    p = planEditText(testRegistry(), d, ParamPath::force(1, "enabled"), "off");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->effect, EditEffect::ForcesReplaced);
    EXPECT_FALSE(p->next.forces[1].enabled);

    p = planEditText(testRegistry(), d, ParamPath::simulation("seed"), "18014398509481984");
    ASSERT_FALSE(p) << "2^54 is beyond a JSON number's exact range";
    EXPECT_EQ(p.error(), "simulation.seed: 18014398509481984 is out of range (0 to "
                         "9007199254740992)");
}

TEST(EditPlan, ADescriptionChangeNeedsTheDearestOfItsEdits) {
    const SceneDescription d = testClothDefaults();
    SceneDescription n = d;
    EXPECT_EQ(planDescriptionChange(testRegistry(), d, n).effect(), EditEffect::Live);
    n.simulation.substeps = 3;
    EXPECT_EQ(planDescriptionChange(testRegistry(), d, n).effect(), EditEffect::Live);
    n.simulation.seed = 77;
    auto c = planDescriptionChange(testRegistry(), d, n);
    EXPECT_TRUE(c.forces);
    EXPECT_EQ(c.effect(), EditEffect::ForcesReplaced);
    n.simulation.longRange = false;
    c = planDescriptionChange(testRegistry(), d, n);
    EXPECT_TRUE(c.solver);
    EXPECT_EQ(c.effect(), EditEffect::SolverRebuilt);
    n.values["liveLift"] = 0.3;
    c = planDescriptionChange(testRegistry(), d, n);
    EXPECT_EQ(c.liveScene, QStringList{"liveLift"});
    EXPECT_FALSE(c.rebuild);
    n.values["height"] = 3;
    EXPECT_EQ(planDescriptionChange(testRegistry(), d, n).effect(), EditEffect::SceneRebuilt);
}

// --- ActionSchedule ---------------------------------------------------------------------------

TEST(ActionSchedule, HandsOutActionsInTimeOrderOnce) {
    ActionSchedule s;
    s.at(0.5, "b", true);
    s.at(0.1, "a", true);
    s.at(0.5, "c", false); // same time: after b
    s.now("key", true);
    auto fired = s.take(0.0, 1e-9);
    ASSERT_EQ(fired.size(), 1u) << "only the queued key at t = 0";
    EXPECT_EQ(fired[0].id, "key");
    EXPECT_TRUE(s.take(0.05, 1e-9).empty());
    fired = s.take(0.1 - 1e-12, 1e-9);
    ASSERT_EQ(fired.size(), 1u) << "due within the tolerance";
    EXPECT_EQ(fired[0].id, "a");
    fired = s.take(0.6, 1e-9);
    ASSERT_EQ(fired.size(), 2u);
    EXPECT_EQ(fired[0].id, "b");
    EXPECT_EQ(fired[1].id, "c");
    EXPECT_FALSE(fired[1].on);
    EXPECT_TRUE(s.take(1.0, 1e-9).empty()) << "each fires once";
    EXPECT_EQ(s.pending(), 0u);
    s.now("dropped", true);
    s.rearm();
    EXPECT_EQ(s.pending(), 3u) << "a rebuilt scene replays its schedule";
    EXPECT_EQ(s.take(0.0, 1e-9).size(), 0u) << "and drops the queue";
    s.clear();
    EXPECT_EQ(s.pending(), 0u);
}

// --- RunSummary -------------------------------------------------------------------------------

TEST(RunSummary, MeasuresTheWorld) {
    physics::World w;
    physics::ClothBuilder b;
    b.width = 3;
    b.height = 2;
    b.spacing = 0.5;
    b.origin = physics::Vec3(1.0, 2.0, 0.0);
    b.totalMass = 0.6;
    b.addTo(w);
    w.finalize();
    RunCounters c;
    c.steps = 7;
    c.wall = 0.25;
    c.maxStrain = 0.3;
    c.peakStrain = 0.4;
    const RunSummary r = summarize(w, c, std::nullopt, 0.2);
    EXPECT_EQ(r.particles, 6u);
    EXPECT_EQ(r.steps, 7u);
    EXPECT_EQ(r.wall, 0.25);
    EXPECT_DOUBLE_EQ(r.maxStrain, 0.3);
    EXPECT_DOUBLE_EQ(r.peakStrain, 0.4);
    EXPECT_TRUE(r.strainWarning) << "0.3 is above the 0.2 warning";
    ASSERT_EQ(r.cloths.size(), 1u);
    const physics::Vec3 size = r.cloths[0].boxMax - r.cloths[0].boxMin;
    EXPECT_NEAR(size.norm(), std::sqrt(1.0 + 0.25), 1e-12) << "a 1 m × 0.5 m grid";
    EXPECT_TRUE(r.healthy);

    std::vector<physics::Vec3> scratch;
    const FrameSnapshot s = takeSnapshot(w, c, std::nullopt, scratch);
    ASSERT_EQ(s.cloths.size(), 1u);
    EXPECT_EQ(s.cloths[0].positions.size(), 18u);
    EXPECT_EQ(s.step, 7u);
    for (std::size_t k = 0; k < 6; ++k) {
        const float* n = &s.cloths[0].normals[3 * k];
        EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5) << k;
    }
}
