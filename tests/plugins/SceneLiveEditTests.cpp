// Live parameters of the curtain, theatre and strips scenes apply to the running
// simulation (no rebuild, the clock keeps going), as the app's forms expect.
#include "SceneHarness.h"

#include <gtest/gtest.h>

using telar::test::SceneRun;

namespace {

void expectAllLiveKeysApplyWithoutRebuild(const QString& sceneId) {
    SceneRun r(sceneId);
    ASSERT_TRUE(r.advanceTo(0.2));
    const telar::ScenePlugin* p = telar::test::plugins().scene(sceneId);
    ASSERT_NE(p, nullptr);
    int live = 0;
    const telar::ParamSchema schema = p->schema();
    for (const telar::ParamSpec& s : schema.specs()) {
        if (s.apply != telar::ApplyMode::Live)
            continue;
        ++live;
        // A different value within range: 80 % of the default (or the minimum).
        QVariant v = s.defaultValue;
        if (s.type == telar::ParamType::Double)
            v = std::max(s.minimum, 0.8 * s.defaultValue.toDouble());
        else if (s.type == telar::ParamType::Int)
            v = std::max(static_cast<int>(s.minimum), s.defaultValue.toInt() - 1);
        QString err;
        ASSERT_TRUE(r.runner().setValue(QStringLiteral("scene.") + s.key, v).into(&err))
            << err.toStdString();
        EXPECT_NEAR(r.time(), 0.2, 1e-9)
            << sceneId.toStdString() << ": scene." << s.key.toStdString() << " rebuilt the scene";
    }
    EXPECT_GT(live, 6) << sceneId.toStdString();
    ASSERT_TRUE(r.advanceTo(0.5));
}

} // namespace

TEST(SceneLiveEdits, CurtainLiveKeysApplyWithoutRebuild) {
    expectAllLiveKeysApplyWithoutRebuild(QStringLiteral("curtain"));
}
TEST(SceneLiveEdits, TheatreLiveKeysApplyWithoutRebuild) {
    expectAllLiveKeysApplyWithoutRebuild(QStringLiteral("theatre"));
}
TEST(SceneLiveEdits, StripsLiveKeysApplyWithoutRebuild) {
    expectAllLiveKeysApplyWithoutRebuild(QStringLiteral("strips"));
}

TEST(SceneLiveEdits, SpringStiffnessReachesTheWorld) {
    SceneRun r(QStringLiteral("theatre"));
    QString err;
    ASSERT_TRUE(r.runner().setValue(QStringLiteral("scene.structuralStiffness"), 777.0).into(&err));
    const auto& sp = r.world().springs();
    for (std::size_t s = 0; s < sp.size(); ++s)
        if (sp.kind(s) == telar::physics::SpringKind::Structural) {
            EXPECT_DOUBLE_EQ(sp.stiffness(s), 777.0);
            EXPECT_DOUBLE_EQ(sp.damping(s), 0.2); // the damping is kept
            break;
        }
}

TEST(SceneLiveEdits, StripMassAppliesToHangingAndLaterReleasedStrips) {
    SceneRun r(QStringLiteral("strips"),
               {{QStringLiteral("poleCount"), 1}, {QStringLiteral("stripsPerPole"), 2}});
    QString err;
    ASSERT_TRUE(r.runner().setValue(QStringLiteral("scene.totalMass"), 0.032).into(&err));
    r.action(QStringLiteral("release-all"), true);
    ASSERT_TRUE(r.step());
    const auto& w = r.world();
    for (const auto& c : w.cloths())
        for (telar::physics::Index k = 0; k < c.count(); ++k)
            ASSERT_DOUBLE_EQ(w.state().invMass[c.first + k], c.count() / 0.032) << c.name;
}
