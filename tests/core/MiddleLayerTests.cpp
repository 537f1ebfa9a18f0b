// The middle layer's single sources: one parameter path parsed in one place, the simulation
// settings described once (the file, the runner, --set and the dock agree on every limit and
// on what an edit needs), an edit that says what it did, and one set of cloth keys that
// means the same in every scene.
#include "TestSupport.h"

#include "params/ParamPath.h"
#include "runner/Runner.h"
#include "scene/SimulationSchema.h"

#include <QJsonArray>
#include <QJsonObject>

#include <gtest/gtest.h>

#include <cmath>

using namespace telar;
using telar::test::realRegistry;
using telar::test::testRegistry;

using telar::test::str;

using telar::test::testClothDefaults;

// --- ParamPath ------------------------------------------------------------------------

TEST(ParamPath, ParsesTheFourForms) {
    const auto s = ParamPath::parse("scene.columns");
    ASSERT_TRUE(s) << str(s.error());
    EXPECT_EQ(s->root(), ParamPath::Root::Scene);
    EXPECT_EQ(s->key(), "columns");
    EXPECT_EQ(s->forceIndex(), -1);

    const auto f = ParamPath::parse("force.12.velocity");
    ASSERT_TRUE(f) << str(f.error());
    EXPECT_EQ(f->root(), ParamPath::Root::Force);
    EXPECT_EQ(f->forceIndex(), 12);
    EXPECT_EQ(f->key(), "velocity");
    EXPECT_FALSE(f->isForceSwitch());

    const auto e = ParamPath::parse("force.0.enabled");
    ASSERT_TRUE(e);
    EXPECT_TRUE(e->isForceSwitch());

    const auto m = ParamPath::parse("simulation.dt");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->root(), ParamPath::Root::Simulation);
    EXPECT_EQ(m->prefix(), "simulation.");
}

TEST(ParamPath, RoundTripsThroughText) {
    for (const char* text :
         {"scene.width", "force.3.strength", "force.0.enabled", "simulation.seed"}) {
        const auto p = ParamPath::parse(text);
        ASSERT_TRUE(p) << text;
        EXPECT_EQ(p->toString(), text);
        EXPECT_EQ(*p, *ParamPath::parse(p->toString()));
    }
    EXPECT_EQ(ParamPath::force(2, "x").toString(), "force.2.x");
    EXPECT_EQ(ParamPath::scene("a").prefix(), "scene.");
}

TEST(ParamPath, RefusesMalformedPathsByName) {
    for (const char* bad : {"force.x.strength", "force.-1.strength", "force.+1.strength",
                            "force. 1.strength", "force.1", "force.1.", "force."}) {
        const auto p = ParamPath::parse(bad);
        ASSERT_FALSE(p) << bad;
        EXPECT_TRUE(p.error().startsWith(QString::fromLatin1(bad) + ": expected force.<index>"))
            << str(p.error());
    }
    for (const char* bad :
         {"scene.", "simulation.", "sim.dt", "", "columns", "Scene.columns", "force"}) {
        const auto p = ParamPath::parse(bad);
        ASSERT_FALSE(p) << bad;
        EXPECT_TRUE(p.error().contains("unknown setting")) << str(p.error());
        EXPECT_TRUE(p.error().contains("simulation.<key>")) << str(p.error());
    }
}

// --- the simulation schema --------------------------------------------------------------

TEST(SimulationSchema, ListsEverySettingInFileOrder) {
    const ParamSchema schema = makeSimulationSchema();
    QStringList keys;
    for (const ParamSpec& s : schema.specs())
        keys << s.key;
    EXPECT_EQ(keys, simulationKeys());
    EXPECT_EQ(keys.size(), 13);
    // Every setting of SimulationSettings has a key, and the defaults are the struct's.
    const SimulationSettings def;
    for (const ParamSpec& s : schema.specs()) {
        ASSERT_TRUE(simulationValue(def, s.key).isValid()) << str(s.key);
        EXPECT_EQ(s.defaultValue.toDouble(), simulationValue(def, s.key).toDouble()) << str(s.key);
        EXPECT_FALSE(s.label.isEmpty()) << str(s.key);
        EXPECT_FALSE(s.tooltip.isEmpty()) << str(s.key);
    }
}

