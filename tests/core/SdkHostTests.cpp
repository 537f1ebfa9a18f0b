// The host side of the plugin SDK (plugin/SceneHost): what a plugin's handles reach, what a
// stale or foreign handle does, what the builder refuses, and the forces a ForceSink makes.
#include "TestSupport.h"

#include "physics/StandardForces.h"
#include "plugin/SceneHost.h"
#include "runner/SceneAssembly.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace telar;
using telar::test::str;

namespace {

/// A 4 × 3 cloth of 1.2 kg, 0.1 m apart, pinned at its top corners.
ClothDesc smallCloth() {
    ClothDesc d;
    d.name = QStringLiteral("small");
    d.columns = 4;
    d.rows = 3;
    d.spacing = 0.1;
    d.origin = Vec3(0, 1, 0);
    d.totalMass = 1.2;
    d.pins = {{0, 0}, {3, 0}};
    return d;
}

struct Built {
    physics::World world;
    WorldContext ctx{world};
    SceneLook look;
    WorldBuilder builder{ctx, look};
};

} // namespace

TEST(SdkHost, HandlesReachWhatTheyNameAndTheGridIsRowAfterRow) {
    Built b;
    const ClothId c = b.builder.addCloth(smallCloth());
    ASSERT_FALSE(c.isNull()) << str(b.builder.error());
    EXPECT_EQ(b.ctx.clothCount(), 1);
    EXPECT_EQ(b.ctx.cloth(0), c);
    EXPECT_TRUE(b.ctx.cloth(1).isNull());
    EXPECT_EQ(b.ctx.columns(c), 4);
    EXPECT_EQ(b.ctx.rows(c), 3);
    // Particle (i, j) rests at origin + i·spacing·u + j·spacing·v, v pointing down.
    const Vec3 p = b.ctx.position(c, {2, 1});
    EXPECT_NEAR(p.x(), 0.2, 1e-12);
    EXPECT_NEAR(p.y(), 0.9, 1e-12);
    std::vector<Vec3> all(12);
    ASSERT_TRUE(b.ctx.positions(c, all.data(), 12));
    EXPECT_EQ(all[1 * 4 + 2], p);
    EXPECT_FALSE(b.ctx.positions(c, all.data(), 11)) << "a wrong count copies nothing";
    EXPECT_TRUE(b.ctx.isPinned(c, {0, 0}));
    EXPECT_TRUE(b.ctx.isPinned(c, {3, 0}));
    EXPECT_FALSE(b.ctx.isPinned(c, {1, 0}));
    // Outside the grid: zero, and nothing is written.
    EXPECT_EQ(b.ctx.position(c, {4, 0}), Vec3::Zero());
    EXPECT_FALSE(b.ctx.setPosition(c, {0, 3}, Vec3(1, 2, 3)));
    EXPECT_FALSE(b.ctx.setVelocity(c, {-1, 0}, Vec3(1, 2, 3)));
}

TEST(SdkHost, AHandleFromAnotherWorldIsRefused) {
    Built a;
    Built b;
    const ClothId ca = a.builder.addCloth(smallCloth());
    const ClothId cb = b.builder.addCloth(smallCloth());
    ASSERT_FALSE(ca.isNull());
    ASSERT_FALSE(cb.isNull());
    EXPECT_NE(ca.world, cb.world) << "each world stamps its own serial";
    EXPECT_EQ(ca.index1, cb.index1);
    // World b's context refuses world a's handle: a controller kept past a rebuild cannot
    // reach into the new scene.
    EXPECT_EQ(b.ctx.clothIndex(ca), -1);
    EXPECT_FALSE(b.ctx.setPosition(ca, {1, 1}, Vec3(9, 9, 9)));
    EXPECT_FALSE(b.ctx.setPinned(ca, {1, 1}, true));
    EXPECT_EQ(b.ctx.columns(ca), 0);
    EXPECT_NE(b.ctx.position(cb, {1, 1}), Vec3(9, 9, 9));
    EXPECT_TRUE(b.ctx.setPosition(cb, {1, 1}, Vec3(9, 9, 9)));
    EXPECT_EQ(b.ctx.position(cb, {1, 1}), Vec3(9, 9, 9));
    EXPECT_EQ(b.ctx.clothIndex(ClothId{}), -1) << "null";
}

