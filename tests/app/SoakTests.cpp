// Soak: every scene plays in the real window (under Xvfb) for TELAR_SOAK_SECONDS (default
// 15 s a scene; run it for minutes by hand), its actions fired every few seconds, while a
// watchdog thread checks that the GUI thread keeps answering (a queued call's round trip)
// and the viewport keeps drawing new frames.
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
#include <QThread>
#include <QTimer>
#include <QUndoStack>

#include <atomic>
#include <cstdio>
#include <cstdlib>

using namespace telar;
using namespace telar::desktop;

namespace {
const PluginRegistry& registry() {
    static PluginRegistry* reg = [] {
        auto* r = new PluginRegistry;
        r->scanDefault();
        return r;
    }();
    return *reg;
}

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

protected:
    void run() override {
        QElapsedTimer clock;
        clock.start();
        while (!stop_) {
            std::atomic<bool> answered{false};
            const qint64 sent = clock.elapsed();
            QMetaObject::invokeMethod(
                gui_, [&answered] { answered = true; }, Qt::QueuedConnection);
            while (!answered && !stop_) {
                QThread::msleep(5);
                if (clock.elapsed() - sent > abortAfterMs_) {
                    std::fprintf(stderr, "soak: the GUI thread has not answered for %lld ms\n",
                                 static_cast<long long>(clock.elapsed() - sent));
                    std::fflush(stderr);
                    std::_Exit(1);
                }
            }
            if (!answered) { // stopped while waiting: the call is still queued, let it run
                while (!answered)
                    QThread::msleep(5);
                return;
            }
            const qint64 rtt = clock.elapsed() - sent;
            if (rtt > worst_)
                worst_ = rtt;
            ++pings_;
            QThread::msleep(50);
        }
    }

private:
    QObject* gui_;
    qint64 abortAfterMs_;
    std::atomic<bool> stop_{false};
    std::atomic<qint64> worst_{0};
    std::atomic<int> pings_{0};
};

class SoakTest : public ::testing::TestWithParam<const char*> {};
} // namespace

TEST_P(SoakTest, WindowKeepsAnsweringAndDrawing) {
    const QString id = QString::fromLatin1(GetParam());
    if (!registry().scene(id))
        GTEST_SKIP() << "scene plugin not built: " << GetParam();
    const double seconds = envSeconds("TELAR_SOAK_SECONDS", 15.0);
    const double maxLatencyMs = envSeconds("TELAR_SOAK_MAX_LATENCY_MS", 1500.0);

    MainWindow window(registry());
    window.resize(1280, 800);
    ASSERT_TRUE(window.newFromTemplate(id));
    window.show();
    window.setPlaying(true);
    Viewport* view = window.viewport();
    SimulationController* sim = window.simulation();

    QObject guiAnchor; // lives on the GUI thread: the watchdog's calls run there
    Watchdog dog(&guiAnchor, 30000);
    dog.start();

    // Fire every scene action every 3 s (drop again, wind, open/close, release...).
    QTimer actions;
    QObject::connect(&actions, &QTimer::timeout, &window, [&window] {
        for (QAction* a : window.findChildren<QAction*>())
            if (a->objectName().startsWith(QLatin1String("sceneAction:")))
                a->trigger();
    });
    actions.start(3000);

    // Longest time without a newly drawn frame, sampled 10 times a second.
    qint64 longestStallMs = 0;
    std::uint64_t lastDrawn = view->framesDrawn();
    QElapsedTimer sinceDrawn;
    sinceDrawn.start();
    QTimer sampler;
    QObject::connect(&sampler, &QTimer::timeout, &window, [&] {
        if (view->framesDrawn() != lastDrawn) {
            lastDrawn = view->framesDrawn();
            sinceDrawn.restart();
        }
        longestStallMs = std::max(longestStallMs, sinceDrawn.elapsed());
    });
    sampler.start(100);

    // One second to settle (textures, first frames), then measure.
    QElapsedTimer wall;
    wall.start();
    while (wall.elapsed() < 1000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    const std::uint64_t drawn0 = view->framesDrawn();
    const double t0 = sim->latestFrame() ? sim->latestFrame()->time : 0.0;
    longestStallMs = 0;
    wall.restart();
    while (wall.elapsed() < qint64(seconds * 1000))
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    const double elapsed = double(wall.elapsed()) / 1000.0;
    const double fps = double(view->framesDrawn() - drawn0) / elapsed;
    const double t1 = sim->latestFrame() ? sim->latestFrame()->time : 0.0;
    actions.stop();
    sampler.stop();
    dog.stop();
    while (!dog.wait(10))
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);

    std::printf("soak %s: %.0f s, %.1f fps drawn, simulated %.1f s (%.2f× real time), "
                "%.0f steps/s, worst GUI round trip %lld ms over %d pings, longest draw "
                "stall %lld ms, healthy %s\n",
                GetParam(), elapsed, fps, t1 - t0, (t1 - t0) / elapsed, sim->stepsPerSecond(),
                static_cast<long long>(dog.worstMs()), dog.pings(),
                static_cast<long long>(longestStallMs), sim->isHealthy() ? "yes" : "no");
    std::fflush(stdout);

    EXPECT_GT(dog.pings(), int(seconds)) << "the watchdog's calls were answered";
    EXPECT_LT(double(dog.worstMs()), maxLatencyMs) << "the GUI thread kept answering";
    EXPECT_LT(double(longestStallMs), maxLatencyMs * 2) << "the viewport kept drawing";
    // Drawing is paced by the display, not by the physics: a slow scene still draws.
    EXPECT_GE(fps, envSeconds("TELAR_SOAK_MIN_FPS", 8.0));
    EXPECT_GT(t1, t0) << "the simulation ran";
    window.document()->undoStack()->setClean();
    window.close();
}

INSTANTIATE_TEST_SUITE_P(EveryScene, SoakTest,
                         ::testing::Values("flag", "flags", "drop", "curtain", "theatre",
                                           "strips"));