// The dock validates with the schema, the file and the runner with setSimulationValue: at
// each end of every range both accept, and one step beyond it both refuse.
TEST(SimulationSchema, TheSchemaAndTheFileAcceptTheSameRanges) {
    const ParamSchema schema = makeSimulationSchema();
    int numeric = 0;
    for (const ParamSpec& spec : schema.specs()) {
        if (spec.type != ParamType::Double && spec.type != ParamType::Int)
            continue;
        ++numeric;
        ASSERT_TRUE(spec.hasRange()) << str(spec.key);
        const bool whole = spec.type == ParamType::Int || spec.integral;
        // 2, not 1: 2^53 + 1 is not a double (it rounds back to 2^53).
        const double outside = whole ? 2.0 : std::max(1e-9, std::abs(spec.maximum) * 1e-6);
        const double outsideLow = whole ? 1.0 : std::max(1e-12, std::abs(spec.minimum) * 1e-3);
        struct Case {
            double v;
            bool ok;
        };
        for (const Case c :
             {Case{spec.minimum, true}, Case{spec.maximum, true},
              Case{spec.maximum + outside, false}, Case{spec.minimum - outsideLow, false}}) {
            const bool bySchema = schema.validate(spec.key, c.v).ok();
            SimulationSettings s;
            QString e;
            const bool byFile = setSimulationValue(&s, spec.key, c.v).into(&e);
            EXPECT_EQ(bySchema, c.ok) << str(spec.key) << " = " << c.v << " (schema)";
            EXPECT_EQ(byFile, c.ok) << str(spec.key) << " = " << c.v << ": " << str(e);
        }
    }
    EXPECT_EQ(numeric, 8);
}

TEST(SimulationSchema, TheSeedReachesTwoToTheFiftyThree) {
    // The dock's seed used to be a 31-bit spin box while the file allowed 2^53.
    const ParamSchema schema = makeSimulationSchema();
    const ParamSpec* seed = schema.find("seed");
    ASSERT_NE(seed, nullptr);
    EXPECT_TRUE(seed->integral);
    EXPECT_EQ(seed->maximum, kMaxSeed);
    const Result<QVariant> big = schema.validate("seed", 4294967296.0 * 1024.0);
    EXPECT_TRUE(big.ok()) << str(big.error());
    const QVariant canon = big.ok() ? *big : QVariant();
    EXPECT_FALSE(schema.validate("seed", 2.5).ok()) << "a seed is a whole number";
    SimulationSettings s;
    QString e;
    ASSERT_TRUE(setSimulationValue(&s, "seed", canon).into(&e)) << str(e);
    EXPECT_EQ(s.seed, 4398046511104ull);
}

TEST(SimulationSchema, ApplyModesSayWhatAnEditNeeds) {
    EXPECT_EQ(simulationApplyMode("integrator"), ApplyMode::Solver);
    EXPECT_EQ(simulationApplyMode("solverSubsteps"), ApplyMode::Solver);
    EXPECT_EQ(simulationApplyMode("solverIterations"), ApplyMode::Solver);
    EXPECT_EQ(simulationApplyMode("longRange"), ApplyMode::Solver);
    EXPECT_EQ(simulationApplyMode("multilevel"), ApplyMode::Solver);
    EXPECT_EQ(simulationApplyMode("seed"), ApplyMode::Forces);
    for (const char* live : {"dt", "substeps", "strainLimit", "selfCollision", "clothCollision",
                             "warnStrain", "unhealthyStrain"})
        EXPECT_EQ(simulationApplyMode(live), ApplyMode::Live) << live;
    const ParamSchema schema = makeSimulationSchema();
    for (const ParamSpec& s : schema.specs())
        EXPECT_EQ(s.apply, simulationApplyMode(s.key)) << str(s.key);
    EXPECT_EQ(applyModeName(ApplyMode::Solver), "solver");
    EXPECT_EQ(schema.toJson().value("parameters").toArray().at(3).toObject().value("apply"),
              "forces");
}

