// Issue 17 ("the app as a new user finds it") seen from outside: the real `telar` binary
// started as a file manager starts it, the window driven with QTest keys and clicks. These
// tests use only what the window offered before the fix too (MainWindow, its actions and
// docks, the Timeline's buttons), so they build against the code before the fix as well,
// and each fails there (see the note of issue 17 for the failure messages).
#include "AppTestSupport.h"
#include "Document.h"
#include "Language.h"
#include "MainWindow.h"
#include "ParamEditor.h"
#include "ParamForm.h"
#include "PlaybackController.h"
#include "RecordingSession.h"
#include "SimulationController.h"
#include "TimelineDock.h"
#include "Viewport.h"

#include "plugin/PluginRegistry.h"
#include "recording/RecordingReader.h"
#include "runner/FrameSnapshot.h"
#include "sdk/ScenePlugin.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QLineEdit>
#include <QPointer>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>

#include <cmath>
#include <memory>

using namespace telar;
using namespace telar::desktop;

namespace {
using telar::test::registry;

using TestWindow = telar::test::QuietWindow;

using telar::test::waitMs;

class NewUserTest : public ::testing::Test {
protected:
    void SetUp() override {
        TELAR_REQUIRE_SCENES("flag", "flags");
        Language::apply(QStringLiteral("en"));
        waitMs(50);
        window = std::make_unique<TestWindow>(registry());
        window->setPlaying(false);
        window->resize(1280, 800);
    }
    void TearDown() override {
        if (window) {
            window->document()->undoStack()->setClean();
            QTimer answer; // "Unsaved recordings: close anyway?" (after the recording test)
            QObject::connect(&answer, &QTimer::timeout, [] {
                if (QWidget* modal = QApplication::activeModalWidget())
                    modal->close();
            });
            answer.start(50);
            window->close();
            window.reset();
        }
        Language::apply(QStringLiteral("en"));
        waitMs(50);
    }
    void open(const char* scene) {
        ASSERT_TRUE(window->newFromTemplate(QString::fromLatin1(scene)));
        window->show();
        window->activateWindow();
        QApplication::setActiveWindow(window.get());
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        waitMs(200);
    }
    /// The label the scene plugin gives action `id` in the current language.
    static QString pluginLabel(const char* scene, const char* id) {
        if (const ScenePlugin* p = registry().scene(QString::fromLatin1(scene)))
            for (const SceneAction& a : p->actions())
                if (a.id == QLatin1String(id))
                    return a.label;
        return {};
    }
    /// An action's name as the menu shows it, without the "\tW" of its shortcut.
    static std::string nameOf(const QAction* a) {
        return a ? a->text().section(QLatin1Char('\t'), 0, 0).toStdString() : std::string();
    }
    std::unique_ptr<TestWindow> window;
};

/// X windows on the display by name (xwininfo -root -tree), for windows of another process.
QStringList windowNames() {
    QProcess x;
    x.start(QStringLiteral("xwininfo"), {QStringLiteral("-root"), QStringLiteral("-tree")});
    if (!x.waitForFinished(5000))
        return {};
    QStringList names;
    static const QRegularExpression named(QStringLiteral("0x[0-9a-f]+ \"([^\"]*)\""));
    for (const QString& line : QString::fromUtf8(x.readAllStandardOutput()).split('\n'))
        if (const auto m = named.match(line); m.hasMatch())
            names << m.captured(1);
    return names;
}
} // namespace

// --- 5: undo from a text field of a dock ------------------------------------------------------