TEST(SdkHost, UnpinningGivesBackTheClothsMassShareAndFollowsMassEdits) {
    Built b;
    const ClothId c = b.builder.addCloth(smallCloth());
    const auto& invMass = b.world.state().invMass;
    EXPECT_DOUBLE_EQ(invMass[0], 0.0);
    EXPECT_DOUBLE_EQ(invMass[1], 12.0 / 1.2); // 12 particles share 1.2 kg
    ASSERT_TRUE(b.ctx.setPinned(c, {0, 0}, false));
    EXPECT_DOUBLE_EQ(invMass[0], 12.0 / 1.2);
    ASSERT_TRUE(b.ctx.setPinned(c, {0, 0}, true));
    EXPECT_DOUBLE_EQ(invMass[0], 0.0);
    // A new mass reaches the free particles now and a particle unpinned later.
    ASSERT_TRUE(b.ctx.setClothMass(c, 2.4));
    EXPECT_DOUBLE_EQ(invMass[1], 12.0 / 2.4);
    EXPECT_DOUBLE_EQ(invMass[3], 0.0) << "a pin stays a pin";
    ASSERT_TRUE(b.ctx.setPinned(c, {0, 0}, false));
    EXPECT_DOUBLE_EQ(invMass[0], 12.0 / 2.4);
    EXPECT_FALSE(b.ctx.setClothMass(c, 0.0)) << "a mass must be positive";
    EXPECT_FALSE(b.ctx.setClothMass(c, std::nan("")));
    EXPECT_FALSE(b.ctx.setClothMass(c, INFINITY)) << "an infinite mass would pin the cloth";
}

TEST(SdkHost, ResetPutsTheClothBackAtRest) {
    Built b;
    const ClothId c = b.builder.addCloth(smallCloth());
    std::vector<Vec3> start(12);
    ASSERT_TRUE(b.ctx.positions(c, start.data(), 12));
    for (auto& v : b.world.state().v)
        v = Vec3(1, 2, 3);
    b.ctx.setPosition(c, {1, 1}, Vec3(5, 5, 5));
    ASSERT_TRUE(b.ctx.resetCloth(c, start.data(), 12));
    EXPECT_EQ(b.ctx.position(c, {1, 1}), start[5]);
    for (const auto& v : b.world.state().v)
        EXPECT_EQ(v, Vec3::Zero());
}

TEST(SdkHost, SpringEditsKeepTheOtherHalfOfThePair) {
    Built b;
    b.builder.addCloth(smallCloth());
    b.world.finalize();
    const SpringValues before = b.ctx.springValues(SpringFamily::Bend);
    EXPECT_DOUBLE_EQ(before.stiffness, 20.0); // ClothDesc's defaults
    EXPECT_DOUBLE_EQ(before.damping, 0.01);
    b.ctx.setSpringStiffness(SpringFamily::Bend, 7.5);
    EXPECT_DOUBLE_EQ(b.ctx.springValues(SpringFamily::Bend).stiffness, 7.5);
    EXPECT_DOUBLE_EQ(b.ctx.springValues(SpringFamily::Bend).damping, 0.01);
    b.ctx.setSpringDamping(SpringFamily::Bend, 0.5);
    EXPECT_DOUBLE_EQ(b.ctx.springValues(SpringFamily::Bend).stiffness, 7.5);
    EXPECT_DOUBLE_EQ(b.ctx.springValues(SpringFamily::Structural).stiffness, 200.0);
}

