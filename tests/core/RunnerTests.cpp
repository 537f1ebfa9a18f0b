// The runner: builds worlds through the test plugins, fires actions at their times,
// validates edits with clear messages, applies live edits in place and rebuilds otherwise,
// and stops with the time when the simulation becomes unhealthy.
#include "TestSupport.h"

#include "physics/StandardForces.h"
#include "runner/RunScene.h"
#include "runner/Runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace telar;
using telar::test::str;
using telar::test::testRegistry;

namespace {

SceneDescription defaults() {
    SceneDescription d;
    QString e;
    const Result<SceneDescription> made = makeDefaultDescription(testRegistry(), "test-cloth");
    if (made)
        d = *made;
    EXPECT_TRUE(made.into(&e)) << e.toStdString();
    return d;
}

struct Loaded {
    Runner runner{testRegistry()};
    explicit Loaded(const SceneDescription& d = defaults()) {
        QString e;
        EXPECT_TRUE(runner.load(d).into(&e)) << e.toStdString();
    }
};

QVariantList events(Runner& r) {
    return r.controller()->saveState().value("events").toList();
}

} // namespace

TEST(Runner, LoadBuildsSceneForcesAndIntegrator) {
    Loaded l;
    Runner& r = l.runner;
    EXPECT_EQ(r.world().cloths().size(), 1u);
    EXPECT_EQ(r.world().state().size(), 6u * 5u);
    ASSERT_EQ(r.world().forces().size(), 2u);
    EXPECT_EQ(r.world().forces()[0]->kind(), "test-push"); // the test plugin's own field
    EXPECT_EQ(r.world().forces()[1]->kind(), "wind");
    EXPECT_EQ(r.world().integrator().id(), "rk4");
    EXPECT_EQ(r.actions().size(), 3);
    EXPECT_EQ(r.look().cloths.size(), 1u);
    EXPECT_EQ(r.time(), 0.0);
    EXPECT_TRUE(r.healthy());
}

TEST(Runner, LoadFailureKeepsTheOldScene) {
    Loaded l;
    SceneDescription bad = defaults();
    bad.values["width"] = 1000;
    QString e;
    EXPECT_FALSE(l.runner.load(bad).into(&e));
    EXPECT_TRUE(e.contains("scene.values.width")) << str(e);
    bad = defaults();
    bad.values["label"] = "throw"; // the plugin's build() throws
    EXPECT_FALSE(l.runner.load(bad).into(&e));
    EXPECT_TRUE(e.contains("cannot be built")) << str(e);
    EXPECT_EQ(l.runner.world().state().size(), 30u);
    EXPECT_EQ(l.runner.description().values["label"].toString(), "cloth");
}

TEST(Runner, StepCallsUpdateAndDoesSubsteps) {
    Loaded l;
    Runner& r = l.runner;
    for (int k = 0; k < 10; ++k)
        ASSERT_FALSE(r.step());
    EXPECT_NEAR(r.time(), 10 * 0.005, 1e-12);
    EXPECT_EQ(r.steps(), 10u);
    const QVariantMap s = r.controller()->saveState();
    EXPECT_EQ(s["updates"].toLongLong(), 10);
    EXPECT_NEAR(s["lastT"].toDouble(), 9 * 0.005, 1e-12); // called at the start of each dt
}

