// Soak: scenes play in the real window (under Xvfb) while a watchdog thread checks that the
// GUI thread keeps answering (a queued call's round trip), a GUI-thread timer keeps firing
// on time, and Qt 3D keeps drawing frames (engine frames, not only buffer uploads).
//
// - EveryScene/SoakTest: every scene for TELAR_SOAK_SECONDS (default 15 s each), its actions
//   fired every 3 s (ctest window.soak).
// - DropSoak: the drop scene as in issue 17 point 1, with no keys and with a single R, until
//   TELAR_SOAK_DROP_SIMULATED seconds of simulated time (default 75: the freeze came at
//   t ≈ 72 s) or TELAR_SOAK_DROP_WALL wall seconds (default 110), whichever comes first
//   (ctest window.soak.drop.*, label soak-drop; set both higher to run for minutes).
//
// TELAR_SOAK_GDB=1 prints every thread's stack (gdb) when the GUI thread is stuck for 4 s.
// Thresholds have margin for a loaded 2-core machine and can be set from the environment:
// TELAR_SOAK_MAX_LATENCY_MS (1500; 2500 for the drop runs), TELAR_SOAK_MIN_FPS (8; 4 for
// the drop runs: engine frames per second).
#include "AppTestSupport.h"
#include "Document.h"
#include "MainWindow.h"
#include "SimulationController.h"
#include "Viewport.h"

#include "plugin/PluginRegistry.h"
#include "scene/SceneDescription.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>

#include <unistd.h>

using namespace telar;
using namespace telar::desktop;

namespace {
using telar::test::registry;

double envSeconds(const char* name, double fallback) {
    bool ok = false;
    const double v = qEnvironmentVariable(name).toDouble(&ok);
    return ok && v > 0 ? v : fallback;
}

/// Pings the GUI thread from its own thread: posts a queued call, waits for the answer,
/// records the round trip. A GUI thread stuck for longer than `abortAfterMs` ends the
/// process (a frozen window would otherwise hang the test until ctest kills it).
class Watchdog : public QThread {
public:
    Watchdog(QObject* gui, qint64 abortAfterMs) : gui_(gui), abortAfterMs_(abortAfterMs) {}
    void stop() { stop_ = true; }
    qint64 worstMs() const { return worst_.load(); }
    int pings() const { return pings_.load(); }
    double meanMs() const { return pings_ > 0 ? double(total_.load()) / pings_.load() : 0.0; }

protected:
    void run() override {
        QElapsedTimer clock;
        clock.start();
        while (!stop_) {
            auto answered = std::make_shared<std::atomic<bool>>(false);
            const qint64 sent = clock.elapsed();
            QMetaObject::invokeMethod(
                gui_, [answered] { *answered = true; }, Qt::QueuedConnection);
            bool dumped = false;
            while (!*answered && !stop_) {
                QThread::msleep(2);
                if (!dumped && clock.elapsed() - sent > 4000 &&
                    qEnvironmentVariableIsSet("TELAR_SOAK_GDB")) {
                    dumped = true; // where is the GUI thread stuck? (needs gdb and ptrace)
                    std::fprintf(stderr, "soak: the GUI thread is stuck; its stacks:\n");
                    std::fflush(stderr);
                    const QByteArray command =
                        QByteArrayLiteral("gdb -p ") + QByteArray::number(getpid()) +
                        QByteArrayLiteral(" -batch -ex 'thread apply all bt 30' 1>&2");
                    if (std::system(command.constData()) != 0)
                        std::fprintf(stderr, "soak: gdb failed\n");
                }
                if (clock.elapsed() - sent > abortAfterMs_) {
                    std::fprintf(stderr, "soak: the GUI thread has not answered for %lld ms\n",
                                 static_cast<long long>(clock.elapsed() - sent));
                    std::fflush(stderr);
                    std::_Exit(1);
                }
            }
            if (!*answered) // stopped while waiting: the queued call owns its flag
                return;
            const qint64 rtt = clock.elapsed() - sent;
            worst_ = std::max(worst_.load(), rtt);
            total_ += rtt;
            ++pings_;
            QThread::msleep(50);
        }
    }

private:
    QObject* gui_;
    qint64 abortAfterMs_;
    std::atomic<bool> stop_{false};
    std::atomic<qint64> worst_{0};
    std::atomic<qint64> total_{0};
    std::atomic<int> pings_{0};
};

struct SoakResult {
    double wall = 0;      ///< measured wall seconds
    double simulated = 0; ///< simulated seconds over them
    double tEnd = 0;      ///< the simulation's time at the end
    double engineFps = 0; ///< Qt 3D frames per second
    double uploadFps = 0; ///< new frames handed to the buffers per second
    qint64 worstRoundTripMs = 0;
    double meanRoundTripMs = 0;
    int pings = 0;
    qint64 worstTimerGapMs = 0;      ///< longest gap between ticks of a 50 ms GUI timer
    qint64 longestEngineStallMs = 0; ///< longest time without a Qt 3D frame
    std::uint64_t engineFrames = 0;
};

struct SoakPlan {
    double wallSeconds = 15;                  ///< at most this long
    double untilSimulated = 0;                ///< > 0: stop once the simulation reaches it
    std::function<void(MainWindow&)> atStart; ///< after the settle second
    int actionsEveryMs = 0;                   ///< > 0: fire every scene action this often
};

/// Runs the GUI thread's event loop (sleeping while it has nothing to do, as the app's
/// does: a processEvents() spin would take a core from the simulation) until `done`.
void runEventsUntil(const std::function<bool()>& done) {
    QEventLoop loop;
    QTimer check;
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (done())
            loop.quit();
    });
    check.start(20);
    loop.exec();
}