TEST_F(NewUserTest, CtrlZAfterTypingIntoATextFieldOfADockAndEnterUndoesTheEdit) {
    open("flag");
    // Scene dock ▸ Look ▸ Texture: a text field (with a Browse button).
    ParamEditor* editor = window->sceneForm()->editor(QStringLiteral("texture"));
    ASSERT_NE(editor, nullptr);
    QPointer<QLineEdit> edit = editor->findChild<QLineEdit*>();
    ASSERT_NE(edit, nullptr);
    const QString path = QStringLiteral("scene.texture");
    const QString before = window->document()->value(path).toString();
    QTemporaryDir dir;
    const QString typed = dir.filePath(QStringLiteral("stripes.png"));
    QImage stripes(64, 64, QImage::Format_RGB32);
    stripes.fill(Qt::darkGreen);
    ASSERT_TRUE(stripes.save(typed));

    edit->setFocus(Qt::MouseFocusReason);
    waitMs(50);
    ASSERT_TRUE(edit->hasFocus());
    QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(edit, typed);
    QTest::keyClick(edit, Qt::Key_Return);
    waitMs(300); // the scene is rebuilt with the new texture
    ASSERT_EQ(window->document()->value(path).toString().toStdString(), typed.toStdString())
        << "the typed path was entered";
    const int index = window->document()->undoStack()->index();
    ASSERT_TRUE(edit) << "the field is still there";
    ASSERT_TRUE(edit->hasFocus());

    QTest::keyClick(edit, Qt::Key_Z, Qt::ControlModifier);
    waitMs(300);
    EXPECT_EQ(window->document()->undoStack()->index(), index - 1)
        << "Ctrl+Z in the text field did not reach the document's undo stack";
    EXPECT_EQ(window->document()->value(path).toString().toStdString(), before.toStdString())
        << "the document still has the typed texture after Ctrl+Z";
    ASSERT_TRUE(edit);
    EXPECT_EQ(edit->text().toStdString(), before.toStdString())
        << "the field shows the document's value";

    QTest::keyClick(edit, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    waitMs(300);
    EXPECT_EQ(window->document()->value(path).toString().toStdString(), typed.toStdString())
        << "and Ctrl+Shift+Z redoes it";
    ASSERT_TRUE(edit);
    EXPECT_EQ(edit->text().toStdString(), typed.toStdString());
}

// --- 6: a broken FILE from a file manager ------------------------------------------------------

TEST(StartedFromAFileManager, ABrokenFileOpensTheWindowAndSaysWhyInADialog) {
    // The .desktop file has Terminal=false: what goes to stderr is never seen. `telar FILE`
    // with a broken FILE must keep running, with a window and a dialog naming the file.
    const QString telar = QStringLiteral(TELAR_BINARY);
    ASSERT_TRUE(QFileInfo(telar).isExecutable()) << telar.toStdString();
    // scripts/deps.sh installs x11-utils and ctest runs this under xvfb-run: without either the
    // test cannot see the window, and says so as a failure rather than a silent skip.
    if (QStandardPaths::findExecutable(QStringLiteral("xwininfo")).isEmpty())
        FAIL() << "xwininfo (x11-utils) is needed to see the other process's windows";
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
        FAIL() << "needs an X display (run under xvfb-run)";
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("broken.telar"));
    {
        QFile f(file);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("{ \"format\": \"telar-scene\", \"version\": ");
    }
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("TELAR_LANGUAGE"), QStringLiteral("en"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    QProcess app;
    app.setProcessEnvironment(env);
    app.start(telar, {file});
    ASSERT_TRUE(app.waitForStarted(10000));
    QElapsedTimer clock;
    clock.start();
    QStringList dialogs, all;
    while (clock.elapsed() < 30000 && app.state() == QProcess::Running && dialogs.isEmpty()) {
        app.waitForFinished(250);
        if (app.state() != QProcess::Running)
            break;
        all = windowNames();
        dialogs = all.filter(QRegularExpression(QStringLiteral("^Open( — Telar)?$")));
    }
    const qint64 ms = clock.elapsed();
    const bool running = app.state() == QProcess::Running;
    QString err;
    if (running) {
        app.kill(); // the process this test started
        app.waitForFinished(10000);
    }
    err = QString::fromLocal8Bit(app.readAllStandardError());
    const QStringList ours = err.split(QLatin1Char('\n')).filter(QRegularExpression("^telar: "));
    ASSERT_TRUE(running) << "telar exited with code " << app.exitCode() << " after " << ms
                         << " ms and showed nothing; stderr: " << ours.join(" | ").toStdString();
    EXPECT_EQ(dialogs.size(), 1) << "no dialog titled 'Open' after " << ms
                                 << " ms; windows: " << all.join(" | ").toStdString();
    EXPECT_TRUE(all.filter(QStringLiteral("Telar")).size() >= 1) << "the main window is open";
    // The stderr line is kept (for a terminal): one line naming the file.
    ASSERT_EQ(ours.size(), 1) << err.toStdString();
    EXPECT_TRUE(ours[0].contains(QFileInfo(file).fileName())) << err.toStdString();
}

// --- 7: the scene's action names follow a language switch --------------------------------------

TEST_F(NewUserTest, SceneActionNamesFollowALanguageSwitchMadeAfterLoading) {
    open("flags"); // loaded in English
    QAction* wind = window->action(QStringLiteral("sceneAction:toggle-wind"));
    ASSERT_NE(wind, nullptr);
    const QString english = pluginLabel("flags", "toggle-wind");
    ASSERT_FALSE(english.isEmpty());
    EXPECT_EQ(nameOf(wind), english.toStdString());

    Language::apply(QStringLiteral("es"));
    waitMs(400); // the window rebuilds its menus once the LanguageChange is handled
    const QString spanish = pluginLabel("flags", "toggle-wind");
    ASSERT_NE(spanish.toStdString(), english.toStdString())
        << "the plugin has a Spanish label for toggle-wind";
    wind = window->action(QStringLiteral("sceneAction:toggle-wind"));
    ASSERT_NE(wind, nullptr);
    EXPECT_EQ(nameOf(wind), spanish.toStdString())
        << "the action kept the language the scene was loaded in";
    QStringList buttons;
    for (QToolButton* b : window->findChildren<QToolButton*>())
        if (b->defaultAction() && b->defaultAction()->objectName().startsWith("sceneAction:"))
            buttons << b->text().section(QLatin1Char('\t'), 0, 0);
    EXPECT_TRUE(buttons.contains(spanish)) << "scene toolbar: " << buttons.join(", ").toStdString();

    // And back: another scene loaded in Spanish, then English again.
    open("flag");
    QAction* cut = window->action(QStringLiteral("sceneAction:cut-wind"));
    if (cut) {
        EXPECT_EQ(nameOf(cut), pluginLabel("flag", "cut-wind").toStdString());
        Language::apply(QStringLiteral("en"));
        waitMs(400);
        cut = window->action(QStringLiteral("sceneAction:cut-wind"));
        ASSERT_NE(cut, nullptr);
        EXPECT_EQ(nameOf(cut), pluginLabel("flag", "cut-wind").toStdString())
            << "the action kept the language the scene was loaded in";
    }
}

// --- 9: a recording holds the simulated time between Record and Stop -----------------------------

TEST_F(NewUserTest, ARecordingMadeInTheWindowHoldsTheSimulatedTimeBetweenRecordAndStop) {
    // "372 frames from about 7.5 s while the interface stalled". Frames are due by simulated
    // time, one per 1/fps, and the simulation runs at real time (this scene keeps up), so
    // a recording holds the time between the Record and Stop clicks as the window takes
    // them. A user's Stop comes at any moment: a window that stalls in its drawing takes it
    // as late as its longest stall, and the recording holds that much more than the time
    // recorded (the old window stalled for seconds drawing a textured cloth seen edge-on).
    // So: frames on the simulated-time grid, no more simulated time than wall time between
    // the clicks, and no stall long enough to take a Stop click half a second late.
    const QByteArray scene = qEnvironmentVariableIsSet("TELAR_RECORD_SCENE")
                                 ? qgetenv("TELAR_RECORD_SCENE")
                                 : QByteArray("curtain"); // textured, and keeps real time
    open(scene.constData());
    auto* record = window->timeline()->findChild<QToolButton*>(QStringLiteral("timelineRecord"));
    ASSERT_NE(record, nullptr);
    // Any question after Stop ("Save the recording now?") is answered No.
    QTimer answer;
    QObject::connect(&answer, &QTimer::timeout, [] {
        if (QWidget* modal = QApplication::activeModalWidget())
            modal->close();
    });
    answer.start(50);
    window->setPlaying(true);
    waitMs(1500); // playing, drawing
    ASSERT_TRUE(window->simulation()->isPlaying());
    // The view a user gets by orbiting down to the cloth: its texture seen edge-on, from a
    // few heights (the draw that froze the window before the fix, docs/viewport-pacing.md).
    const FramePtr f = window->simulation()->latestFrame();
    ASSERT_TRUE(f && !f->cloths.empty());
    const auto& cloth = f->cloths[0];
    const std::size_t count = cloth.positions.size() / 3;
    ASSERT_GT(count, 0u);
    auto at = [&](std::size_t k) {
        return physics::Vec3(cloth.positions[3 * k], cloth.positions[3 * k + 1],
                             cloth.positions[3 * k + 2]);
    };
    physics::Vec3 centre(0, 0, 0), normal(0, 0, 0);
    for (std::size_t k = 0; k < count; ++k) {
        centre += at(k);
        normal +=
            physics::Vec3(cloth.normals[3 * k], cloth.normals[3 * k + 1], cloth.normals[3 * k + 2]);
    }
    centre /= double(count);
    normal.normalize();
    physics::Vec3 far = centre;
    for (std::size_t k = 0; k < count; ++k)
        if ((at(k) - centre).norm() > (far - centre).norm())
            far = at(k);
    const double extent = (far - centre).norm();
    const physics::Vec3 along = (far - centre).normalized();
    auto look = [&](double height) {
        CameraSpec cam = window->viewport()->camera();
        cam.position = centre - along * (1.2 * extent) + normal * (height * extent);
        cam.target = centre + along * (0.3 * extent);
        window->viewport()->setCamera(cam);
    };
    // The docks closed (View menu): the view takes the whole window, as a user looking closer
    // may have it. The Timeline stays, its Record button is what the test clicks.
    for (QDockWidget* d : window->findChildren<QDockWidget*>())
        if (d != window->timeline())
            d->hide();
    const double heights[] = {0.05, 0.04, 0.06, 0.05, 0.03, 0.05, 0.07, 0.05,
                              0.04, 0.06, 0.03, 0.05, 0.07, 0.04, 0.05, 0.06};
    // Two recordings, the cloth seen from either side.
    for (const double side : {1.0, -1.0}) {
        SCOPED_TRACE(side > 0 ? "front" : "back");
        if (window->timeline()->inPlayback()) {
            window->timeline()->goLive();
            window->setPlaying(true);
            waitMs(500);
        }
        look(side * heights[0]);
        waitMs(300);

        constexpr int kWallMs = 8000;
        QElapsedTimer wall;
        qint64 worstGap = 0;
        double waitSquares = 0.0; // a click at a random moment waits sum(gap^2) / (2 * total)
        record->click();
        wall.start();
        ASSERT_TRUE(window->timeline()->recorder()->isRecording());
        qint64 last = 0;
        int view = 0;
        while (wall.elapsed() < kWallMs) {
            if (wall.elapsed() / 500 > view && view + 1 < int(std::size(heights)))
                look(side * heights[++view]); // orbiting a little, as a user looking closer does
            QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
            const qint64 gap = wall.elapsed() - last;
            worstGap = std::max(worstGap, gap);
            waitSquares += double(gap) * double(gap);
            last = wall.elapsed();
        }
        const qint64 stopAt = wall.elapsed(); // when the window let the Stop click in
        const double meanWait = waitSquares / (2.0 * double(stopAt));
        record->click();
        waitMs(200);
        ASSERT_FALSE(window->timeline()->recorder()->isRecording());
        ASSERT_TRUE(window->timeline()->inPlayback());

        RecordingReader rec;
        ASSERT_TRUE(rec.open(window->timeline()->playback()->path()));
        ASSERT_GE(rec.frameCount(), 2u);
        const double fps = rec.info().fps;
        FrameSnapshot first, frame;
        ASSERT_TRUE(rec.readFrame(0, &first));
        const double dt = window->document()->description().simulation.dt;
        int offGrid = 0;
        for (std::uint64_t k = 0; k < rec.frameCount(); ++k) {
            ASSERT_TRUE(rec.readFrame(k, &frame));
            offGrid += std::abs(frame.time - first.time - double(k) / fps) > dt + 1e-9;
        }
        const double simulated = frame.time - first.time;
        std::printf("recorded %llu frames = %.2f s of simulated time at %.0f fps between clicks "
                    "%.2f s apart; the window's longest stall %lld ms, a click waited %.0f ms "
                    "on average\n",
                    static_cast<unsigned long long>(rec.frameCount()), simulated, fps,
                    double(stopAt) / 1000.0, static_cast<long long>(worstGap), meanWait);
        EXPECT_EQ(offGrid, 0) << "frames carry simulated time, one per 1/fps";
        EXPECT_EQ(rec.frameCount(), std::uint64_t(std::floor(simulated * fps + 1e-6)) + 1);
        EXPECT_LE(simulated, double(stopAt) / 1000.0 + 0.1) << "no more simulated than wall time";
        EXPECT_LE(worstGap, 400) << "the window stalled " << worstGap
                                 << " ms while recording: a Stop click in that time is taken as "
                                    "late, and the recording holds that much more than the time "
                                    "recorded ("
                                 << rec.frameCount() << " frames here, " << simulated
                                 << " s, between clicks " << double(stopAt) / 1000.0 << " s apart)";
        EXPECT_GE(simulated, kWallMs / 1000.0 * 0.8) << "the scene runs at about real time";
    }
    answer.stop();
}
