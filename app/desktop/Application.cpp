#include "Application.h"

#include "CommandLine.h"
#include "Document.h"
#include "GrabSession.h"
#include "Language.h"
#include "MainWindow.h"
#include "RecordingTools.h"
#include "SimulationController.h"
#include "Viewport.h"

#include "plugin/PluginRegistry.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QApplication>
#include <QDir>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>
#include <QUndoStack>

#include <cstdio>

namespace telar::desktop {

namespace {
void say(const QString& s) {
    std::fprintf(stderr, "telar: %s\n", qPrintable(s));
}

/// The description the command line asks for, with every --set applied (validated by a
/// Runner, exactly as telar-cli does). Errors are one line; nullopt means exit 2.
std::optional<SceneDescription> initialDescription(const PluginRegistry& reg,
                                                   const CommandLine& cl) {
    SceneDescription d;
    if (!cl.file.isEmpty()) {
        SceneFile::ReadResult r = SceneFile::read(cl.file, reg);
        if (!r.ok) {
            say(r.error);
            return std::nullopt;
        }
        for (const QString& w : r.warnings)
            say(QStringLiteral("warning: %1").arg(w));
        d = r.description;
    } else {
        const QString id = cl.scene.isEmpty() ? QStringLiteral("flag") : cl.scene;
        QString error;
        if (!makeDefaultDescription(reg, id, &d, &error)) {
            say(QStringLiteral("--scene %1: %2").arg(id, error));
            return std::nullopt;
        }
    }
    if (!cl.settings.isEmpty()) {
        Runner r(reg);
        QString error;
        if (!r.load(d, &error)) {
            say(error);
            return std::nullopt;
        }
        for (const QString& s : cl.settings) {
            const int eq = s.indexOf(QLatin1Char('='));
            if (!r.setValueText(s.left(eq), s.mid(eq + 1), &error)) {
                say(QStringLiteral("--set %1: %2").arg(s, error));
                return std::nullopt;
            }
        }
        d = r.description();
    }
    return d;
}
} // namespace

int runApplication(int argc, char** argv) {
    QStringList args;
    for (int i = 1; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    CommandLine cl;
    if (auto error = CommandLine::parse(args, &cl)) {
        say(*error);
        std::fprintf(stderr, "%s", qPrintable(CommandLine::usage()));
        return 2;
    }
    if (cl.help) {
        std::printf("%s", qPrintable(CommandLine::usage()));
        return 0;
    }
    if (cl.version) {
        std::printf("telar %s\n", TELAR_VERSION_STRING);
        return 0;
    }

    // Without a display Qt would abort (exit 134) with a message about plugins; say what
    // is missing instead.
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        say(QStringLiteral("no display to open the window on (DISPLAY is not set): run it under "
                           "xvfb-run -a, or use telar-cli for headless runs"));
        return 2;
    }
    // Qt 3D's RHI renderer (the Qt 6 default) returns captures upside down and ignores
    // QTextureImage materials on Mesa in Qt 6.4; the OpenGL renderer draws them right.
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER"))
        qputenv("QT3D_RENDERER", "opengl");
    QApplication::setOrganizationName(QStringLiteral("Telar"));
    QApplication::setApplicationName(QStringLiteral("telar"));
    QApplication::setApplicationVersion(QStringLiteral(TELAR_VERSION_STRING));
    QApplication::setApplicationDisplayName(QStringLiteral("Telar"));
    QApplication::setDesktopFileName(QStringLiteral("org.telar.Telar"));
    QApplication app(argc, argv);
    QIcon icon(QStringLiteral(":/icons/telar-256.png"));
    icon.addFile(QStringLiteral(":/icons/telar.svg"));
    QApplication::setWindowIcon(icon);
    Language::apply(Language::setting()); // embedded :/i18n translations, View ▸ Language

    PluginRegistry registry;
    registry.scanDefault();
    if (!cl.exportRec.isEmpty())
        return exportRecordingCommand(registry, cl.exportRec, cl.exportFormat, cl.output, cl.size);
    if (!cl.play.isEmpty() && !cl.grab.isEmpty())
        return grabRecording(registry, cl.play, cl.at, cl.grab, cl.size);
    const std::optional<SceneDescription> desc = initialDescription(registry, cl);
    if (!desc)
        return 2;

    if (!cl.grab.isEmpty()) {
        GrabSession grab(registry, *desc);
        return grab.run(cl.grab, cl.after, cl.size, cl.hideCloths);
    }

    MainWindow window(registry);
    if (cl.paused || cl.measure > 0.0)
        window.setPlaying(false);
    if (!cl.play.isEmpty()) {
        window.setPlaying(false);
        window.startWith(*desc);
        if (!openRecordingAt(window, cl.play, cl.at))
            return 2;
    } else if (cl.file.isEmpty())
        window.startWith(*desc);
    else if (!window.openFile(cl.file))
        return 2;
    if (cl.size.isValid())
        window.resize(cl.size);
    window.show();

    if (cl.measure > 0.0) {
        // Figures for the performance report: play for `measure` wall seconds after a
        // one-second warm-up, then print what the status bar shows, as JSON.
        SimulationController* sim = window.simulation();
        Viewport* view = window.viewport();
        struct Start {
            std::uint64_t frames = 0, engine = 0, steps = 0;
            double time = 0;
        };
        auto start = std::make_shared<Start>();
        auto wall = std::make_shared<QElapsedTimer>();
        QTimer::singleShot(1000, &window, [=, &window] {
            window.setPlaying(true);
            QTimer::singleShot(1000, &window, [=] {
                start->frames = view->framesDrawn();
                start->engine = view->engineFrames();
                start->steps = sim->totalSteps();
                start->time = sim->latestFrame() ? sim->latestFrame()->time : 0.0;
                wall->start();
            });
        });
        QTimer::singleShot(int(2000 + cl.measure * 1000), &window, [=, &window] {
            const double seconds = wall->nsecsElapsed() * 1e-9;
            const double t = sim->latestFrame() ? sim->latestFrame()->time : 0.0;
            const auto info = sim->scene();
            std::printf("{\"framesPerSecond\": %.1f, \"engineFramesPerSecond\": %.1f, "
                        "\"stepsPerSecond\": %.1f, "
                        "\"simulatedPerWallSecond\": %.3f, \"particles\": %zu, "
                        "\"wall\": %.2f, \"healthy\": %s, \"frameCostMs\": %.1f, "
                        "\"behindRealTime\": %s}\n",
                        double(view->framesDrawn() - start->frames) / seconds,
                        double(view->engineFrames() - start->engine) / seconds,
                        double(sim->totalSteps() - start->steps) / seconds,
                        (t - start->time) / seconds, info ? info->particles : std::size_t(0),
                        seconds, sim->isHealthy() ? "true" : "false", view->frameCostMs(),
                        sim->behindRealTime() ? "true" : "false");
            std::fflush(stdout);
            window.document()->undoStack()->setClean();
            window.close();
        });
    }
    return app.exec();
}

} // namespace telar::desktop
