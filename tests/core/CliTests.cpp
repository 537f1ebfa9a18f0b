// telar-cli plugins / schema / new / run against the test plugins: output and exit codes
// (0 done, 2 bad input with one line naming it, 3 unhealthy).
#include "CliSupport.h"
#include "TestSupport.h"

#include "recording/RecordingReader.h"
#include "scene/SceneFile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using telar::test::testRegistry;

namespace {

using Result = telar::test::CliRun;

Result cli(const QStringList& args) {
    return telar::test::runCli(args);
}

/// Exit 2 with exactly one line on stderr that mentions every word.
void expectBadInput(const QStringList& args, const QStringList& words) {
    const Result r = cli(args);
    SCOPED_TRACE(args.join(' ').toStdString());
    EXPECT_EQ(r.code, 2) << r.err.toStdString();
    const QString err = QString::fromUtf8(r.err).trimmed();
    EXPECT_EQ(err.count('\n'), 0) << err.toStdString();
    for (const QString& w : words)
        EXPECT_TRUE(err.contains(w)) << err.toStdString() << " should mention " << w.toStdString();
}

} // namespace

TEST(Cli, PluginsListsTheTestPlugins) {
    const Result r = cli({"plugins", "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    QStringList scenes;
    for (const QJsonValue& v : o["scenes"].toArray())
        scenes << v["id"].toString();
    EXPECT_TRUE(scenes.contains("test-cloth"));
    EXPECT_TRUE(o["failures"].isArray());
    const Result t = cli({"plugins"});
    EXPECT_EQ(t.code, 0);
    EXPECT_TRUE(t.out.contains("test-wind"));
}

TEST(Cli, PluginsListsFailuresWithReasons) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("TELAR_PLUGIN_PATH", TELAR_TEST_BROKEN_DIR);
    p.setProcessEnvironment(env);
    p.start(TELAR_CLI_PATH, {"plugins", "--json"});
    ASSERT_TRUE(p.waitForFinished(60000));
    EXPECT_EQ(p.exitCode(), 0);
    const QJsonObject o = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    bool sawApi = false;
    for (const QJsonValue& v : o["failures"].toArray())
        if (v["file"].toString().contains("broken_wrong_api"))
            sawApi = v["reason"].toString().contains("API version");
    EXPECT_TRUE(sawApi);
}

TEST(Cli, SchemaOfASceneHasActionsForcesAndSimulation) {
    const Result r = cli({"schema", "test-cloth", "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o["id"].toString(), "test-cloth");
    EXPECT_EQ(o["parameters"].toArray().size(), 12);
    EXPECT_EQ(o["actions"][0]["id"].toString(), "release");
    EXPECT_EQ(o["actions"][0]["kind"].toString(), "press");
    EXPECT_EQ(o["actions"][1]["kind"].toString(), "hold");
    EXPECT_EQ(o["actions"][0]["defaultKey"].toString(), "Space");
    EXPECT_EQ(o["defaultForces"][1]["id"].toString(), "test-wind");
    EXPECT_EQ(o["simulation"]["substeps"].toInt(), 2);
    const Result f = cli({"schema", "test-push"});
    EXPECT_EQ(f.code, 0);
    EXPECT_TRUE(f.out.contains("acceleration"));
}

TEST(Cli, NewWritesAReadableSceneFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath("n.telar");
    const Result r = cli({"new", "test-cloth", "-o", path});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const auto read = telar::SceneFile::read(path, testRegistry());
    ASSERT_TRUE(read.ok()) << read.error().toStdString();
    EXPECT_EQ(read->description.values["width"].toInt(), 6);
    EXPECT_EQ(read->description.forces.size(), 2);
}

TEST(Cli, TheFlagsStartCalmAndToggleWindCallsTheWind) {
    // Issue 17 point 4: the five flags start calm (hanging), so the first toggle turns the
    // wind on and they fly out: their centres rise.
    const Result calm = cli({"run", "flags", "--duration", "4", "--json"});
    if (calm.code != 0 && calm.err.contains("flags"))
        GTEST_SKIP() << "flags scene plugin not found: " << calm.err.toStdString();
    ASSERT_EQ(calm.code, 0) << calm.err.toStdString();
    const Result windy =
        cli({"run", "flags", "--duration", "4", "--json", "--action", "0.1:toggle-wind"});
    ASSERT_EQ(windy.code, 0) << windy.err.toStdString();
    auto meanHeight = [](const QJsonObject& o) {
        const QJsonArray cloths = o["cloths"].toArray();
        double sum = 0;
        for (const QJsonValue& c : cloths)
            sum += c["centroid"][1].toDouble();
        return cloths.isEmpty() ? 0.0 : sum / double(cloths.size());
    };
    const double hanging = meanHeight(calm.json());
    const double flying = meanHeight(windy.json());
    EXPECT_EQ(calm.json()["cloths"].toArray().size(), 5);
    EXPECT_GT(flying, hanging + 0.1)
        << "calm: centres at " << hanging << " m, with the wind " << flying << " m";
}

TEST(Cli, RunCountsIntersectionsPerPairOfCloths) {
    // Issue 15 point 2: one cloth falling freely never passes through itself; the JSON has
    // the count at the end, the most at any 1/60 s, and one entry for the cloth with itself.
    const Result r = cli({"run", "test-cloth", "--duration", "0.5", "--json", "--action",
                          "0.1:release", "--set", "scene.width=8"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    ASSERT_TRUE(o.contains("intersections"));
    ASSERT_TRUE(o.contains("peakIntersections"));
    EXPECT_EQ(o["intersections"].toInt(), 0);
    EXPECT_EQ(o["peakIntersections"].toInt(), 0);
    const QJsonArray pairs = o["clothPairs"].toArray();
    ASSERT_EQ(pairs.size(), 1);
    EXPECT_EQ(pairs[0]["a"].toString(), pairs[0]["b"].toString());
    EXPECT_EQ(pairs[0]["intersections"].toInt(), 0);
}

TEST(Cli, RunPrintsTheSummary) {
    const Result r = cli({"run", "test-cloth", "--duration", "0.5", "--json", "--action",
                          "0.2:release", "--set", "scene.width=8", "--set", "simulation.dt=0.01"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o["particles"].toInt(), 40);
    EXPECT_EQ(o["steps"].toInt(), 50);
    EXPECT_EQ(o["physicsSteps"].toInt(), 100);
    EXPECT_NEAR(o["simulated"].toDouble(), 0.5, 1e-9);
    EXPECT_TRUE(o["healthy"].toBool());
    // Released at 0.2 s: the whole cloth fell about g (0.3 s)² / 2 ≈ 0.44 m below its pins.
    EXPECT_LT(o["highestY"].toDouble(), 2.0 - 0.3);
    EXPECT_EQ(o["cloths"].toArray().size(), 1);
    EXPECT_EQ(o["cloths"][0]["centroid"].toArray().size(), 3);
    const Result t = cli({"run", "test-cloth", "--duration", "0.05"});
    ASSERT_EQ(t.code, 0);
    for (const char* w : {"particles", "steps/s", "lowest y", "highest y", "largest strain",
                          "kinetic energy", "deepest penetration", "healthy", "centroid"})
        EXPECT_TRUE(t.out.contains(w)) << w;
}

TEST(Cli, RunSetsTheClothContactSwitches) {
    // Accepted, and what the run used (its recording's description) has them.
    QTemporaryDir dir;
    const QString rec = dir.filePath("contact.telarrec");
    const Result r = cli({"run", "test-cloth", "--duration", "0.1", "--json", "--set",
                          "simulation.selfCollision=on", "--set", "simulation.clothCollision=off",
                          "--record", rec, "--fps", "20"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.json()["healthy"].toBool());
    QFile f(rec);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    telar::RecordingReader reader;
    ASSERT_TRUE(reader.openBytes(f.readAll(), "contact.telarrec")) << reader.error().toStdString();
    const QJsonObject sim =
        QJsonDocument::fromJson(reader.info().sceneDescription).object()["simulation"].toObject();
    EXPECT_EQ(sim["selfCollision"], QJsonValue(true));
    EXPECT_EQ(sim["clothCollision"], QJsonValue(false));
    expectBadInput({"run", "test-cloth", "--set", "simulation.selfCollision=maybe"},
                   {"simulation.selfCollision", "maybe", "true or false"});
}

TEST(Cli, RunAFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath("r.telar");
    ASSERT_EQ(cli({"new", "test-cloth", "-o", path}).code, 0);
    const Result r = cli({"run", path, "--duration", "0.1", "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["steps"].toInt(), 20);
}

TEST(Cli, BadInputExitsWithTwo) {
    QTemporaryDir dir;
    const QString broken = dir.filePath("broken.telar");
    QFile f(broken);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"telar-scene\",\n \"version\": \"1.0\" \"scene\": {}}");
    f.close();
    expectBadInput({"run", "no-such-scene"}, {"no-such-scene", "test-cloth"});
    expectBadInput({"run", "test-cloth", "--action", "1:jump"}, {"jump", "release"});
    expectBadInput({"run", "test-cloth", "--action", "soon:release"}, {"soon"});
    expectBadInput({"run", "test-cloth", "--action", "1:release:maybe"}, {"maybe", "on or off"});
    expectBadInput({"run", "test-cloth", "--set", "scene.width=999"}, {"scene.width", "64"});
    expectBadInput({"run", "test-cloth", "--set", "scene.nope=1"}, {"scene.nope", "width"});
    expectBadInput({"run", "test-cloth", "--set", "force.0.strength=abc"},
                   {"force.0.strength", "abc", "not a number"});
    expectBadInput({"run", "test-cloth", "--set", "force.5.strength=1"}, {"force.5", "test-push"});
    expectBadInput({"run", "test-cloth", "--set", "simulation.integrator=magic"}, {"magic", "rk4"});
    expectBadInput({"run", "test-cloth", "--set", "width"}, {"KEY=VALUE"});
    expectBadInput({"run", "test-cloth", "--duration", "-1"}, {"--duration"});
    expectBadInput(
        {"run", "test-cloth", "--duration", "0.1", "--record", "/nonexistent/dir/x.telarrec"},
        {"--record", "x.telarrec"});
    expectBadInput({"run", broken}, {"broken.telar:2:", "expected ','"});
    expectBadInput({"run", dir.filePath("missing.telar")}, {"missing.telar"});
    expectBadInput({"run"}, {"scene"});
    expectBadInput({"schema", "nope"}, {"nope", "test-cloth", "test-wind"});
    expectBadInput({"new", "test-cloth"}, {"-o"});
    expectBadInput({"new", "nope", "-o", dir.filePath("x.telar")}, {"nope", "test-cloth"});
    expectBadInput({"new", "test-cloth", "-o", "/nonexistent/dir/x.telar"}, {"/nonexistent"});
    expectBadInput({"plugins", "--what"}, {"--what"});
}

TEST(Cli, UnhealthyExitsWithThreeAndTheTime) {
    const Result r =
        cli({"run", "test-cloth", "--set", "scene.pinTop=false", "--set", "force.1.enabled=false",
             "--set", "force.0.acceleration=0,-1e7,0", "--duration", "1"});
    EXPECT_EQ(r.code, 3);
    EXPECT_TRUE(r.err.contains("t = 0.0025 s")) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("healthy              no")) << r.out.toStdString();
}
