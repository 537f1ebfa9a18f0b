// The timeline: a run recorded in the app, saved and reopened, shows at a scrubbed time
// the positions the simulation had then; branching restores the recorded state; a
// cancelled export leaves nothing; the language switch puts the menus in Spanish and every
// string has a finished Spanish translation.
#include "AppTestSupport.h"
#include "ClothMesh.h"
#include "DiagnosticsDock.h"
#include "Document.h"
#include "ExportDialog.h"
#include "Language.h"
#include "MainWindow.h"
#include "PlaybackController.h"
#include "RecordingExport.h"
#include "RecordingScene.h"
#include "RecordingSession.h"
#include "SimulationController.h"
#include "TextureCheck.h"
#include "TimelineDock.h"

#include "physics/World.h"
#include "plugin/PluginRegistry.h"
#include "recording/RecordingReader.h"
#include "recording/RunRecorder.h"
#include "runner/Runner.h"

#include <QComboBox>
#include <QGroupBox>
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QThread>
#include <QTimer>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenuBar>
#include <QSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QXmlStreamReader>

#include <cmath>
#include <sys/stat.h>

using namespace telar;
using namespace telar::desktop;

namespace {
using telar::test::registry;

double maxDiff(const std::vector<float>& a, const Runner& r, std::size_t cloth) {
    const physics::Cloth& c = r.world().cloths()[cloth];
    const auto& x = r.world().state().x;
    double worst = 0.0;
    for (std::size_t k = 0; k < c.count(); ++k)
        for (int d = 0; d < 3; ++d)
            worst = std::max(worst, std::abs(double(a[k * 3 + d]) - x[c.first + k][d]));
    return worst;
}

class TimelineTest : public ::testing::Test {
protected:
    void SetUp() override {
        TELAR_REQUIRE_SCENES("flag");
        window = std::make_unique<MainWindow>(registry());
        window->setPlaying(false);
        SceneDescription d;
        QString error;
        const Result<SceneDescription> made =
            makeDefaultDescription(registry(), QStringLiteral("flag"));
        if (made)
            d = *made;
        ASSERT_TRUE(made.into(&error));
        window->startWith(d);
        window->timeline()->askDiscardRecordings = [](int) { return true; };
    }
    void TearDown() override {
        if (window) {
            window->document()->undoStack()->setClean();
            window->close();
        }
    }
    /// Steps the live simulation n times (the recording hook runs after each) and waits.
    void steps(int n) {
        for (int i = 0; i < n; ++i)
            window->simulation()->step();
        window->simulation()->withRunner([](Runner&) {});
    }
    std::unique_ptr<MainWindow> window;
    QTemporaryDir dir;
};
} // namespace

TEST_F(TimelineTest, RecordSaveReopenScrubGivesTheSimulatedPositions) {
    TimelineDock* tl = window->timeline();
    ASSERT_TRUE(tl->startRecording());
    steps(400);
    const std::uint64_t live = window->simulation()->totalSteps();
    ASSERT_TRUE(tl->stopRecording());
    ASSERT_TRUE(tl->inPlayback());
    const QString saved = dir.filePath(QStringLiteral("run.telarrec"));
    ASSERT_TRUE(tl->saveRecordingAs(saved));
    ASSERT_TRUE(QFileInfo::exists(saved));
    EXPECT_TRUE(QDir(dir.path()).entryList({QStringLiteral("*.part")}).isEmpty());
    tl->goLive();
    EXPECT_FALSE(tl->inPlayback());

    ASSERT_TRUE(tl->openRecording(saved));
    PlaybackController* pb = tl->playback();
    RecordingReader rec;
    ASSERT_TRUE(rec.open(saved));
    EXPECT_GE(rec.frameCount(), 10u) << live << " steps";
    pb->seek(0.25);
    const std::uint64_t k = rec.frameAt(0.25);
    EXPECT_EQ(pb->frameIndex(), k);
    FrameSnapshot expected;
    ASSERT_TRUE(rec.readFrame(k, &expected));
    ASSERT_TRUE(pb->frame());
    ASSERT_EQ(pb->frame()->cloths.size(), expected.cloths.size());
    EXPECT_EQ(pb->frame()->cloths[0].positions, expected.cloths[0].positions);
    EXPECT_DOUBLE_EQ(pb->frame()->time, expected.time);

    // ...and those are the positions the simulation had at that time.
    Runner r(registry());
    QString error;
    ASSERT_TRUE(r.load(window->document()->description()).into(&error)) << error.toStdString();
    r.advanceTo(expected.time);
    EXPECT_DOUBLE_EQ(r.time(), expected.time);
    EXPECT_LT(maxDiff(expected.cloths[0].positions, r, 0), 1e-6);
    // The diagnostics plot the whole recording (kinetic energy, strain), one point a frame.
    EXPECT_EQ(std::uint64_t(window->diagnostics()->pointCount(0)), rec.frameCount());
    EXPECT_EQ(std::uint64_t(window->diagnostics()->pointCount(1)), rec.frameCount());
    if (qEnvironmentVariableIsSet("TELAR_SHOT_DIR")) { // to look at it
        window->diagnostics()->show();
        window->diagnostics()->raise();
        window->resize(1280, 800);
        window->diagnostics()->grab().save(qEnvironmentVariable("TELAR_SHOT_DIR") +
                                           QStringLiteral("/diagnostics.png"));
    }
    // The slider and labels follow.
    EXPECT_EQ(std::uint64_t(tl->findChild<QSlider*>(QStringLiteral("timelineSlider"))->value()), k);
}