TEST(SimulationSchema, ClothContactSwitchesAreLiveSwitchesOffByDefault) {
    const ParamSchema schema = makeSimulationSchema();
    for (const char* k : {"selfCollision", "clothCollision"}) {
        const ParamSpec* spec = schema.find(k);
        ASSERT_NE(spec, nullptr) << k;
        EXPECT_EQ(spec->type, ParamType::Bool) << k;
        EXPECT_EQ(spec->defaultValue, QVariant(false)) << k;
        EXPECT_EQ(spec->group, schema.find("selfCollision")->group) << "one group";
        EXPECT_EQ(simulationApplyMode(k), ApplyMode::Live) << k;
        for (const QString& integrator : knownIntegrators())
            EXPECT_TRUE(simulationKeyApplies(k, integrator)) << k << " " << str(integrator);
    }
    SimulationSettings s;
    QString e;
    ASSERT_TRUE(parseSimulationValue(&s, "selfCollision", "on").into(&e)) << str(e);
    EXPECT_TRUE(s.selfCollision);
    EXPECT_FALSE(s.clothCollision);
    ASSERT_TRUE(parseSimulationValue(&s, "clothCollision", "true").into(&e)) << str(e);
    EXPECT_TRUE(s.clothCollision);
    EXPECT_FALSE(parseSimulationValue(&s, "selfCollision", "maybe").into(&e));
    EXPECT_EQ(e, "simulation.selfCollision: \"maybe\" is not true or false");
    EXPECT_TRUE(s.selfCollision) << "a refused value changes nothing";
    EXPECT_FALSE(setSimulationValue(&s, "clothCollision", 1).into(&e));
    EXPECT_EQ(e, "simulation.clothCollision: 1 is not true or false");
    EXPECT_EQ(simulationValues(s).value("selfCollision"), QVariant(true));
}

TEST(SimulationSchema, IntegratorChoicesAreTheSolversThatExist) {
    const ParamSchema schema = makeSimulationSchema();
    const ParamSpec* spec = schema.find("integrator");
    ASSERT_NE(spec, nullptr);
    QStringList ids;
    for (const EnumItem& it : spec->enumItems)
        ids << it.id;
    EXPECT_EQ(ids, knownIntegrators());
    EXPECT_TRUE(ids.contains("xpbd"));
}

// --- what an edit did -------------------------------------------------------------------

TEST(RunnerEdit, SaysWhatEachEditDid) {
    Runner r(testRegistry());
    QString e;
    ASSERT_TRUE(r.load(testClothDefaults()).into(&e)) << str(e);
    for (int i = 0; i < 10; ++i)
        r.step();
    const double t = r.time();
    struct Case {
        const char* path;
        QVariant value;
        EditEffect effect;
    };
    const Case cases[] = {
        {"scene.liveLift", 0.25, EditEffect::Live},
        {"simulation.dt", 0.002, EditEffect::Live},
        {"simulation.strainLimit", 0.1, EditEffect::Live},
        {"force.0.enabled", false, EditEffect::ForcesReplaced},
        {"simulation.seed", 99, EditEffect::ForcesReplaced},
        {"simulation.integrator", "xpbd", EditEffect::SolverRebuilt},
        {"simulation.solverSubsteps", 4, EditEffect::SolverRebuilt},
    };
    for (const Case& c : cases) {
        const auto p = ParamPath::parse(c.path);
        ASSERT_TRUE(p);
        const Result<EditEffect> res = r.edit(*p, c.value);
        ASSERT_TRUE(res) << c.path << ": " << str(res.error());
        EXPECT_EQ(*res, c.effect) << c.path;
        EXPECT_EQ(r.time(), t) << c.path << " kept the run going";
    }
    EXPECT_EQ(r.world().integrator().id(), "xpbd");
    // A rebuild parameter rebuilds: time back to 0, and the result says so.
    const Result<EditEffect> rebuilt = r.edit(ParamPath::scene("width"), 8);
    ASSERT_TRUE(rebuilt) << str(rebuilt.error());
    EXPECT_EQ(*rebuilt, EditEffect::SceneRebuilt);
    EXPECT_EQ(r.time(), 0.0);
    EXPECT_EQ(r.world().state().size(), 8u * 5u);
}

