#include "GrabSession.h"

#include "OffscreenRenderer.h"
#include "SceneInfo.h"
#include "Viewport.h"

#include "runner/RunScene.h"
#include "runner/Runner.h"

#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QTimer>

#include <cstdio>
#include <optional>

namespace telar::desktop {

namespace {
void say(const QString& s) {
    std::fprintf(stderr, "telar: %s\n", qPrintable(s));
}
} // namespace

GrabSession::GrabSession(const PluginRegistry& registry, SceneDescription description)
    : registry_(registry), desc_(std::move(description)) {}

int GrabSession::run(const QString& pngPath, double after, QSize size, bool hideCloths,
                     ViewMode mode) {
    const QFileInfo out(pngPath);
    if (!out.absoluteDir().exists()) {
        say(QStringLiteral("--grab: folder '%1' does not exist").arg(out.absolutePath()));
        return 2;
    }
    Runner runner(registry_);
    if (const Status loaded = runner.load(desc_); !loaded) {
        say(loaded.error());
        return 2;
    }
    // Bounded work, like telar-cli run: a tiny dt must not mean hours without a word.
    if (const QString bad = runLengthProblem(runner.description().simulation, after);
        !bad.isEmpty()) {
        say(QStringLiteral("--after %1: %2").arg(after).arg(bad));
        return 2;
    }
    // Exactly to `after` in simulated time: the same picture on any machine.
    runner.advanceTo(after);
    int code = 0;
    if (!runner.healthy()) {
        say(QStringLiteral("the simulation became unhealthy: %1")
                .arg(QString::fromStdString(runner.issue()->message())));
        code = 3;
    }

    if (!size.isValid())
        size = QSize(960, 600);
    Viewport view;
    view.setWindowTitle(QStringLiteral("telar --grab"));
    view.resize(size);
    view.setAlwaysRender(true);
    view.setScene(SceneInfo::fromRunner(runner), true);
    if (runner.description().hasCamera) {
        view.setHomeCamera(runner.description().camera);
        view.resetView();
    }
    // A texture that cannot be drawn is bad input: say which and why, draw nothing.
    if (!view.textureProblems().isEmpty()) {
        for (const QString& problem : view.textureProblems())
            say(problem);
        return 2;
    }
    view.setFrame(std::make_shared<FrameSnapshot>(runner.snapshot()));
    view.setClothsVisible(!hideCloths);
    view.setViewMode(mode);
    view.setForceMarkers(Viewport::forceMarkers(runner.description()));
    view.show();

    QElapsedTimer clock;
    clock.start();
    constexpr int kTimeoutMs = 60000;
    while (!view.texturesSettled() && clock.elapsed() < kTimeoutMs / 2)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (qEnvironmentVariableIsSet("TELAR_DEBUG_GRAB"))
        say(QStringLiteral("textures settled after %1 ms").arg(clock.elapsed()));
    QStringList failed;
    view.texturesSettled(&failed);
    for (const QString& t : failed)
        say(QStringLiteral("texture '%1' could not be loaded").arg(t));

    // The first capture can predate the buffer and texture uploads: keep the second.
    std::optional<QImage> image;
    int captures = 0;
    bool pending = false;
    while (!image && clock.elapsed() < kTimeoutMs) {
        if (!pending) {
            pending = true;
            view.capture([&](const QImage& img) {
                pending = false;
                if (++captures >= 2)
                    image = img;
            });
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    if (qEnvironmentVariableIsSet("TELAR_DEBUG_GRAB"))
        say(QStringLiteral("captured after %1 ms").arg(clock.elapsed()));
    if (!image || image->isNull()) {
        say(QStringLiteral("no frame was rendered within %1 s (Qt 3D needs an OpenGL-capable "
                           "display, e.g. xvfb-run; platform: %2)")
                .arg(kTimeoutMs / 1000)
                .arg(QGuiApplication::platformName()));
        return 4;
    }
    if (const QString bad = savePng(image->convertToFormat(QImage::Format_RGB32), pngPath);
        !bad.isEmpty()) {
        say(bad);
        return 4; // I/O failure (README "Exit codes")
    }
    return code;
}

} // namespace telar::desktop