/// Plays `window`'s scene under the plan and measures.
SoakResult soak(MainWindow& window, const SoakPlan& plan) {
    Viewport* view = window.viewport();
    SimulationController* sim = window.simulation();
    QObject guiAnchor; // lives on the GUI thread: the watchdog's calls run there
    Watchdog dog(&guiAnchor, 30000);
    dog.start();

    QTimer actions;
    QObject::connect(&actions, &QTimer::timeout, &window, [&window] {
        for (QAction* a : window.findChildren<QAction*>())
            if (a->objectName().startsWith(QLatin1String("sceneAction:")))
                a->trigger();
    });

    // A 50 ms timer on the GUI thread: the longest gap between its ticks, and the longest
    // time without a new Qt 3D frame, sampled on each tick.
    qint64 worstGap = 0, longestStall = 0;
    QElapsedTimer sinceTick, sinceEngine;
    std::uint64_t lastEngine = view->engineFrames();
    QTimer ticker;
    ticker.setTimerType(Qt::PreciseTimer);
    QObject::connect(&ticker, &QTimer::timeout, &window, [&] {
        worstGap = std::max(worstGap, sinceTick.restart());
        if (view->engineFrames() != lastEngine) {
            lastEngine = view->engineFrames();
            sinceEngine.restart();
        }
        longestStall = std::max(longestStall, sinceEngine.elapsed());
    });

    // One second to settle (textures, first frames), then measure.
    QElapsedTimer wall;
    wall.start();
    runEventsUntil([&wall] { return wall.elapsed() >= 1000; });
    if (plan.atStart)
        plan.atStart(window);
    if (plan.actionsEveryMs > 0)
        actions.start(plan.actionsEveryMs);
    const std::uint64_t engine0 = view->engineFrames();
    const std::uint64_t uploads0 = view->framesDrawn();
    const double t0 = sim->latestFrame() ? sim->latestFrame()->time : 0.0;
    sinceTick.start();
    sinceEngine.start();
    ticker.start(50);
    wall.restart();
    auto now = [sim] { return sim->latestFrame() ? sim->latestFrame()->time : 0.0; };
    runEventsUntil([&] {
        return wall.elapsed() >= qint64(plan.wallSeconds * 1000) ||
               (plan.untilSimulated > 0 && now() >= plan.untilSimulated);
    });
    SoakResult r;
    r.wall = double(wall.elapsed()) / 1000.0;
    r.engineFrames = view->engineFrames() - engine0;
    r.engineFps = double(r.engineFrames) / r.wall;
    r.uploadFps = double(view->framesDrawn() - uploads0) / r.wall;
    r.tEnd = now();
    r.simulated = r.tEnd - t0;
    actions.stop();
    ticker.stop();
    dog.stop();
    while (!dog.wait(10))
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QCoreApplication::processEvents(); // the last queued ping, if any
    r.worstRoundTripMs = dog.worstMs();
    r.meanRoundTripMs = dog.meanMs();
    r.pings = dog.pings();
    r.worstTimerGapMs = worstGap;
    r.longestEngineStallMs = longestStall;
    return r;
}

void print(const char* what, const SoakResult& r, const SimulationController* sim) {
    std::printf("soak %s: %.0f s wall, simulated %.1f s (to t = %.1f s, %.2fx real time), "
                "%.1f engine fps, %.1f uploads/s, GUI round trip worst %lld ms mean %.1f ms "
                "over %d pings, worst 50 ms timer gap %lld ms, longest engine stall %lld ms, "
                "%.0f steps/s, healthy %s\n",
                what, r.wall, r.simulated, r.tEnd, r.simulated / r.wall, r.engineFps, r.uploadFps,
                static_cast<long long>(r.worstRoundTripMs), r.meanRoundTripMs, r.pings,
                static_cast<long long>(r.worstTimerGapMs),
                static_cast<long long>(r.longestEngineStallMs), sim->stepsPerSecond(),
                sim->isHealthy() ? "yes" : "no");
    std::fflush(stdout);
}

