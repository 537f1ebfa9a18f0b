// The plugin host: good plugins load, every broken one is refused with a reason that
// names its cause, and scanning goes on past each failure.
#include "TestSupport.h"

#include "plugin/PluginRegistry.h"
#include "scene/SceneDescription.h"

#include <QDir>
#include <QLocale>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace telar;
using telar::test::testRegistry;

namespace {

const PluginFailure* failureFor(const PluginRegistry& reg, const QString& fileContains) {
    for (const PluginFailure& f : reg.failures())
        if (f.file.contains(fileContains))
            return &f;
    return nullptr;
}

::testing::AssertionResult reasonMentions(const PluginRegistry& reg, const QString& file,
                                          const QStringList& words) {
    const PluginFailure* f = failureFor(reg, file);
    if (!f)
        return ::testing::AssertionFailure() << "no failure recorded for " << file.toStdString();
    for (const QString& w : words)
        if (!f->reason.contains(w, Qt::CaseInsensitive))
            return ::testing::AssertionFailure()
                   << "reason for " << file.toStdString() << " is '" << f->reason.toStdString()
                   << "', expected it to mention '" << w.toStdString() << "'";
    return ::testing::AssertionSuccess();
}

class BrokenPlugins : public ::testing::Test {
protected:
    void SetUp() override { reg.scanFolder(QStringLiteral(TELAR_TEST_BROKEN_DIR)); }
    PluginRegistry reg;
};

} // namespace

TEST(PluginRegistry, LoadsTheGoodTestPlugins) {
    PluginRegistry reg;
    reg.scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    EXPECT_TRUE(reg.failures().isEmpty()) << reg.failures().value(0).file.toStdString() << ": "
                                          << reg.failures().value(0).reason.toStdString();
    ASSERT_EQ(reg.scenes().size(), 1);
    EXPECT_EQ(reg.scenes()[0].id, "test-cloth");
    EXPECT_EQ(reg.scenes()[0].version, "1.2.0");
    EXPECT_EQ(reg.scenes()[0].kind, "scene");
    EXPECT_EQ(reg.scenes()[0].apiVersion, 4); // built for API 4: still loads under 6
    EXPECT_TRUE(reg.scenes()[0].file.endsWith(".so"));
    ASSERT_EQ(reg.forces().size(), 2);
    EXPECT_EQ(reg.forces()[0].id, "test-push"); // sorted by id
    EXPECT_EQ(reg.forces()[1].id, "test-wind");
    ASSERT_NE(reg.scene("test-cloth"), nullptr);
    ASSERT_NE(reg.force("test-wind"), nullptr);
    EXPECT_EQ(reg.force("test-cloth"), nullptr); // kinds are separate
    EXPECT_EQ(reg.scene("test-wind"), nullptr);
    ASSERT_NE(reg.info("force", "test-push"), nullptr);
    EXPECT_EQ(reg.info("scene", "test-push"), nullptr);
}

TEST(PluginRegistry, APluginBuiltForAnOlderApiGetsTheDefaultsOfWhatItsStructLacks) {
    PluginRegistry reg;
    reg.scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    const ScenePlugin* sp = reg.scene(QStringLiteral("test-cloth"));
    ASSERT_NE(sp, nullptr);
    ASSERT_EQ(reg.info(QStringLiteral("scene"), QStringLiteral("test-cloth"))->apiVersion, 4);
    // The plugin writes the appended members (as stale memory would): the host drops them.
    const SimulationSettings raw = sp->defaultSimulation();
    ASSERT_TRUE(raw.selfCollision && raw.clothCollision);
    const SimulationSettings s = reg.defaultSimulation(sp);
    EXPECT_FALSE(s.selfCollision) << "appended in API 6: the default";
    EXPECT_FALSE(s.clothCollision);
    SimulationSettings expected = raw;
    expected.selfCollision = expected.clothCollision = false;
    EXPECT_EQ(s, expected) << "what API 4 had is the plugin's";
    // And every path of the host that starts a description from the plugin.
    const Result<SceneDescription> d = makeDefaultDescription(reg, QStringLiteral("test-cloth"));
    ASSERT_TRUE(d) << d.error().toStdString();
    EXPECT_FALSE(d->simulation.selfCollision);
    EXPECT_EQ(d->simulation.integrator, QStringLiteral("rk4"));
}

TEST(PluginRegistry, ScanningTheSameFolderTwiceIsNotADuplicate) {
    PluginRegistry reg;
    reg.scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    reg.scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    EXPECT_TRUE(reg.failures().isEmpty());
    EXPECT_EQ(reg.forces().size(), 2);
}

TEST(PluginRegistry, MissingFolderIsQuietlySkipped) {
    PluginRegistry reg;
    reg.scanFolder(QStringLiteral("/nonexistent/telar/plugins"));
    EXPECT_TRUE(reg.failures().isEmpty());
    EXPECT_TRUE(reg.scenes().isEmpty());
}

TEST(PluginRegistry, DefaultFoldersAreBuildTreeThenEnvironmentWhenNotInstalled) {
    // A test binary runs from the build tree, whose layout mirrors the installed one: its
    // ../lib/telar/plugins is the build's plugin folder, and the environment's come after.
    qputenv("TELAR_PLUGIN_PATH", "/tmp/telar-a:/tmp/telar-b");
    const QStringList f = PluginRegistry::defaultFolders();
    qunsetenv("TELAR_PLUGIN_PATH");
    ASSERT_EQ(f.size(), 3);
    EXPECT_TRUE(f[0].endsWith("/plugins")) << f[0].toStdString(); // build tree
    EXPECT_EQ(f[1], "/tmp/telar-a");
    EXPECT_EQ(f[2], "/tmp/telar-b");
}