TEST_F(TimelineTest, BranchRestoresTheRecordedStateAndRecordsFromThere) {
    TimelineDock* tl = window->timeline();
    ASSERT_TRUE(tl->startRecording());
    steps(300);
    ASSERT_TRUE(tl->stopRecording());
    const QString path = tl->playback()->path();
    RecordingReader rec;
    ASSERT_TRUE(rec.open(path));
    const std::uint64_t k = rec.frameCount() / 2;
    tl->playback()->seekFrame(k);
    FrameSnapshot frame;
    ASSERT_TRUE(rec.readFrame(k, &frame));

    // The reference: an independent run to the frame's time (positions AND velocities).
    Runner ref(registry());
    QString error;
    ASSERT_TRUE(ref.load(window->document()->description()).into(&error));
    ref.advanceTo(frame.time);

    ASSERT_TRUE(tl->resumeHere(false, false));
    EXPECT_FALSE(tl->inPlayback());
    double dx = 0, dv = 0, t = 0;
    window->simulation()->withRunner([&](Runner& r) {
        t = r.time();
        const auto& x = r.world().state().x;
        const auto& v = r.world().state().v;
        const auto& rx = ref.world().state().x;
        const auto& rv = ref.world().state().v;
        ASSERT_EQ(x.size(), rx.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            dx = std::max(dx, (x[i] - rx[i]).norm());
            dv = std::max(dv, (v[i] - rv[i]).norm());
        }
    });
    EXPECT_DOUBLE_EQ(t, frame.time);
    EXPECT_LT(dx, 1e-12);
    EXPECT_LT(dv, 1e-12);
    // The recorded positions of frame k agree with the restored state to float rounding.
    EXPECT_LT(maxDiff(frame.cloths[0].positions, ref, 0), 1e-5);
}