TEST(Runner, ScheduledActionsFireAtTheirTimes) {
    Loaded l;
    Runner& r = l.runner;
    QString e;
    ASSERT_TRUE(r.scheduleAction(0.1, "toggle-pin", true).into(&e));
    ASSERT_TRUE(r.scheduleAction(0.05, "release", true).into(&e)); // out of order on purpose
    ASSERT_TRUE(r.scheduleAction(0.07, "hold-lift", true).into(&e));
    ASSERT_TRUE(r.scheduleAction(0.08, "hold-lift", false).into(&e));
    const double topY = r.world().state().x[0].y();
    r.advanceTo(0.04);
    EXPECT_TRUE(events(r).isEmpty());
    EXPECT_DOUBLE_EQ(r.world().state().x[0].y(), topY); // still pinned
    ASSERT_FALSE(r.advanceTo(0.2));
    const QVariantList ev = events(r);
    ASSERT_EQ(ev.size(), 4);
    const double times[] = {0.05, 0.07, 0.08, 0.1};
    const char* ids[] = {"release", "hold-lift", "hold-lift", "toggle-pin"};
    const bool ons[] = {true, true, false, true};
    for (int k = 0; k < 4; ++k) {
        const QVariantMap m = ev[k].toMap();
        EXPECT_NEAR(m["time"].toDouble(), times[k], 1e-9) << k;
        EXPECT_EQ(m["id"].toString(), ids[k]);
        EXPECT_EQ(m["on"].toBool(), ons[k]);
        EXPECT_NEAR(r.actionLog()[k].time, times[k], 1e-9);
        EXPECT_EQ(r.actionLog()[k].id, ids[k]);
    }
    EXPECT_TRUE(r.actionState("toggle-pin"));
    EXPECT_FALSE(r.actionState("hold-lift"));
    // Released at 0.05: the top row has fallen about g/2 (0.15 s)² ≈ 0.11 m since.
    EXPECT_LT(r.world().state().x[0].y(), topY - 0.05);
}

TEST(Runner, QueuedActionAppliesBeforeTheNextStep) {
    Loaded l;
    Runner& r = l.runner;
    r.advanceTo(0.02);
    QString e;
    ASSERT_TRUE(r.action("release", true).into(&e));
    EXPECT_TRUE(events(r).isEmpty());
    r.step();
    ASSERT_EQ(events(r).size(), 1);
    EXPECT_NEAR(events(r)[0].toMap()["time"].toDouble(), 0.02, 1e-9);
}

TEST(Runner, UnknownActionListsTheScenesActions) {
    Loaded l;
    QString e;
    EXPECT_FALSE(l.runner.action("jump", true).into(&e));
    EXPECT_EQ(e,
              "unknown action \"jump\" (scene \"test-cloth\" has: release, hold-lift, toggle-pin)");
    EXPECT_FALSE(l.runner.scheduleAction(1.0, "jump", true).into(&e));
    EXPECT_TRUE(e.contains("release, hold-lift, toggle-pin"));
    EXPECT_FALSE(l.runner.scheduleAction(-1.0, "release", true).into(&e));
    EXPECT_TRUE(e.contains(">= 0")) << str(e);
}

