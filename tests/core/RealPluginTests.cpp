// The real plugins of the build tree (when built): every scene's defaults survive a file
// round trip, load in the runner and run healthy for a moment. Skipped without plugins.
#include "TestSupport.h"

#include "runner/RunScene.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <gtest/gtest.h>

using namespace telar;

using telar::test::realRegistry;

namespace {
const QString& buildFolder() {
    return telar::test::realPluginFolder();
}
} // namespace

TEST(RealPlugins, AllLoad) {
    const PluginRegistry& reg = realRegistry();
    if (reg.scenes().isEmpty() && reg.failures().isEmpty())
        FAIL() << "no plugins in " << buildFolder().toStdString();
    for (const PluginFailure& f : reg.failures())
        ADD_FAILURE() << f.file.toStdString() << ": " << f.reason.toStdString();
    // Every plugin the project ships: a missing one fails here, it is not skipped.
    for (const char* id : {"flag", "flags", "drop", "curtain", "theatre", "strips"})
        EXPECT_NE(reg.scene(QString::fromLatin1(id)), nullptr) << "scene plugin " << id;
    for (const char* id : {"gravity", "drag", "wind", "constant", "attractor"})
        EXPECT_NE(reg.info(QStringLiteral("force"), QString::fromLatin1(id)), nullptr)
            << "force plugin " << id;
}

TEST(RealPlugins, EverySceneRoundTripsAndRuns) {
    const PluginRegistry& reg = realRegistry();
    if (reg.scenes().isEmpty())
        FAIL() << "no scene plugins in " << buildFolder().toStdString();
    for (const PluginInfo& info : reg.scenes()) {
        SCOPED_TRACE(info.id.toStdString());
        SceneDescription d;
        QString e;
        const Result<SceneDescription> made = makeDefaultDescription(reg, info.id);
        if (made)
            d = *made;
        ASSERT_TRUE(made.into(&e)) << e.toStdString();
        const QByteArray bytes = SceneFile::serialize(d, reg);
        const auto r = SceneFile::parse(bytes, info.id + ".telar", reg);
        ASSERT_TRUE(r.ok()) << r.error().toStdString();
        EXPECT_TRUE(r->warnings.isEmpty()) << r->warnings.join("; ").toStdString();
        EXPECT_TRUE(r->description == d);
        EXPECT_EQ(SceneFile::serialize(r->description, reg), bytes);

        Runner runner(reg);
        ASSERT_TRUE(runner.load(r->description).into(&e)) << e.toStdString();
        // The world's forces follow the description's enabled forces.
        int enabled = 0;
        for (const ForceInstance& f : d.forces)
            enabled += f.enabled ? 1 : 0;
        EXPECT_GE(runner.world().forces().size(), static_cast<std::size_t>(enabled));
        const auto issue = runScene(runner, 0.05);
        EXPECT_FALSE(issue) << (issue ? issue->message() : std::string());
        EXPECT_GT(runner.steps(), 0u);
        const FrameSnapshot s = runner.snapshot();
        EXPECT_EQ(s.cloths.size(), runner.world().cloths().size());
        EXPECT_EQ(runner.look().cloths.size(), runner.world().cloths().size());
        // Every action is accepted.
        for (const SceneAction& a : runner.actions())
            EXPECT_TRUE(runner.action(a.id, true).into(&e)) << e.toStdString();
        EXPECT_FALSE(runner.step());
    }
}