TEST_F(TimelineTest, ResumeHereKeepsTheRecordingAndAnswersWhileItReSimulates) {
    TimelineDock* tl = window->timeline();
    ASSERT_TRUE(tl->startRecording());
    steps(900);
    ASSERT_TRUE(tl->stopRecording());
    const QString original = tl->playback()->path();
    const std::uint64_t originalFrames = tl->playback()->frameCount();
    ASSERT_GT(originalFrames, 10u);
    tl->playback()->seekFrame(originalFrames - 2);

    // While the branch re-simulates, the GUI thread runs timers, and a second click does
    // nothing.
    int ticks = 0, secondClicks = 0, secondAccepted = 0;
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, [&] {
        ++ticks;
        if (tl->isBranching()) {
            ++secondClicks;
            secondAccepted += tl->resumeHere() ? 1 : 0;
        }
    });
    timer.start(1);
    ASSERT_TRUE(tl->resumeHere(true, false));
    timer.stop();
    EXPECT_GT(ticks, 0) << "the window answered during the re-simulation";
    EXPECT_GT(secondClicks, 0);
    EXPECT_EQ(secondAccepted, 0) << "repeated clicks are ignored";
    EXPECT_FALSE(tl->inPlayback());
    ASSERT_TRUE(tl->recorder()->isRecording());
    steps(60);
    ASSERT_TRUE(tl->stopRecording());

    // The recording branched from is still there, listed as the new one's parent.
    EXPECT_TRUE(QFileInfo::exists(original));
    const auto& list = tl->recorder()->recordings();
    ASSERT_EQ(list.size(), 2);
    EXPECT_EQ(list[0].path, original);
    EXPECT_EQ(list[0].frames, originalFrames);
    EXPECT_EQ(list[1].parent, list[0].number);
    EXPECT_NE(list[1].path, original);
    auto* combo = tl->findChild<QComboBox*>(QStringLiteral("timelineRecordings"));
    ASSERT_NE(combo, nullptr);
    ASSERT_EQ(combo->count(), 2);
    EXPECT_TRUE(combo->itemText(1).contains(QStringLiteral("from 1")))
        << combo->itemText(1).toStdString();
    // Choosing it in the list shows it again, whole.
    const int first = combo->findData(original);
    ASSERT_GE(first, 0);
    combo->setCurrentIndex(first);
    Q_EMIT combo->activated(first);
    EXPECT_EQ(tl->playback()->path(), original);
    EXPECT_EQ(tl->playback()->frameCount(), originalFrames);
}

TEST_F(TimelineTest, StopAsksNothingAndClosingAsksAboutUnsavedRecordings) {
    TimelineDock* tl = window->timeline();
    int modals = 0;
    QTimer watch; // any modal dialog opened by Stop would block here: count and close it
    QObject::connect(&watch, &QTimer::timeout, [&] {
        if (QWidget* m = QApplication::activeModalWidget()) {
            ++modals;
            m->close();
        }
    });
    watch.start(20);
    ASSERT_TRUE(tl->startRecording());
    steps(200);
    QTimer::singleShot(0, [] {}); // let the watch run inside any nested loop
    ASSERT_TRUE(tl->stopRecording());
    QCoreApplication::processEvents();
    EXPECT_EQ(modals, 0) << "no question after Stop";
    EXPECT_TRUE(tl->inPlayback());

    int asked = 0, unsavedAsked = 0;
    tl->askDiscardRecordings = [&](int unsaved) {
        ++asked;
        unsavedAsked = unsaved;
        return false; // keep the window
    };
    EXPECT_FALSE(window->close());
    EXPECT_EQ(asked, 1);
    EXPECT_EQ(unsavedAsked, 1);
    ASSERT_TRUE(tl->saveRecordingAs(dir.filePath(QStringLiteral("kept.telarrec"))));
    EXPECT_EQ(tl->recorder()->unsavedCount(), 0);
    EXPECT_TRUE(window->close());
    EXPECT_EQ(asked, 1) << "nothing left to ask about";
    watch.stop();
}

TEST_F(TimelineTest, BranchStateTransferredWhenTheRunDoesNotReproduce) {
    // branchRunner directly: positions from the frame, velocities from the frames.
    TimelineDock* tl = window->timeline();
    ASSERT_TRUE(tl->startRecording());
    steps(200);
    ASSERT_TRUE(tl->stopRecording());
    RecordingReader rec;
    ASSERT_TRUE(rec.open(tl->playback()->path()));
    const std::uint64_t k = rec.frameCount() - 1;
    FrameSnapshot frame;
    ASSERT_TRUE(rec.readFrame(k, &frame));
    Runner r(registry());
    QString note, error;
    ASSERT_TRUE(
        branchRunner(r, rec, k, window->document()->description(), registry(), &note, &error))
        << error.toStdString();
    EXPECT_TRUE(note.isEmpty()) << note.toStdString(); // reproduced exactly
    EXPECT_DOUBLE_EQ(r.time(), frame.time);
    EXPECT_LT(positionError(r, frame), 1e-5);
}