TEST(Runner, SetValueValidationMessages) {
    Loaded l;
    Runner& r = l.runner;
    QString e;
    EXPECT_FALSE(r.setValue("scene.width", 400).into(&e));
    EXPECT_EQ(e, "scene.width: 400 is above the maximum 64");
    EXPECT_FALSE(r.setValueText("scene.width", "abc").into(&e));
    EXPECT_EQ(e, "scene.width: \"abc\" is not a number");
    EXPECT_FALSE(r.setValueText("scene.nope", "1").into(&e));
    EXPECT_TRUE(e.startsWith("scene.nope: unknown parameter")) << str(e);
    EXPECT_TRUE(e.contains("width, height, size")) << str(e);
    EXPECT_FALSE(r.setValueText("scene.style", "fancy").into(&e));
    EXPECT_EQ(e, "scene.style: \"fancy\" is not one of plain, striped");
    EXPECT_FALSE(r.setValueText("force.0.acceleration", "1,2").into(&e));
    EXPECT_TRUE(e.startsWith("force.0.acceleration:")) << str(e);
    EXPECT_FALSE(r.setValueText("force.0.strength", "500").into(&e));
    EXPECT_EQ(e, "force.0.strength: 500 is above the maximum 100");
    EXPECT_FALSE(r.setValueText("force.0.bogus", "1").into(&e));
    EXPECT_TRUE(e.contains("enabled, acceleration, strength")) << str(e);
    EXPECT_FALSE(r.setValueText("force.7.strength", "1").into(&e));
    EXPECT_EQ(e, "force.7: no such force (the scene has 2: 0 test-push, 1 test-wind)");
    EXPECT_FALSE(r.setValueText("force.x", "1").into(&e));
    EXPECT_TRUE(e.contains("force.<index>.<key>")) << str(e);
    EXPECT_FALSE(r.setValueText("force.1.enabled", "maybe").into(&e));
    EXPECT_TRUE(e.contains("true or false")) << str(e);
    EXPECT_FALSE(r.setValueText("simulation.dt", "0").into(&e));
    EXPECT_EQ(e, "simulation.dt: 0 is out of range (seconds, 1e-06 to 0.1)");
    EXPECT_FALSE(r.setValueText("simulation.dt", "fast").into(&e));
    EXPECT_TRUE(e.contains("simulation.dt")) << str(e);
    EXPECT_FALSE(r.setValueText("simulation.substeps", "0").into(&e));
    EXPECT_EQ(e, "simulation.substeps: 0 is out of range (1 to 1000)");
    EXPECT_FALSE(r.setValueText("simulation.integrator", "magic").into(&e));
    EXPECT_TRUE(e.contains("euler, symplectic, verlet, rk4")) << str(e);
    EXPECT_FALSE(r.setValueText("simulation.seed", "-3").into(&e));
    EXPECT_TRUE(e.contains("simulation.seed")) << str(e);
    EXPECT_FALSE(r.setValueText("simulation.warp", "1").into(&e));
    EXPECT_TRUE(e.contains("integrator, dt, substeps, seed")) << str(e);
    EXPECT_FALSE(r.setValueText("camera.fov", "1").into(&e));
    EXPECT_TRUE(e.contains("scene.<key>")) << str(e);
    // Nothing changed.
    EXPECT_TRUE(r.description() == defaults());
}

TEST(Runner, LiveEditKeepsTimeRebuildResets) {
    Loaded l;
    Runner& r = l.runner;
    r.advanceTo(0.1);
    QString e;
    ASSERT_TRUE(r.setValueText("scene.liveLift", "2.5").into(&e)) << str(e);
    EXPECT_NEAR(r.time(), 0.1, 1e-9); // live: same world
    EXPECT_EQ(r.controller()->saveState()["liveLift"].toDouble(), 2.5);
    EXPECT_EQ(r.description().values["liveLift"].toDouble(), 2.5);

    ASSERT_TRUE(r.setValueText("scene.liveRefused", "1").into(&e)) << str(e);
    EXPECT_EQ(r.time(), 0.0); // the controller said no: rebuilt
    EXPECT_EQ(r.description().values["liveRefused"].toDouble(), 1.0);
    EXPECT_EQ(r.description().values["liveLift"].toDouble(), 2.5); // kept in the description

    r.advanceTo(0.05);
    ASSERT_TRUE(r.setValueText("scene.width", "8").into(&e)) << str(e);
    EXPECT_EQ(r.time(), 0.0);
    EXPECT_EQ(r.steps(), 0u);
    EXPECT_EQ(r.world().state().size(), 8u * 5u);
    EXPECT_EQ(r.world().forces().size(), 2u);
}

TEST(Runner, RebuildReplaysTheSchedule) {
    Loaded l;
    Runner& r = l.runner;
    QString e;
    ASSERT_TRUE(r.scheduleAction(0.02, "release", true).into(&e));
    r.advanceTo(0.05);
    EXPECT_EQ(events(r).size(), 1);
    ASSERT_TRUE(r.setValueText("scene.stiffness", "300").into(&e));
    r.advanceTo(0.05);
    EXPECT_EQ(events(r).size(), 1); // the new controller saw it again
    EXPECT_EQ(r.actionLog().size(), 1u);
}