TEST(SdkHost, BodiesAndCollidersThroughTheirHandles) {
    Built b;
    b.builder.addCloth(smallCloth());
    SphereBodyDesc s;
    s.center = Vec3(0, 2, 0);
    s.radius = 0.3;
    s.fixed = false;
    s.clothFriction = 0.4;
    const BodyId body = b.builder.addSphereBody(s);
    ASSERT_FALSE(body.isNull());
    const ColliderId sphere = b.builder.bodyCollider(body);
    const ColliderId floor = b.builder.addFloor({});
    ASSERT_FALSE(sphere.isNull());
    ASSERT_FALSE(floor.isNull());
    EXPECT_NE(sphere, floor);
    EXPECT_EQ(b.world.colliders().size(), 2u);
    EXPECT_TRUE(b.ctx.setColliderFriction(sphere, 0.9));
    EXPECT_DOUBLE_EQ(static_cast<physics::SphereCollider&>(*b.world.colliders()[0]).friction, 0.9);
    EXPECT_TRUE(b.ctx.setColliderFriction(floor, 0.1));
    EXPECT_DOUBLE_EQ(static_cast<physics::FloorCollider&>(*b.world.colliders()[1]).friction, 0.1);
    EXPECT_TRUE(b.ctx.setBodyControlForce(body, Vec3(1, 0, 0)));
    EXPECT_TRUE(b.ctx.setBodyDrag(body, 2.0));
    EXPECT_TRUE(b.ctx.setBodyPosition(body, Vec3(1, 2, 3)));
    EXPECT_EQ(b.ctx.bodyPosition(body), Vec3(1, 2, 3));
    EXPECT_EQ(b.world.bodies()[0].controlForce, Vec3(1, 0, 0));
    EXPECT_DOUBLE_EQ(b.world.bodies()[0].drag, 2.0);
    // The builder refuses what cannot be built, with the reason, and keeps the first one.
    SphereBodyDesc bad;
    bad.radius = -1.0;
    EXPECT_TRUE(b.builder.addSphereBody(bad).isNull());
    EXPECT_TRUE(b.builder.failed());
    EXPECT_TRUE(b.builder.error().contains("positive radius")) << str(b.builder.error());
    ClothDesc tiny = smallCloth();
    tiny.columns = 1;
    EXPECT_TRUE(b.builder.addCloth(tiny).isNull());
    EXPECT_TRUE(b.builder.error().contains("positive radius")) << "the first reason stays";
}

TEST(SdkHost, ABadClothIsRefusedWithTheBuildersReason) {
    Built b;
    ClothDesc d = smallCloth();
    d.columns = 1;
    EXPECT_TRUE(b.builder.addCloth(d).isNull());
    EXPECT_TRUE(b.builder.error().startsWith("scene: ")) << str(b.builder.error());
    EXPECT_EQ(b.world.cloths().size(), 0u);
}

TEST(SdkHost, ForceSwitchesAndControlsReachForcesByTheirPluginId) {
    Built b;
    b.builder.addCloth(smallCloth());
    physics::WindForce::Params p;
    p.rampStart = 0.0;
    auto& wind =
        static_cast<physics::WindForce&>(b.world.addForce(std::make_unique<physics::WindForce>(p)));
    b.world.addForce(std::make_unique<physics::GravityForce>());
    EXPECT_EQ(b.ctx.setForcesActive(QStringLiteral("wind"), false), 1);
    EXPECT_FALSE(wind.isActive());
    EXPECT_TRUE(b.world.forces()[1]->isActive()) << "gravity is not wind";
    EXPECT_EQ(b.ctx.setForceControl(QStringLiteral("wind"), QStringLiteral("rampStart"), 4.5), 1);
    EXPECT_DOUBLE_EQ(wind.params().rampStart, 4.5);
    EXPECT_EQ(b.ctx.setForceControl(QStringLiteral("wind"), QStringLiteral("nonsense"), 1.0), 0);
    EXPECT_EQ(b.ctx.setForceControl(QStringLiteral("gravity"), QStringLiteral("rampStart"), 1.0),
              0);
}