TEST_F(TimelineTest, CancelledExportLeavesNothing) {
    TimelineDock* tl = window->timeline();
    ASSERT_TRUE(tl->startRecording());
    steps(300);
    ASSERT_TRUE(tl->stopRecording());
    const QString rec = tl->playback()->path();
    const QString out = dir.filePath(QStringLiteral("export"));
    ExportDialog dialog(registry(), rec, window.get());
    dialog.setFormat(QStringLiteral("obj-pc2"));
    dialog.setOutput(out);
    dialog.cancelAfterFrames = 4;
    const Result<Exporters::Exported> r = dialog.runExport();
    EXPECT_TRUE(r.cancelled());
    EXPECT_FALSE(r.ok());
    // Nothing with a final name, nothing temporary either.
    const QStringList left = QDir(out).entryList(QDir::Files | QDir::NoDotAndDotDot);
    EXPECT_TRUE(left.isEmpty()) << left.join(QLatin1Char(' ')).toStdString();
    EXPECT_TRUE(QDir(dir.path()).entryList({QStringLiteral("*.part")}).isEmpty());
    // The same export not cancelled writes one OBJ and one PC2.
    dialog.cancelAfterFrames = -1;
    const Result<Exporters::Exported> ok = dialog.runExport();
    EXPECT_TRUE(ok.ok()) << ok.error().toStdString();
    EXPECT_EQ(QDir(out).entryList({QStringLiteral("*.obj")}).size(), 1);
    EXPECT_EQ(QDir(out).entryList({QStringLiteral("*.pc2")}).size(), 1);
}

TEST_F(TimelineTest, ExportSaysWhereItWentRemembersItsChoicesAndWritesAMaterial) {
    TimelineDock* tl = window->timeline();
    ASSERT_TRUE(tl->startRecording());
    steps(120);
    ASSERT_TRUE(tl->stopRecording());
    const QString rec = tl->playback()->path();
    const QString out = dir.filePath(QStringLiteral("blender"));
    QString finishedFolder;
    int finished = 0;
    {
        ExportDialog dialog(registry(), rec, window.get());
        dialog.setRecordingName(QStringLiteral("Recording 1"));
        // Browse… suggests the name the user knows, not the internal file's.
        EXPECT_EQ(dialog.suggestedBaseName(), QStringLiteral("Recording 1"));
        dialog.setFormat(QStringLiteral("obj-pc2"));
        dialog.setOutput(out);
        dialog.onFinished = [&](const Exporters::Exported& r, const QString& folder) {
            ++finished;
            finishedFolder = folder;
            EXPECT_FALSE(r.files.isEmpty()); // called after a successful export only
        };
        dialog.accept();
    }
    EXPECT_EQ(finished, 1) << "the end of the export is said";
    EXPECT_EQ(QDir(finishedFolder), QDir(out));
    // Blender finds the material and the texture beside the OBJ, not a Qt resource path.
    const QStringList objs = QDir(out).entryList({QStringLiteral("*.obj")});
    ASSERT_EQ(objs.size(), 1);
    QFile obj(QDir(out).filePath(objs[0]));
    ASSERT_TRUE(obj.open(QIODevice::ReadOnly));
    const QByteArray text = obj.readAll();
    EXPECT_FALSE(text.contains(":/")) << "no internal resource path";
    EXPECT_TRUE(text.contains("mtllib "));
    EXPECT_EQ(QDir(out).entryList({QStringLiteral("*.mtl")}).size(), 1);
    const QStringList textures = QDir(out).entryList({QStringLiteral("*_texture.*")});
    ASSERT_EQ(textures.size(), 1);
    EXPECT_FALSE(QImage(QDir(out).filePath(textures[0])).isNull()) << "a real image";
    // The next export starts from the same format and place.
    ExportDialog again(registry(), rec, window.get());
    EXPECT_EQ(again.format(), QStringLiteral("obj-pc2"));
    EXPECT_EQ(again.output(), out);
    // A PNG sequence needs a new folder: the last one (with its frames) is not suggested.
    const QString frames = dir.filePath(QStringLiteral("Recording 1 frames"));
    EXPECT_EQ(ExportDialog::freshFolderName(frames), frames) << "a new folder as it is";
    ASSERT_TRUE(QDir().mkpath(frames));
    EXPECT_EQ(ExportDialog::freshFolderName(frames), frames) << "an empty one too";
    QFile frame(QDir(frames).filePath(QStringLiteral("frame_00000.png")));
    ASSERT_TRUE(frame.open(QIODevice::WriteOnly));
    frame.close();
    EXPECT_EQ(ExportDialog::freshFolderName(frames), frames + QStringLiteral(" 2"));
    ASSERT_TRUE(QDir().mkpath(frames + QStringLiteral(" 2")));
    ASSERT_TRUE(QFile::copy(frame.fileName(), frames + QStringLiteral(" 2/frame_00000.png")));
    EXPECT_EQ(ExportDialog::freshFolderName(frames + QStringLiteral(" 2")),
              frames + QStringLiteral(" 3"));
}