TEST(Runner, ForceEditsReplaceTheForceInPlace) {
    SceneDescription d = defaults();
    d.forces << ForceInstance{"test-push", "", {}, true}; // index 2
    Loaded l(d);
    Runner& r = l.runner;
    auto& forces = r.world().forces();
    ASSERT_EQ(forces.size(), 3u);
    r.advanceTo(0.05);
    QString e;
    ASSERT_TRUE(r.setValueText("force.0.acceleration", "0,-1,0").into(&e)) << str(e);
    EXPECT_NEAR(r.time(), 0.05, 1e-9); // no rebuild
    ASSERT_EQ(forces.size(), 3u);
    EXPECT_EQ(forces[0]->kind(), "test-push"); // the test plugin's own field
    EXPECT_EQ(forces[1]->kind(), "wind");
    EXPECT_EQ(r.description().forces[0].values["acceleration"].toList()[1].toDouble(), -1.0);
    ASSERT_TRUE(r.setValueText("force.0.strength", "2").into(&e)) << str(e); // a "rebuild" key
    EXPECT_NEAR(r.time(), 0.05, 1e-9);

    // Disabling the wind removes it; the push after it moves up one slot.
    ASSERT_TRUE(r.setValueText("force.1.enabled", "false").into(&e)) << str(e);
    ASSERT_EQ(forces.size(), 2u);
    EXPECT_EQ(r.worldForceSlot(0), 0);
    EXPECT_EQ(r.worldForceSlot(1), -1);
    EXPECT_EQ(r.worldForceSlot(2), 1);
    EXPECT_EQ(forces[1]->kind(), "test-push"); // the test plugin's own field
    // Editing a disabled force only changes the description.
    ASSERT_TRUE(r.setValueText("force.1.velocity", "3,0,0").into(&e)) << str(e);
    ASSERT_EQ(forces.size(), 2u);
    ASSERT_TRUE(r.setValue("force.1.enabled", true).into(&e)) << str(e);
    ASSERT_EQ(forces.size(), 3u);
    ASSERT_EQ(forces[1]->kind(), "wind");
    auto* wind = dynamic_cast<physics::WindForce*>(forces[1].get());
    ASSERT_NE(wind, nullptr);
    EXPECT_EQ(wind->params().velocity, physics::Vec3(3, 0, 0));
    EXPECT_NEAR(r.time(), 0.05, 1e-9);
}

TEST(Runner, ForceKeepsTheOnOffStateAControllerGaveIt) {
    Loaded l;
    Runner& r = l.runner;
    r.world().forces()[1]->setActive(false); // as a "cut wind" action would
    QString e;
    ASSERT_TRUE(r.setValueText("force.1.velocity", "2,0,0").into(&e));
    EXPECT_FALSE(r.world().forces()[1]->isActive());
}

TEST(Runner, ForceSeedsMixTheIndexAndAreReproducible) {
    SceneDescription d = defaults();
    d.forces << ForceInstance{"test-wind", "", {}, true}; // index 2
    auto seeds = [](Runner& r) {
        auto* a = dynamic_cast<physics::WindForce*>(r.world().forces()[1].get());
        auto* b = dynamic_cast<physics::WindForce*>(r.world().forces()[2].get());
        EXPECT_TRUE(a && b);
        return std::make_pair(a ? a->params().seed : 0, b ? b->params().seed : 0);
    };
    Loaded l1(d), l2(d);
    const auto s1 = seeds(l1.runner), s2 = seeds(l2.runner);
    EXPECT_NE(s1.first, s1.second);
    EXPECT_EQ(s1, s2);
    QString e;
    ASSERT_TRUE(l1.runner.setValueText("simulation.seed", "8").into(&e)) << str(e);
    const auto s3 = seeds(l1.runner);
    EXPECT_NE(s3.first, s1.first);
    EXPECT_EQ(l1.runner.description().simulation.seed, 8u);
}

