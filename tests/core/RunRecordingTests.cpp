// Recording a Runner: determinism (same scene + same actions = same bytes), re-simulation
// from the recording's own description and actions, and telar-cli run --record/info/export.
#include "TestSupport.h"

#include "plugin/PluginRegistry.h"
#include "recording/RecordingReader.h"
#include "recording/RunRecorder.h"
#include "runner/RunScene.h"
#include "runner/Runner.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace telar;
using telar::test::testRegistry;

namespace {

SceneDescription testScene() {
    SceneDescription d;
    QString e;
    const Result<SceneDescription> made = makeDefaultDescription(testRegistry(), "test-cloth");
    if (made)
        d = *made;
    EXPECT_TRUE(made.into(&e)) << e.toStdString();
    return d;
}

/// Runs the test scene for `duration` s with a release at 0.3 s and a lift held from 0.1
/// to 0.2 s, recording at `fps` into memory.
QByteArray recordRun(double duration, double fps) {
    Runner runner(testRegistry());
    QString e;
    EXPECT_TRUE(runner.load(testScene()).into(&e)) << e.toStdString();
    EXPECT_TRUE(runner.scheduleAction(0.1, "hold-lift", true).into(&e));
    EXPECT_TRUE(runner.scheduleAction(0.2, "hold-lift", false).into(&e));
    EXPECT_TRUE(runner.scheduleAction(0.3, "release", true).into(&e));
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    RunRecorder rec;
    EXPECT_TRUE(rec.start(runner, testRegistry(), &buf, fps).into(&e)) << e.toStdString();
    runScene(runner, duration, [&](const Runner& r) { EXPECT_TRUE(rec.afterStep(r)); });
    EXPECT_TRUE(rec.finish(runner).into(&e)) << e.toStdString();
    return bytes;
}

QString cli() {
    return QStringLiteral(TELAR_CLI_PATH);
}

struct CliRun {
    int code = -1;
    QProcess::ExitStatus status = QProcess::CrashExit;
    QString out, err;
};

CliRun runCli(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("TELAR_PLUGIN_PATH", QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    p.setProcessEnvironment(env);
    p.start(cli(), args);
    p.waitForFinished(120000);
    return {p.exitCode(), p.exitStatus(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

} // namespace

TEST(RunRecording, SameSceneAndActionsGiveByteIdenticalRecordings) {
    const QByteArray a = recordRun(0.6, 30.0), b = recordRun(0.6, 30.0);
    EXPECT_GT(a.size(), 1000);
    EXPECT_EQ(a, b);
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(a));
    EXPECT_EQ(r.frameCount(), 19u); // t = 0, 1/30, ..., 18/30 = 0.6
    EXPECT_NEAR(r.lastTime(), 0.6, 1e-9);
    EXPECT_EQ(r.info().sceneId, "test-cloth");
    EXPECT_EQ(r.info().cloths.size(), 1u);
    EXPECT_EQ(r.info().cloths[0].vertexCount, 30u); // 6 x 5 default grid
    ASSERT_EQ(r.actions().size(), 3u);
    EXPECT_EQ(r.actions()[0].id, "hold-lift");
    EXPECT_NEAR(r.actions()[0].time, 0.1, 1e-9);
    EXPECT_FALSE(r.actions()[1].on);
    EXPECT_EQ(r.actions()[2].id, "release");
    // The released cloth falls: its lowest point at the end is below the start.
    FrameSnapshot first, last;
    ASSERT_TRUE(r.readFrame(0, &first));
    ASSERT_TRUE(r.readFrame(18, &last));
    auto lowest = [](const FrameSnapshot& f) {
        float y = 1e9f;
        for (std::size_t i = 1; i < f.cloths[0].positions.size(); i += 3)
            y = std::min(y, f.cloths[0].positions[i]);
        return y;
    };
    EXPECT_LT(lowest(last), lowest(first) - 0.05f);
}

TEST(RunRecording, ResimulatingFromTheRecordingGivesTheSameBytes) {
    const QByteArray original = recordRun(0.5, 20.0);
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(original, "orig.telarrec"));
    QByteArray again;
    QBuffer buf(&again);
    buf.open(QIODevice::WriteOnly);
    QString e;
    ASSERT_TRUE(RunRecorder::resimulate(r, testRegistry(), &buf).into(&e)) << e.toStdString();
    EXPECT_EQ(again.size(), original.size());
    EXPECT_EQ(again, original);
}

TEST(RunRecording, CliRecordsInfosAndExports) {
    QTemporaryDir tmp;
    const QString rec = tmp.filePath("run.telarrec");
    CliRun run = runCli({"run", "test-cloth", "--duration", "0.5", "--fps", "20", "--record", rec,
                         "--action", "0.25:release"});
    ASSERT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_TRUE(run.out.contains("recorded 11 frames")) << run.out.toStdString();
    EXPECT_TRUE(QDir(tmp.path()).entryList({QStringLiteral("*.part")}).isEmpty());

    CliRun info = runCli({"info", rec, "--json"});
    ASSERT_EQ(info.code, 0) << info.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(info.out.toUtf8()).object();
    EXPECT_EQ(o["scene"].toString(), "test-cloth");
    EXPECT_EQ(o["frames"].toInt(), 11);
    EXPECT_EQ(o["fps"].toDouble(), 20.0);
    EXPECT_NEAR(o["duration"].toDouble(), 0.5, 1e-9);
    EXPECT_TRUE(o["damage"].isNull());
    EXPECT_EQ(o["description"].toObject()["format"].toString(), "telar-scene");

    CliRun text = runCli({"info", rec});
    ASSERT_EQ(text.code, 0);
    EXPECT_TRUE(text.out.contains("frames: 11 at 20 fps")) << text.out.toStdString();
    EXPECT_TRUE(text.out.contains("damage: none"));

    const QString out = tmp.filePath("export");
    CliRun ex = runCli({"export", rec, "--format", "obj-pc2", "-o", out});
    ASSERT_EQ(ex.code, 0) << ex.err.toStdString();
    // The OBJ's material beside it (an untextured test cloth: no texture to copy).
    EXPECT_EQ(QDir(out).entryList(QDir::Files),
              QStringList({"cloth.mtl", "cloth.obj", "cloth.pc2"}));
    EXPECT_EQ(QFileInfo(out + "/cloth.pc2").size(), 32 + 11 * 30 * 12);

    // mp4 goes through the desktop renderer; an existing folder as its output is refused.
    CliRun mp4 = runCli({"export", rec, "--format", "mp4", "-o", out});
    EXPECT_EQ(mp4.code, 2);
    EXPECT_TRUE(mp4.err.contains("is a folder") || mp4.err.contains("display") ||
                mp4.err.contains("telar"))
        << mp4.err.toStdString();
}

TEST(RunRecording, CliRefusesBadRecordingsWithExitTwo) {
    QTemporaryDir tmp;
    const QString rec = tmp.filePath("run.telarrec");
    ASSERT_EQ(runCli({"run", "test-cloth", "--duration", "0.3", "--record", rec}).code, 0);
    QFile f(rec);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray good = f.readAll();
    f.close();
    auto write = [&](const QString& name, const QByteArray& b) {
        QFile o(tmp.filePath(name));
        EXPECT_TRUE(o.open(QIODevice::WriteOnly));
        o.write(b);
        return o.fileName();
    };
    for (const auto& [name, bytes] :
         std::vector<std::pair<QString, QByteArray>>{{"empty.telarrec", QByteArray()},
                                                     {"text.telarrec", "hello"},
                                                     {"head.telarrec", good.left(40)}}) {
        const QString path = write(name, bytes);
        for (const QStringList& args :
             {QStringList{"info", path},
              QStringList{"export", path, "--format", "obj-pc2", "-o", tmp.filePath("x")}}) {
            CliRun r = runCli(args);
            EXPECT_EQ(r.status, QProcess::NormalExit) << name.toStdString();
            EXPECT_EQ(r.code, 2) << name.toStdString();
            EXPECT_EQ(r.err.trimmed().count('\n'), 0) << r.err.toStdString();
            EXPECT_TRUE(r.err.contains(name)) << r.err.toStdString();
        }
    }
    EXPECT_FALSE(QDir(tmp.filePath("x")).exists());
    // A damaged but usable file: info says so, exit 0.
    const QString cut = write("cut.telarrec", good.left(good.size() - 100));
    CliRun r = runCli({"info", cut});
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(r.out.contains("cut off")) << r.out.toStdString();
}

// Every real scene plugin of this build: record 0.3 s from its defaults, re-simulate the
// recording from its own description, compare bytes.
TEST(RunRecording, EveryBuiltSceneResimulatesToTheSameBytes) {
    PluginRegistry reg;
    reg.scanFolder(QStringLiteral(TELAR_PLUGIN_BUILD_DIR));
    if (reg.scenes().isEmpty())
        FAIL() << "no scene plugins in " << TELAR_PLUGIN_BUILD_DIR;
    for (const PluginInfo& s : reg.scenes()) {
        SCOPED_TRACE(s.id.toStdString());
        SceneDescription d;
        QString e;
        const Result<SceneDescription> made = makeDefaultDescription(reg, s.id);
        if (made)
            d = *made;
        ASSERT_TRUE(made.into(&e)) << e.toStdString();
        Runner runner(reg);
        ASSERT_TRUE(runner.load(d).into(&e)) << e.toStdString();
        QByteArray original;
        QBuffer buf(&original);
        buf.open(QIODevice::WriteOnly);
        RunRecorder rec;
        ASSERT_TRUE(rec.start(runner, reg, &buf, 30.0).into(&e)) << e.toStdString();
        runScene(runner, 0.3, [&](const Runner& r) { rec.afterStep(r); });
        ASSERT_TRUE(rec.finish(runner).into(&e)) << e.toStdString();
        RecordingReader r;
        ASSERT_TRUE(r.openBytes(original, s.id + ".telarrec")) << r.error().toStdString();
        EXPECT_EQ(r.frameCount(), 10u);
        QByteArray again;
        QBuffer buf2(&again);
        buf2.open(QIODevice::WriteOnly);
        ASSERT_TRUE(RunRecorder::resimulate(r, reg, &buf2).into(&e)) << e.toStdString();
        EXPECT_TRUE(again == original) << again.size() << " vs " << original.size() << " bytes";
    }
}

// A recording stores the scene description, solver knobs included: an xpbd run with
// non-default knobs re-simulates to the same bytes, and differs from the default knobs.
TEST(RunRecording, XpbdKnobsAreRecordedAndResimulated) {
    auto record = [](const SceneDescription& d) {
        Runner runner(testRegistry());
        QString e;
        EXPECT_TRUE(runner.load(d).into(&e)) << e.toStdString();
        EXPECT_TRUE(runner.scheduleAction(0.2, "release", true).into(&e));
        QByteArray bytes;
        QBuffer buf(&bytes);
        buf.open(QIODevice::WriteOnly);
        RunRecorder rec;
        EXPECT_TRUE(rec.start(runner, testRegistry(), &buf, 20.0).into(&e)) << e.toStdString();
        runScene(runner, 0.4, [&](const Runner& r) { EXPECT_TRUE(rec.afterStep(r)); });
        EXPECT_TRUE(rec.finish(runner).into(&e)) << e.toStdString();
        return bytes;
    };
    SceneDescription d = testScene();
    d.simulation.integrator = QStringLiteral("xpbd");
    const QByteArray defaultKnobs = record(d);
    d.simulation.solverSubsteps = 3;
    d.simulation.solverIterations = 2;
    d.simulation.longRange = false;
    d.simulation.strainLimit = 0.05;
    const QByteArray original = record(d);
    EXPECT_NE(original, defaultKnobs);

    RecordingReader r;
    ASSERT_TRUE(r.openBytes(original, "xpbd.telarrec")) << r.error().toStdString();
    const QJsonObject sim =
        QJsonDocument::fromJson(r.info().sceneDescription).object()["simulation"].toObject();
    EXPECT_EQ(sim["integrator"].toString(), "xpbd");
    EXPECT_EQ(sim["solverSubsteps"].toInt(), 3);
    EXPECT_EQ(sim["solverIterations"].toInt(), 2);
    EXPECT_EQ(sim["longRange"], QJsonValue(false));
    EXPECT_EQ(sim["strainLimit"].toDouble(), 0.05);
    QByteArray again;
    QBuffer buf(&again);
    buf.open(QIODevice::WriteOnly);
    QString e;
    ASSERT_TRUE(RunRecorder::resimulate(r, testRegistry(), &buf).into(&e)) << e.toStdString();
    EXPECT_EQ(again.size(), original.size());
    EXPECT_TRUE(again == original);
}

// The cloth contact switches are part of the recorded description: a run with them on
// re-simulates with them on, to the same bytes.
TEST(RunRecording, ClothContactIsRecordedAndResimulated) {
    SceneDescription d = testScene();
    d.simulation.selfCollision = true;
    d.simulation.clothCollision = true;
    Runner runner(testRegistry());
    QString e;
    ASSERT_TRUE(runner.load(d).into(&e)) << e.toStdString();
    ASSERT_TRUE(runner.world().clothContactSettings().self);
    ASSERT_TRUE(runner.scheduleAction(0.1, "release", true).into(&e)) << e.toStdString();
    QByteArray original;
    QBuffer buf(&original);
    buf.open(QIODevice::WriteOnly);
    RunRecorder rec;
    ASSERT_TRUE(rec.start(runner, testRegistry(), &buf, 20.0).into(&e)) << e.toStdString();
    runScene(runner, 0.3, [&](const Runner& r) { EXPECT_TRUE(rec.afterStep(r)); });
    ASSERT_TRUE(rec.finish(runner).into(&e)) << e.toStdString();

    RecordingReader r;
    ASSERT_TRUE(r.openBytes(original, "contact.telarrec")) << r.error().toStdString();
    const QJsonObject sim =
        QJsonDocument::fromJson(r.info().sceneDescription).object()["simulation"].toObject();
    EXPECT_EQ(sim["selfCollision"], QJsonValue(true));
    EXPECT_EQ(sim["clothCollision"], QJsonValue(true));
    QByteArray again;
    QBuffer buf2(&again);
    buf2.open(QIODevice::WriteOnly);
    ASSERT_TRUE(RunRecorder::resimulate(r, testRegistry(), &buf2).into(&e)) << e.toStdString();
    EXPECT_TRUE(again == original) << again.size() << " vs " << original.size() << " bytes";
}