TEST_F(TimelineTest, TheExportDialogSaysWhenTheTextureCouldNotGoWithTheObj) {
    // Issue 17 point 8: a recording whose texture is missing by export time (the file was
    // moved) exports its geometry, and the end of the export says what was left out.
    const QString texture = dir.filePath(QStringLiteral("print.png"));
    QImage print(16, 16, QImage::Format_RGB32);
    print.fill(Qt::blue);
    ASSERT_TRUE(print.save(texture));
    SceneDescription d;
    QString error;
    const Result<SceneDescription> made =
        makeDefaultDescription(registry(), QStringLiteral("flag"));
    if (made)
        d = *made;
    ASSERT_TRUE(made.into(&error));
    d.values.insert(QStringLiteral("texture"), texture);
    Runner runner(registry());
    ASSERT_TRUE(runner.load(d).into(&error)) << error.toStdString();
    const QString rec = dir.filePath(QStringLiteral("moved.telarrec"));
    RunRecorder recorder;
    ASSERT_TRUE(recorder.start(runner, registry(), rec, 30.0).into(&error)) << error.toStdString();
    for (int i = 0; i < 20; ++i) {
        runner.step();
        ASSERT_TRUE(recorder.afterStep(runner));
    }
    ASSERT_TRUE(recorder.finish(runner).into(&error)) << error.toStdString();
    ASSERT_TRUE(QFile::remove(texture)); // moved away after recording

    const QString out = dir.filePath(QStringLiteral("blender"));
    int finished = 0;
    QString text;
    {
        ExportDialog dialog(registry(), rec, window.get());
        dialog.setRecordingName(QStringLiteral("Recording 1"));
        dialog.setFormat(QStringLiteral("obj-pc2"));
        dialog.setOutput(out);
        dialog.onFinished = [&](const Exporters::Exported& r, const QString& folder) {
            ++finished;
            EXPECT_FALSE(r.files.isEmpty()); // called after a successful export only
            ASSERT_EQ(r.warnings.size(), 1) << r.warnings.join('\n').toStdString();
            EXPECT_TRUE(r.warnings[0].contains(texture)) << r.warnings[0].toStdString();
            text = dialog.finishedText(r, folder);
        };
        dialog.accept();
    }
    ASSERT_EQ(finished, 1) << "the export succeeded (the geometry does not need the texture)";
    EXPECT_TRUE(text.contains(QStringLiteral("Warning: "))) << text.toStdString();
    EXPECT_TRUE(text.contains(texture)) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("not exported"))) << text.toStdString();
    EXPECT_EQ(QDir(out).entryList({QStringLiteral("*.obj")}).size(), 1);
    EXPECT_TRUE(QDir(out).entryList({QStringLiteral("*_texture.*")}).isEmpty());
}