TEST(Runner, SimulationSettingsApplyWithoutRebuild) {
    Loaded l;
    Runner& r = l.runner;
    r.advanceTo(0.05);
    QString e;
    ASSERT_TRUE(r.setValueText("simulation.integrator", "verlet").into(&e)) << str(e);
    EXPECT_EQ(r.world().integrator().id(), "verlet");
    ASSERT_TRUE(r.setValueText("simulation.dt", "0.01").into(&e));
    ASSERT_TRUE(r.setValueText("simulation.substeps", "4").into(&e));
    const double t0 = r.time();
    r.step();
    EXPECT_NEAR(r.time() - t0, 0.01, 1e-12);
    EXPECT_EQ(r.description().simulation.substeps, 4);
}

TEST(Runner, UnhealthyStopsWithTheTime) {
    SceneDescription d = defaults();
    d.values["pinTop"] = false;
    d.forces[1].enabled = false;
    // A free cloth under a uniform 1.05e5 m/s² pull: v = a t exceeds the 1e4 m/s limit in
    // the step ending at t = 0.10 s (v = 10500 m/s); after 0.09 s it is 9450 m/s.
    d.forces[0].values["acceleration"] = QVariantList{0.0, -1.05e5, 0.0};
    d.simulation.dt = 0.01;
    d.simulation.substeps = 1;
    Loaded l(d);
    Runner& r = l.runner;
    const auto issue = r.advanceTo(1.0);
    ASSERT_TRUE(issue.has_value());
    EXPECT_EQ(issue->reason, physics::HealthIssue::Reason::TooFast);
    EXPECT_NEAR(issue->time, 0.10, 1e-9);
    EXPECT_NEAR(r.time(), 0.09, 1e-9); // the last healthy state
    EXPECT_FALSE(r.healthy());
    EXPECT_NEAR(std::abs(r.world().state().v[0].y()), 9450.0, 1e-6);
    // Further steps are refused.
    EXPECT_TRUE(r.step().has_value());
    EXPECT_NEAR(r.time(), 0.09, 1e-9);
    const FrameSnapshot s = r.snapshot();
    EXPECT_FALSE(s.healthy);
    EXPECT_TRUE(s.issue.contains("t = 0.1")) << str(s.issue);
    const RunSummary sum = r.summary();
    EXPECT_FALSE(sum.healthy);
    EXPECT_EQ(sum.steps, 9u);
    // A reset makes it healthy again.
    QString e;
    ASSERT_TRUE(r.reset().into(&e));
    EXPECT_TRUE(r.healthy());
    EXPECT_EQ(r.time(), 0.0);
}

TEST(Runner, SnapshotAndSummary) {
    Loaded l;
    Runner& r = l.runner;
    r.advanceTo(0.1);
    const FrameSnapshot s = r.snapshot();
    EXPECT_NEAR(s.time, 0.1, 1e-9);
    EXPECT_EQ(s.step, 20u);
    ASSERT_EQ(s.cloths.size(), 1u);
    ASSERT_EQ(s.cloths[0].positions.size(), 3u * 30u);
    ASSERT_EQ(s.cloths[0].normals.size(), 3u * 30u);
    for (std::size_t k = 0; k < 30; ++k) {
        EXPECT_FLOAT_EQ(s.cloths[0].positions[3 * k + 1],
                        static_cast<float>(r.world().state().x[k].y()));
        const float nx = s.cloths[0].normals[3 * k], ny = s.cloths[0].normals[3 * k + 1],
                    nz = s.cloths[0].normals[3 * k + 2];
        EXPECT_NEAR(std::sqrt(nx * nx + ny * ny + nz * nz), 1.0, 1e-5);
    }
    EXPECT_GT(s.kineticEnergy, 0.0);
    EXPECT_GT(s.maxStrain, 0.0);
    EXPECT_GT(s.stepsPerSecond, 0.0);
    EXPECT_TRUE(s.healthy);

    const RunSummary sum = r.summary();
    EXPECT_EQ(sum.particles, 30u);
    EXPECT_EQ(sum.steps, 20u);
    EXPECT_NEAR(sum.simulated, 0.1, 1e-9);
    EXPECT_GT(sum.wall, 0.0);
    EXPECT_DOUBLE_EQ(sum.highestY, 2.0); // the pinned top row
    EXPECT_LT(sum.lowestY, 2.0 - 4 * 0.2 + 1e-9);
    EXPECT_GE(sum.maxStrain, s.maxStrain);
    ASSERT_EQ(sum.cloths.size(), 1u);
    EXPECT_EQ(sum.cloths[0].name, "cloth");
    EXPECT_NEAR(sum.cloths[0].boxMax.y(), 2.0, 1e-12);
    EXPECT_NEAR(sum.cloths[0].boxMin.x(), 0.0, 0.05);
    EXPECT_LT(sum.cloths[0].centroid.y(), 2.0);
    EXPECT_TRUE(sum.bodies.empty());
}