class SoakTest : public ::testing::TestWithParam<const char*> {};
} // namespace

TEST_P(SoakTest, WindowKeepsAnsweringAndDrawing) {
    const QString id = QString::fromLatin1(GetParam());
    TELAR_REQUIRE_SCENES(GetParam());
    const double maxLatencyMs = envSeconds("TELAR_SOAK_MAX_LATENCY_MS", 1500.0);

    MainWindow window(registry());
    window.resize(1280, 800);
    ASSERT_TRUE(window.newFromTemplate(id));
    window.show();
    window.setPlaying(true);
    SoakPlan plan;
    plan.wallSeconds = envSeconds("TELAR_SOAK_SECONDS", 15.0);
    plan.actionsEveryMs = 3000; // drop again, wind, open/close, release...
    const SoakResult r = soak(window, plan);
    print(GetParam(), r, window.simulation());

    EXPECT_GT(r.pings, int(plan.wallSeconds)) << "the watchdog's calls were answered";
    EXPECT_LT(double(r.worstRoundTripMs), maxLatencyMs) << "the GUI thread kept answering";
    EXPECT_LT(double(r.worstTimerGapMs), maxLatencyMs) << "GUI timers kept firing";
    EXPECT_LT(double(r.longestEngineStallMs), maxLatencyMs * 2) << "Qt 3D kept drawing";
    // Drawing is paced by the display, not by the physics: a slow scene still draws.
    EXPECT_GE(r.engineFps, envSeconds("TELAR_SOAK_MIN_FPS", 8.0));
    EXPECT_GT(r.simulated, 0.0) << "the simulation ran";
    window.document()->undoStack()->setClean();
    window.close();
}

INSTANTIATE_TEST_SUITE_P(EveryScene, SoakTest,
                         ::testing::Values("flag", "flags", "drop", "curtain", "theatre",
                                           "strips"));

namespace {
/// The drop scene as the issue ran it: played for a long time, no keys or one R.
void dropSoak(const char* what, bool pressR) {
    TELAR_REQUIRE_SCENES("drop");
    const double maxLatencyMs = envSeconds("TELAR_SOAK_MAX_LATENCY_MS", 2500.0);
    MainWindow window(registry());
    window.resize(1280, 800);
    ASSERT_TRUE(window.newFromTemplate(QStringLiteral("drop")));
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    window.setPlaying(true);
    QAction* dropAgain = window.findChild<QAction*>(QStringLiteral("sceneAction:reset-drop"));
    ASSERT_NE(dropAgain, nullptr);
    QSignalSpy pressed(dropAgain, &QAction::triggered);

    SoakPlan plan;
    plan.wallSeconds = envSeconds("TELAR_SOAK_DROP_WALL", 110.0);
    plan.untilSimulated = envSeconds("TELAR_SOAK_DROP_SIMULATED", 75.0);
    if (pressR)
        plan.atStart = [](MainWindow& w) {
            w.activateWindow();
            QApplication::setActiveWindow(&w);
            QTest::keyClick(&w, Qt::Key_R); // the key, through the window's shortcut
        };
    const SoakResult r = soak(window, plan);
    print(what, r, window.simulation());
    if (pressR)
        EXPECT_EQ(pressed.count(), 1) << "R dropped the cloth again, once";
    else
        EXPECT_EQ(pressed.count(), 0);

    EXPECT_GT(r.pings, int(r.wall)) << "the watchdog's calls were answered";
    EXPECT_LT(double(r.worstRoundTripMs), maxLatencyMs) << "the GUI thread kept answering";
    EXPECT_LT(double(r.worstTimerGapMs), maxLatencyMs) << "GUI timers kept firing";
    EXPECT_LT(double(r.longestEngineStallMs), maxLatencyMs * 2) << "Qt 3D kept drawing";
    EXPECT_GE(r.engineFps, envSeconds("TELAR_SOAK_MIN_FPS", 4.0))
        << "engine frames, not only uploads; paced by the display, not the physics";
    EXPECT_GT(r.simulated, 1.0) << "the simulation ran";
    EXPECT_TRUE(window.simulation()->isHealthy());
    window.document()->undoStack()->setClean();
    window.close();
}
} // namespace

TEST(DropSoak, NoKeys) {
    dropSoak("drop, no keys", false);
}

TEST(DropSoak, OneR) {
    dropSoak("drop, one R", true);
}