TEST(RunnerEdit, AFailedEditNamesTheKeyAndChangesNothing) {
    Runner r(testRegistry());
    QString e;
    ASSERT_TRUE(r.load(testClothDefaults()).into(&e)) << str(e);
    const SceneDescription before = r.description();
    const Result<EditEffect> res = r.edit(ParamPath::simulation("dt"), 0.5);
    ASSERT_FALSE(res);
    EXPECT_EQ(res.error(), "simulation.dt: 0.5 is out of range (seconds, 1e-06 to 0.1)");
    EXPECT_EQ(r.description(), before);
    const Result<EditEffect> noForce = r.edit(ParamPath::force(9, "strength"), 1.0);
    ASSERT_FALSE(noForce);
    EXPECT_TRUE(noForce.error().startsWith("force.9: no such force")) << str(noForce.error());
    EXPECT_FALSE(r.setValue("force.x.strength", 1.0).into(&e));
    EXPECT_TRUE(e.startsWith("force.x.strength: expected force.<index>.<key> (the scene has 2"))
        << str(e);
}

TEST(RunnerEdit, ApplyingADescriptionSaysWhatItNeeded) {
    Runner r(testRegistry());
    QString e;
    ASSERT_TRUE(r.load(testClothDefaults()).into(&e)) << str(e);
    r.step();
    SceneDescription d = r.description();
    d.simulation.dt = 0.004;
    auto res = r.apply(d);
    ASSERT_TRUE(res) << str(res.error());
    EXPECT_EQ(*res, EditEffect::Live);
    d.simulation.seed = 5;
    res = r.apply(d);
    ASSERT_TRUE(res);
    EXPECT_EQ(*res, EditEffect::ForcesReplaced);
    d.simulation.integrator = "implicit";
    res = r.apply(d);
    ASSERT_TRUE(res);
    EXPECT_EQ(*res, EditEffect::SolverRebuilt);
    EXPECT_EQ(r.world().integrator().id(), "implicit");
    EXPECT_GT(r.time(), 0.0);
    d.values["height"] = 7;
    res = r.apply(d);
    ASSERT_TRUE(res);
    EXPECT_EQ(*res, EditEffect::SceneRebuilt);
    EXPECT_EQ(r.time(), 0.0);
}

TEST(RunnerEdit, ClothContactReachesTheWorldAtLoadAndLive) {
    Runner r(testRegistry());
    QString e;
    SceneDescription d = testClothDefaults();
    d.simulation.selfCollision = true;
    ASSERT_TRUE(r.load(d).into(&e)) << str(e);
    EXPECT_TRUE(r.world().clothContactSettings().self) << "set when the world is built";
    EXPECT_FALSE(r.world().clothContactSettings().between);
    EXPECT_EQ(r.world().clothContactSettings().friction, physics::ClothContactSettings{}.friction);
    for (int i = 0; i < 5; ++i)
        ASSERT_FALSE(r.step()) << "healthy";
    const double t = r.time();
    // Toggled live: the running world follows, the run goes on.
    Result<EditEffect> res = r.setValueText("simulation.clothCollision", "on");
    ASSERT_TRUE(res) << str(res.error());
    EXPECT_EQ(*res, EditEffect::Live);
    EXPECT_TRUE(r.world().clothContactSettings().between);
    EXPECT_TRUE(r.world().clothContactSettings().self);
    res = r.edit(ParamPath::simulation("selfCollision"), false);
    ASSERT_TRUE(res) << str(res.error());
    EXPECT_EQ(*res, EditEffect::Live);
    EXPECT_FALSE(r.world().clothContactSettings().self);
    EXPECT_EQ(r.time(), t);
    ASSERT_FALSE(r.step()) << "healthy";
    // A whole description (the desktop's path) does the same.
    SceneDescription next = r.description();
    EXPECT_TRUE(next.simulation.clothCollision);
    next.simulation.clothCollision = false;
    next.simulation.selfCollision = true;
    res = r.apply(next);
    ASSERT_TRUE(res) << str(res.error());
    EXPECT_EQ(*res, EditEffect::Live);
    EXPECT_TRUE(r.world().clothContactSettings().self);
    EXPECT_FALSE(r.world().clothContactSettings().between);
    EXPECT_GT(r.time(), t);
    // A rebuild makes a new world with the settings of the description.
    ASSERT_TRUE(r.setValue("scene.width", 8).into(&e)) << str(e);
    EXPECT_EQ(r.time(), 0.0);
    EXPECT_TRUE(r.world().clothContactSettings().self);
    EXPECT_FALSE(r.world().clothContactSettings().between);
}

