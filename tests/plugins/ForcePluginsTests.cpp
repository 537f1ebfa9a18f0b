// The force plugins: schemas, and forces that do what the schema says.
#include "SceneHarness.h"
#include "plugin/SceneHost.h"

#include <gtest/gtest.h>

#include <vector>

using namespace telar;

namespace {
const ForcePlugin& force(const char* id) {
    const ForcePlugin* p = test::plugins().force(QString::fromLatin1(id));
    if (!p)
        throw std::runtime_error(std::string("no force plugin ") + id);
    return *p;
}

std::unique_ptr<physics::Force> make(const char* id, const ParamValues& overrides = {},
                                     quint64 seed = 1) {
    const ForcePlugin& p = force(id);
    const Result<ParamValues> v = p.schema().validateAll(overrides);
    if (!v)
        throw std::runtime_error(v.error().toStdString());
    ForceMaker maker{QString::fromLatin1(id)}; // what the runner makes it through
    if (!p.create(*v, seed, maker))
        throw std::runtime_error(maker.error().toStdString());
    return maker.take();
}

/// Force on one particle of mass m at x moving with v.
physics::Vec3 forceOn(const physics::Force& f, double m, const physics::Vec3& x,
                      const physics::Vec3& v) {
    std::vector<physics::Vec3> xs{x}, vs{v}, out{physics::Vec3::Zero()};
    std::vector<double> im{1.0 / m};
    physics::StateView s{xs, vs, im, 0.0};
    f.accumulate(s, physics::ForceContext{}, out);
    return out[0];
}
} // namespace

TEST(ForcePlugins, AllFiveLoadWithMatchingMetadata) {
    for (const char* id : {"gravity", "drag", "wind", "constant", "attractor"}) {
        const PluginInfo* info = test::plugins().info(QStringLiteral("force"), QLatin1String(id));
        ASSERT_NE(info, nullptr) << id;
        EXPECT_EQ(info->apiVersion, kPluginApiVersion);
        EXPECT_FALSE(force(id).schema().isEmpty());
        EXPECT_EQ(make(id)->kind(), std::string(id)) << "physics kind matches the plugin id";
    }
    for (const char* id : {"flag", "flags", "drop"})
        EXPECT_NE(test::plugins().scene(QLatin1String(id)), nullptr) << id;
    for (const PluginFailure& f : test::plugins().failures())
        EXPECT_TRUE(false) << f.file.toStdString() << ": " << f.reason.toStdString();
}

TEST(ForcePlugins, EveryParameterIsLiveAndDocumented) {
    for (const char* id : {"gravity", "drag", "wind", "constant", "attractor"}) {
        const ParamSchema schema = force(id).schema();
        for (const ParamSpec& s : schema.specs()) {
            EXPECT_EQ(s.apply, ApplyMode::Live) << id << "." << s.key.toStdString();
            EXPECT_FALSE(s.label.isEmpty()) << id << "." << s.key.toStdString();
            EXPECT_FALSE(s.tooltip.isEmpty() && s.unit.isEmpty())
                << id << "." << s.key.toStdString();
        }
    }
}

TEST(ForcePlugins, GravityIsMG) {
    const auto f = make("gravity");
    const physics::Vec3 got = forceOn(*f, 0.5, physics::Vec3::Zero(), physics::Vec3::Zero());
    EXPECT_NEAR(got.y(), -0.5 * 9.81, 1e-12);
    const auto moon = make("gravity", {{"acceleration", QVariantList{0.0, -1.62, 0.0}}});
    EXPECT_NEAR(forceOn(*moon, 2.0, {}, {}).y(), -3.24, 1e-12);
}

TEST(ForcePlugins, DragOpposesVelocity) {
    const physics::Vec3 v(2.0, 0.0, -1.0);
    const auto perMass = make("drag", {{"coefficient", 0.5}}); // dv/dt = -0.5 v
    EXPECT_TRUE(forceOn(*perMass, 0.1, {}, v).isApprox(-0.5 * 0.1 * v));
    const auto perParticle = make("drag", {{"coefficient", 0.5}, {"massProportional", false}});
    EXPECT_TRUE(forceOn(*perParticle, 0.1, {}, v).isApprox(-0.5 * v));
}

TEST(ForcePlugins, ConstantForcePerUnitMassOrNot) {
    const auto a = make("constant", {{"force", QVariantList{0.0, 0.5, 1.0}}});
    EXPECT_TRUE(forceOn(*a, 0.2, {}, {}).isApprox(physics::Vec3(0.0, 0.1, 0.2)));
    const auto b =
        make("constant", {{"force", QVariantList{0.0, 0.5, 1.0}}, {"perUnitMass", false}});
    EXPECT_TRUE(forceOn(*b, 0.2, {}, {}).isApprox(physics::Vec3(0.0, 0.5, 1.0)));
}

TEST(ForcePlugins, AttractorPullsTowardsItsCentreWithinItsRadius) {
    const auto f = make("attractor", {{"center", QVariantList{0.0, 0.0, 0.0}},
                                      {"strength", 4.0},
                                      {"falloff", 2.0},
                                      {"softening", 0.0},
                                      {"maxRadius", 3.0}});
    const physics::Vec3 at2 = forceOn(*f, 1.0, physics::Vec3(2.0, 0, 0), {});
    EXPECT_NEAR(at2.x(), -1.0, 1e-12); // 4 N/kg / r² at r = 2
    EXPECT_EQ(forceOn(*f, 1.0, physics::Vec3(3.5, 0, 0), {}), physics::Vec3::Zero());
}

TEST(ForcePlugins, WindGustsFollowTheSeed) {
    auto windOf = [](quint64 seed) {
        auto f = make("wind", {{"gusts", true}}, seed);
        return std::unique_ptr<physics::WindForce>(static_cast<physics::WindForce*>(f.release()));
    };
    const auto a = windOf(7), b = windOf(7), c = windOf(8);
    int sameAB = 0, sameAC = 0, n = 0;
    for (double t = 0.0; t < 60.0; t += 0.1, ++n) {
        sameAB += a->gustFactor(0, t) == b->gustFactor(0, t);
        sameAC += std::abs(a->gustFactor(0, t) - c->gustFactor(0, t)) < 1e-9;
    }
    EXPECT_EQ(sameAB, n) << "same seed, same gusts";
    EXPECT_LT(sameAC, n) << "another seed, other gusts";
    // Ramp: calm at 0, full speed after rampTime (no gusts, no turbulence).
    auto steady = make("wind", {{"gusts", false},
                                {"turbulence", 0.0},
                                {"rampTime", 2.0},
                                {"velocity", QVariantList{5.0, 0.0, 0.0}}});
    auto* w = static_cast<physics::WindForce*>(steady.get());
    EXPECT_NEAR(w->windAt(0, 0.0).norm(), 0.0, 1e-12);
    EXPECT_NEAR(w->windAt(0, 1.0).x(), 2.5, 1e-12);
    EXPECT_NEAR(w->windAt(0, 3.0).x(), 5.0, 1e-12);
    // A later ramp start (a scene switching the wind on at 5 s): calm before, same ramp after.
    physics::WindForce::Params p = w->params();
    p.rampStart = 5.0;
    w->setParams(p);
    EXPECT_EQ(w->windAt(0, 4.0).norm(), 0.0);
    EXPECT_NEAR(w->windAt(0, 6.0).x(), 2.5, 1e-12);
    EXPECT_NEAR(w->windAt(0, 8.0).x(), 5.0, 1e-12);
}