TEST(Runner, ApplyDescriptionLiveWherePossible) {
    Loaded l;
    Runner& r = l.runner;
    r.advanceTo(0.05);
    SceneDescription d = r.description();
    d.values["liveLift"] = 1.5;
    d.forces[0].values["strength"] = 0.5;
    QString e;
    ASSERT_TRUE(r.apply(d).into(&e)) << str(e);
    EXPECT_NEAR(r.time(), 0.05, 1e-9);
    EXPECT_EQ(r.controller()->saveState()["liveLift"].toDouble(), 1.5);
    EXPECT_TRUE(r.description() == d);
    d.values["height"] = 3;
    ASSERT_TRUE(r.apply(d).into(&e));
    EXPECT_EQ(r.time(), 0.0);
    EXPECT_EQ(r.world().state().size(), 18u);
    d.forces.removeAt(1);
    ASSERT_TRUE(r.apply(d).into(&e));
    EXPECT_EQ(r.world().forces().size(), 1u);
}

TEST(Runner, RunSceneCallsPerStep) {
    Loaded l;
    int calls = 0;
    const auto issue = runScene(l.runner, 0.05, [&](const Runner&) { ++calls; });
    EXPECT_FALSE(issue);
    EXPECT_EQ(calls, 10);
    EXPECT_NEAR(l.runner.time(), 0.05, 1e-9);
}

TEST(Runner, NothingLoadedIsHarmless) {
    Runner r(testRegistry());
    EXPECT_FALSE(r.step());
    EXPECT_FALSE(runScene(r, 1.0));
    QString e;
    EXPECT_FALSE(r.setValueText("scene.width", "3").into(&e));
    EXPECT_FALSE(r.reset().into(&e));
    EXPECT_EQ(r.snapshot().cloths.size(), 0u);
    EXPECT_EQ(r.summary().particles, 0u);
}

namespace {
/// The largest strain of the test cloth (16 × 16, top row pinned, 1 s) under xpbd with
/// `solverSubsteps` substeps per physics step and no long-range attachments.
double xpbdMaxStrain(int solverSubsteps, bool multilevel = true) {
    SceneDescription d = defaults();
    d.values["width"] = 16;
    d.values["height"] = 16;
    d.simulation.integrator = QStringLiteral("xpbd");
    d.simulation.dt = 1.0 / 60.0;
    d.simulation.substeps = 1;
    d.simulation.solverSubsteps = solverSubsteps;
    d.simulation.longRange = false;
    d.simulation.multilevel = multilevel;
    Loaded l(d);
    l.runner.advanceTo(1.0);
    EXPECT_TRUE(l.runner.healthy());
    return l.runner.summary().maxStrain;
}
} // namespace

TEST(Runner, XpbdUsesTheScenesSolverSubsteps) {
    // XPBD's stiffness grows with the substep count (Macklin et al. 2019): one substep per
    // frame lets the hanging cloth stretch far more than sixteen (measured 0.025 against
    // 0.0005 with the multilevel stretch limits on).
    const double one = xpbdMaxStrain(1), sixteen = xpbdMaxStrain(16);
    std::cout << "xpbd max strain: 1 substep " << one << ", 16 substeps " << sixteen << "\n";
    EXPECT_GT(one, 10.0 * sixteen);
    EXPECT_GT(one, 0.01);
    EXPECT_LT(sixteen, 0.005);
}