TEST(PluginRegistry, FailingFileIsRecorded) {
    PluginRegistry reg;
    EXPECT_FALSE(reg.loadFile(QStringLiteral("/nonexistent/libnothing.so")));
    ASSERT_EQ(reg.failures().size(), 1);
    EXPECT_TRUE(reg.failures()[0].reason.contains("does not exist"));
}

TEST_F(BrokenPlugins, WrongIidIsRefused) {
    EXPECT_TRUE(reasonMentions(reg, "broken_wrong_iid",
                               {"IID", "org.example.NotTelar/1", TELAR_SCENE_PLUGIN_IID}));
    EXPECT_EQ(reg.info("scene", "test-wrong-iid"), nullptr);
}

TEST_F(BrokenPlugins, WrongApiVersionIsRefused) {
    // Newer than this build: the plugin needs a newer Telar.
    EXPECT_TRUE(reasonMentions(
        reg, "broken_wrong_api",
        {"API version", "99", "test-wrong-api", "apiVersion 4 to 6", "newer Telar"}));
    EXPECT_EQ(reg.scene("test-wrong-api"), nullptr);
    // Older than the compatible range (3, the API before the SDK): it must be rebuilt.
    EXPECT_TRUE(reasonMentions(reg, "broken_old_api",
                               {"API version 3", "test-old-api", "apiVersion 4 to 6", "rebuild"}));
    EXPECT_EQ(reg.scene("test-old-api"), nullptr);
}

// The SDK (API 4) broke every older plugin, so the compatible range starts at 4; APIs 5 and 6
// only added (fabrics; cloth contact), so the test plugins, built for 4 against the SDK only
// (telar_sdk), load.
TEST(PluginApi, ThePluginsOfTheSdkApiLoad) {
    EXPECT_EQ(kPluginCompatVersion, 4);
    EXPECT_EQ(kPluginApiVersion, 6);
    for (const char* id : {"test-push", "test-wind"}) {
        const PluginInfo* p = testRegistry().info("force", id);
        ASSERT_NE(p, nullptr) << id;
        EXPECT_EQ(p->apiVersion, 4);
        EXPECT_NE(testRegistry().force(id), nullptr);
    }
}

// Identity is the metadata's alone: the name and its translations come from the JSON.
TEST(PluginApi, TheNameComesFromTheMetadataInTheLocaleLanguage) {
    const PluginInfo* cloth = testRegistry().info("scene", "test-cloth");
    ASSERT_NE(cloth, nullptr);
    EXPECT_EQ(cloth->name, "Test cloth");
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
    EXPECT_EQ(cloth->displayName(), "Tela de prueba");
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    EXPECT_EQ(cloth->displayName(), "Test cloth");
    // No translation for German: the metadata's own text.
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    EXPECT_EQ(cloth->displayName(), "Test cloth");
    EXPECT_EQ(testRegistry().displayName("scene", "no-such-scene"), "no-such-scene");
    QLocale::setDefault(before);
}

TEST_F(BrokenPlugins, KindNotMatchingTheInterfaceIsRefused) {
    EXPECT_TRUE(reasonMentions(reg, "broken_kind_mismatch", {"kind", "scene", "force"}));
}

TEST_F(BrokenPlugins, MissingSymbolIsRefusedWithTheLoaderMessage) {
    EXPECT_TRUE(reasonMentions(reg, "broken_missing_symbol",
                               {"cannot load", "telar_test_function_that_is_never_defined"}));
    EXPECT_EQ(reg.force("test-missing-symbol"), nullptr);
}

TEST_F(BrokenPlugins, DuplicateIdFirstWins) {
    ASSERT_NE(reg.force("test-dup"), nullptr);
    EXPECT_TRUE(reg.info("force", "test-dup")->file.contains("broken_dup_a"));
    EXPECT_TRUE(reasonMentions(reg, "broken_dup_b", {"duplicate", "test-dup", "broken_dup_a"}));
    EXPECT_EQ(failureFor(reg, "broken_dup_a"), nullptr);
}

TEST_F(BrokenPlugins, NonPluginLibraryAndTextFileAreRefused) {
    EXPECT_TRUE(reasonMentions(reg, "broken_not_a_plugin", {"not a Qt plugin"}));
    EXPECT_TRUE(reasonMentions(reg, "text_named.so", {"not a Qt plugin"}));
}

TEST_F(BrokenPlugins, NonLibraryFilesAreIgnoredAndEveryOtherFileIsAccountedFor) {
    EXPECT_EQ(failureFor(reg, "README.txt"), nullptr);
    // 8 refused (7 broken files and the second of the two duplicates; the first loaded):
    // scanning went on past every failure.
    EXPECT_EQ(reg.failures().size(), 8);
    EXPECT_EQ(reg.forces().size(), 1);
    for (const PluginFailure& f : reg.failures()) {
        EXPECT_FALSE(f.reason.isEmpty()) << f.file.toStdString();
        EXPECT_FALSE(f.reason.contains('\n')) << f.reason.toStdString();
    }
}

TEST(PluginRegistry, GoodAndBrokenTogether) {
    PluginRegistry reg;
    reg.scanFolder(QStringLiteral(TELAR_TEST_BROKEN_DIR));
    reg.scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    EXPECT_EQ(reg.scenes().size(), 1);
    EXPECT_EQ(reg.forces().size(), 3);
    EXPECT_EQ(reg.failures().size(), 8);
}