TEST_F(TimelineTest, RecordedFramesCarrySimulatedTimeWhileTheWindowStalls) {
    // A guard for the "372 frames from 7.5 s" report: frames are due by simulated time, and
    // the simulation never runs ahead of the wall clock, so a stalled GUI thread adds no
    // frames. The recorder was already right before issue 17 (this passes there too): what
    // made those recordings long was the frozen window taking the Stop click late. The test
    // that fails before the fix records in the real window between two clicks:
    // ARecordingMadeInTheWindowHoldsTheSimulatedTimeBetweenRecordAndStop (NewUserTests).
    TimelineDock* tl = window->timeline();
    window->setPlaying(true);
    QElapsedTimer wall;
    wall.start();
    ASSERT_TRUE(tl->startRecording());
    QThread::msleep(400); // the GUI thread stalls; the simulation thread runs on
    while (wall.elapsed() < 1000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    ASSERT_TRUE(tl->stopRecording());
    const double seconds = double(wall.elapsed()) / 1000.0;
    RecordingReader rec;
    ASSERT_TRUE(rec.open(tl->playback()->path()));
    ASSERT_GE(rec.frameCount(), 2u);
    FrameSnapshot first, frame;
    ASSERT_TRUE(rec.readFrame(0, &first));
    const double dt = window->document()->description().simulation.dt;
    for (std::uint64_t k = 0; k < rec.frameCount(); ++k) {
        ASSERT_TRUE(rec.readFrame(k, &frame));
        EXPECT_NEAR(frame.time - first.time, double(k) / 30.0, dt + 1e-9) << "frame " << k;
    }
    EXPECT_LE(frame.time - first.time, seconds + 0.05) << "no more simulated time than wall time";
}

TEST(Translations, EverySourceStringHasAFinishedSpanishTranslation) {
    QFile f(QStringLiteral(TELAR_SOURCE_DIR "/translations/telar_es.ts"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&f);
    int messages = 0;
    QStringList bad;
    QString source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
            ++messages;
        } else if (xml.name() == QLatin1String("translation")) {
            const QString type = xml.attributes().value(QLatin1String("type")).toString();
            const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            if (type == QLatin1String("unfinished") || type == QLatin1String("vanished") ||
                text.trimmed().isEmpty())
                bad << source;
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_GT(messages, 500);
    EXPECT_TRUE(bad.isEmpty()) << bad.size() << " unfinished, e.g. '" << bad.value(0).toStdString()
                               << "'";
}

TEST_F(TimelineTest, SpanishMenusWhenTheLanguageIsSpanish) {
    // The forms' group titles and labels, to compare before and after the switch.
    auto formTexts = [this](const char* name) {
        QStringList texts;
        if (auto* form = window->findChild<QWidget*>(QLatin1String(name)))
            for (QGroupBox* g : form->findChildren<QGroupBox*>())
                texts << g->title();
        return texts;
    };
    const QStringList sceneEn = formTexts("sceneForm");
    Language::apply(QStringLiteral("es"));
    QCoreApplication::processEvents(); // LanguageChange, then the menus are rebuilt
    QCoreApplication::processEvents();
    QCoreApplication::processEvents(); // the old forms are deleted
    const QStringList sceneEs = formTexts("sceneForm");
    ASSERT_FALSE(sceneEn.isEmpty());
    EXPECT_EQ(sceneEs.size(), sceneEn.size());
    EXPECT_NE(sceneEs, sceneEn) << "the scene form is retranslated: "
                                << sceneEs.join(' ').toStdString();
    QStringList titles;
    for (QAction* a : window->menuBar()->actions())
        titles << a->text();
    EXPECT_TRUE(titles.contains(QStringLiteral("&Archivo"))) << titles.join(' ').toStdString();
    EXPECT_TRUE(titles.contains(QStringLiteral("&Simulación")));
    EXPECT_TRUE(titles.contains(QStringLiteral("&Ver")));
    EXPECT_EQ(window->timeline()->windowTitle(), QStringLiteral("Línea de tiempo"));
    // A window created in Spanish is Spanish from the start.
    MainWindow fresh(registry());
    QStringList freshTitles;
    for (QAction* a : fresh.menuBar()->actions())
        freshTitles << a->text();
    EXPECT_EQ(freshTitles.value(0), QStringLiteral("&Archivo"));
    Language::apply(QStringLiteral("en"));
    QCoreApplication::processEvents();
    QCoreApplication::processEvents();
    EXPECT_EQ(window->menuBar()->actions().value(0)->text(), QStringLiteral("&File"));
}

TEST(HostileTextures, AFifoOrADeviceIsNotLoadedAsATexture) {
    // The flag's texture is a resource of its plugin: loaded with the plugins.
    TELAR_REQUIRE_SCENES("flag");
    QTemporaryDir dir;
    const QString fifo = dir.filePath("cloth.png");
    ASSERT_EQ(mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    EXPECT_TRUE(textureProblem(fifo).contains("FIFO")) << textureProblem(fifo).toStdString();
    EXPECT_TRUE(textureProblem("file:///dev/zero").contains("not a regular file"));
    EXPECT_TRUE(textureProblem(QStringLiteral(":/scenes/flag/flag.png")).isEmpty());
    const QString png = dir.filePath("real.png");
    QFile f(png);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("not really a png, but a regular file");
    f.close();
    EXPECT_TRUE(textureProblem(png).contains("not an image")) << textureProblem(png).toStdString();
}