TEST(Runner, XpbdUsesTheScenesMultilevelKnob) {
    // Without long-range attachments the coarse stretch limits serve the pinned cloth too:
    // switched off, one substep per frame leaves it stretched several times more.
    const double on = xpbdMaxStrain(1, true), off = xpbdMaxStrain(1, false);
    std::cout << "xpbd max strain, 1 substep: multilevel on " << on << ", off " << off << "\n";
    EXPECT_GT(off, 2.0 * on);
}

TEST(Runner, SolverKnobsApplyLiveAndOnLoad) {
    SceneDescription d = defaults();
    d.simulation.integrator = QStringLiteral("xpbd");
    d.simulation.strainLimit = 0.2;
    Loaded l(d);
    Runner& r = l.runner;
    EXPECT_EQ(r.world().integrator().id(), "xpbd");
    EXPECT_EQ(r.world().strainLimit(), 0.2);
    r.advanceTo(0.05);
    const auto* before = &r.world().integrator();
    QString e;
    ASSERT_TRUE(r.setValueText("simulation.solverSubsteps", "3").into(&e)) << str(e);
    EXPECT_NEAR(r.time(), 0.05, 1e-9); // live: same world, a new solver
    EXPECT_EQ(r.description().simulation.solverSubsteps, 3);
    EXPECT_NE(&r.world().integrator(), before);
    ASSERT_TRUE(r.setValueText("simulation.longRange", "false").into(&e)) << str(e);
    EXPECT_FALSE(r.description().simulation.longRange);
    ASSERT_TRUE(r.setValueText("simulation.solverIterations", "2").into(&e)) << str(e);
    EXPECT_EQ(r.description().simulation.solverIterations, 2);
    ASSERT_TRUE(r.setValueText("simulation.strainLimit", "0").into(&e)) << str(e);
    EXPECT_EQ(r.world().strainLimit(), 0.0);
    EXPECT_NEAR(r.time(), 0.05, 1e-9);
    EXPECT_FALSE(r.setValueText("simulation.solverSubsteps", "0").into(&e));
    EXPECT_EQ(e, "simulation.solverSubsteps: 0 is out of range (1 to 1000)");
    EXPECT_FALSE(r.setValueText("simulation.strainLimit", "2").into(&e));
    EXPECT_EQ(e, "simulation.strainLimit: 2 is out of range (0 = off, up to 1)");
    EXPECT_FALSE(r.setValueText("simulation.longRange", "perhaps").into(&e));
    EXPECT_EQ(e, "simulation.longRange: \"perhaps\" is not true or false");
    // applyDescription makes the solver again when a knob differs, without a rebuild.
    SceneDescription nd = r.description();
    nd.simulation.solverSubsteps = 5;
    nd.simulation.strainLimit = 0.3;
    ASSERT_TRUE(r.apply(nd).into(&e)) << str(e);
    EXPECT_NEAR(r.time(), 0.05, 1e-9);
    EXPECT_EQ(r.world().strainLimit(), 0.3);
    EXPECT_EQ(r.description().simulation.solverSubsteps, 5);
}

TEST(Runner, SolverKnobsChangeTheRun) {
    // Same scene, same xpbd: the live-edited knob gives the same run as loading with it.
    SceneDescription d = defaults();
    d.simulation.integrator = QStringLiteral("xpbd");
    Loaded a(d);
    QString e;
    ASSERT_TRUE(a.runner.setValueText("simulation.solverSubsteps", "2").into(&e)) << str(e);
    d.simulation.solverSubsteps = 2;
    Loaded b(d);
    SceneDescription d8 = defaults();
    d8.simulation.integrator = QStringLiteral("xpbd");
    Loaded c(d8);
    a.runner.advanceTo(0.3);
    b.runner.advanceTo(0.3);
    c.runner.advanceTo(0.3);
    EXPECT_TRUE(a.runner.world().state().x == b.runner.world().state().x);
    EXPECT_FALSE(a.runner.world().state().x == c.runner.world().state().x);
}