namespace {
/// f = (t, invMass, index) on every particle, to see what the field is handed.
class ProbeField final : public ForceField {
public:
    void accumulate(const ForceInput& in, Vec3* f) const override {
        seenCount = in.count;
        seenClothCount = in.clothCount;
        seenColumns = in.clothCount > 0 ? in.cloths[0].columns : 0;
        for (int i = 0; i < in.count; ++i)
            f[i] += Vec3(in.t, in.invMass[i], i);
    }
    bool setControl(const QString& key, double value) override {
        lastControl = key + QStringLiteral("=") + QString::number(value);
        return true;
    }
    mutable int seenCount = 0, seenClothCount = 0, seenColumns = 0;
    QString lastControl;
};
} // namespace

TEST(SdkHost, APluginsOwnFieldReadsThePlainArraysAndIsNamedByThePluginId) {
    ForceMaker maker(QStringLiteral("probe"));
    auto* field = new ProbeField;
    maker.field(field);
    std::unique_ptr<physics::Force> f = maker.take();
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->kind(), "probe");
    std::vector<Vec3> x(3, Vec3::Zero()), v(3, Vec3::Zero()), out(3, Vec3::Zero());
    std::vector<double> im{0.0, 2.0, 4.0};
    physics::Cloth cloth;
    cloth.width = 3;
    cloth.height = 1;
    std::vector<physics::Cloth> cloths{cloth};
    f->accumulate(physics::StateView{x, v, im, 1.5}, physics::ForceContext{cloths}, out);
    EXPECT_EQ(field->seenCount, 3);
    EXPECT_EQ(field->seenClothCount, 1);
    EXPECT_EQ(field->seenColumns, 3);
    EXPECT_EQ(out[2], Vec3(1.5, 4.0, 2.0));
    EXPECT_TRUE(f->setControl("rampStart", 2.0));
    EXPECT_EQ(field->lastControl, "rampStart=2");
}

TEST(SdkHost, AForcePluginMakesExactlyOneForce) {
    ForceMaker two(QStringLiteral("two"));
    two.gravity({});
    two.drag({});
    EXPECT_EQ(two.take(), nullptr);
    EXPECT_TRUE(two.error().contains("more than one")) << str(two.error());
    ForceMaker failed(QStringLiteral("failed"));
    failed.fail(QStringLiteral("coefficient: negative"));
    failed.gravity({});
    EXPECT_EQ(failed.take(), nullptr);
    EXPECT_EQ(failed.error(), "coefficient: negative");
    ForceMaker null(QStringLiteral("null"));
    null.field(nullptr);
    EXPECT_EQ(null.take(), nullptr);
    EXPECT_FALSE(null.error().isEmpty());
    ForceMaker wind(QStringLiteral("wind"));
    WindSpec w;
    w.velocity = Vec3(3, 0, 0);
    wind.wind(w);
    std::unique_ptr<physics::Force> f = wind.take();
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->kind(), "wind");
    EXPECT_EQ(static_cast<physics::WindForce&>(*f).params().velocity, Vec3(3, 0, 0));
}

// A scene plugin that throws (which the SDK forbids) or fails is refused with its reason, and
// nothing it made survives.
TEST(SdkHost, ASceneThatThrowsOrFailsIsRefusedWithItsReason) {
    const SceneAssembly a(telar::test::testRegistry());
    SceneDescription d = telar::test::testClothDefaults();
    d.values[QStringLiteral("label")] = QStringLiteral("throw");
    Result<BuiltScene> b = a.build(d);
    ASSERT_FALSE(b);
    EXPECT_EQ(b.error(), "scene \"test-cloth\": label \"throw\" cannot be built") << str(b.error());
    d = telar::test::testClothDefaults();
    d.values[QStringLiteral("width")] = 2;
    d.values[QStringLiteral("size")] = 0.1;
    b = a.build(d);
    ASSERT_TRUE(b) << str(b.error());
    EXPECT_NE(b->context, nullptr);
    EXPECT_EQ(b->context->clothCount(), 1);
}