// --- one set of cloth keys ----------------------------------------------------------------

// The flag's and the curtain's forms were built by two libraries with different labels and
// steps; now a spring key is the same parameter in every scene that has it.
TEST(ClothKeys, ASpringKeyMeansTheSameInEveryScene) {
    const PluginRegistry& reg = realRegistry();
    const char* keys[] = {"structuralStiffness", "structuralDamping", "bendStiffness",
                          "bendDamping",         "shearStiffness",    "shearDamping"};
    int scenes = 0;
    const ParamSchema first = reg.scene("curtain") ? reg.scene("curtain")->schema() : ParamSchema();
    ASSERT_FALSE(first.isEmpty()) << "the curtain plugin is missing";
    for (const char* id : {"flag", "flags", "drop", "curtain", "theatre", "strips"}) {
        const ScenePlugin* p = reg.scene(id);
        ASSERT_NE(p, nullptr) << id;
        const ParamSchema schema = p->schema();
        ++scenes;
        for (const char* k : keys) {
            const ParamSpec* a = schema.find(k);
            const ParamSpec* b = first.find(k);
            ASSERT_NE(a, nullptr) << id << " " << k;
            EXPECT_EQ(a->label, b->label) << id << " " << k;
            EXPECT_EQ(a->tooltip, b->tooltip) << id << " " << k;
            EXPECT_EQ(a->group, b->group) << id << " " << k;
            EXPECT_EQ(a->step, b->step) << id << " " << k;
            EXPECT_EQ(a->decimals, b->decimals) << id << " " << k;
            EXPECT_EQ(a->minimum, b->minimum) << id << " " << k;
            EXPECT_EQ(a->maximum, b->maximum) << id << " " << k;
            EXPECT_EQ(a->unit, b->unit) << id << " " << k;
            EXPECT_EQ(a->apply, ApplyMode::Live) << id << " " << k;
        }
    }
    EXPECT_EQ(scenes, 6);
}

// And a live edit of one does the same thing in every scene: every spring of its family takes
// the new value, the run goes on.
TEST(ClothKeys, ALiveSpringEditReachesEverySpringOfItsFamily) {
    const PluginRegistry& reg = realRegistry();
    for (const char* id : {"flag", "drop", "curtain", "strips"}) {
        Runner r(reg);
        SceneDescription d;
        QString e;
        const Result<SceneDescription> made = makeDefaultDescription(reg, id);
        if (made)
            d = *made;
        ASSERT_TRUE(made.into(&e)) << str(e);
        ASSERT_TRUE(r.load(d).into(&e)) << str(e);
        r.step();
        const auto res = r.edit(ParamPath::scene("bendStiffness"), 123.5);
        ASSERT_TRUE(res) << id << ": " << str(res.error());
        EXPECT_EQ(*res, EditEffect::Live) << id;
        const physics::SpringSet& sp = r.world().springs();
        int bend = 0;
        for (std::size_t s = 0; s < sp.size(); ++s)
            if (sp.kind(s) == physics::SpringKind::Bend) {
                ++bend;
                EXPECT_EQ(sp.stiffness(s), 123.5) << id;
            }
        EXPECT_GT(bend, 0) << id;
        EXPECT_EQ(r.description().values.value("bendStiffness").toDouble(), 123.5) << id;
    }
}
