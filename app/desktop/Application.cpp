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
#include "recording/RecordingReader.h"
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

/// What the window says when FILE cannot be opened.
QString cannotOpen(const QString& file, const QString& why) {
    return QCoreApplication::translate("Application", "Cannot open '%1':\n%2\n\nAn empty scene is "
                                                      "open instead.")
        .arg(file, why);
}

/// The description the command line asks for, with every --set applied (validated by a
/// Runner, exactly as telar-cli does). Errors are one line; nullopt means exit 2.
std::optional<SceneDescription> initialDescription(const PluginRegistry& reg, const CommandLine& cl,
                                                   QString* fileError = nullptr) {
    SceneDescription d;
    if (!cl.file.isEmpty()) {
        const Result<SceneFile::Contents> r = SceneFile::read(cl.file, reg);
        if (!r) {
            say(r.error());
            if (fileError)
                *fileError = r.error();
            return std::nullopt;
        }
        for (const QString& w : r->warnings)
            say(QStringLiteral("warning: %1").arg(w));
        d = r->description;
    } else {
        const QString id = cl.scene.isEmpty() ? QStringLiteral("flag") : cl.scene;
        const Result<SceneDescription> made = makeDefaultDescription(reg, id);
        if (!made) {
            say(QStringLiteral("--scene %1: %2").arg(id, made.error()));
            return std::nullopt;
        }
        d = *made;
    }
    if (!cl.settings.isEmpty()) {
        Runner r(reg);
        if (const Status loaded = r.load(d); !loaded) {
            say(loaded.error());
            return std::nullopt;
        }
        // As telar-cli run: a value refused while another is still unset (the study's
        // energies before an explicit integrator) is tried again after the others, so the
        // order on the command line does not matter; one still refused is named.
        QStringList pending = cl.settings;
        while (!pending.isEmpty()) {
            QStringList refused;
            QString firstError;
            for (const QString& s : pending) {
                const int eq = s.indexOf(QLatin1Char('='));
                if (const auto set = r.setValueText(s.left(eq), s.mid(eq + 1)); !set) {
                    if (refused.isEmpty())
                        firstError = QStringLiteral("--set %1: %2").arg(s, set.error());
                    refused << s;
                }
            }
            if (refused.size() == pending.size()) {
                say(firstError);
                return std::nullopt;
            }
            pending = refused;
        }
        d = r.description();
    }
    return d;
}
} // namespace

StartPlan planStart(const PluginRegistry& reg, const CommandLine& cl) {
    StartPlan plan;
    QString fileError;
    plan.description = initialDescription(reg, cl, &fileError);
    const bool batch = !cl.grab.isEmpty() || !cl.exportRec.isEmpty() || cl.measure > 0.0;
    if (plan.description) {
        plan.play = cl.play;
        // A recording opened from a file manager that cannot be read: like a broken .telar,
        // the window says so and opens the empty scene.
        if (cl.playGivenAsFile && !batch) {
            RecordingReader reader;
            if (!reader.open(cl.play)) {
                say(reader.error());
                plan.problem = cannotOpen(cl.play, reader.error());
                plan.play.clear();
            }
        }
        return plan;
    }
    if (fileError.isEmpty() || batch) {
        plan.exitCode = 2;
        return plan;
    }
    // The window opens on an empty scene of the default type and says what went wrong.
    Result<SceneDescription> d = makeDefaultDescription(reg, QStringLiteral("flag"));
    if (!d && !reg.scenes().isEmpty())
        d = makeDefaultDescription(reg, reg.scenes().first().id);
    if (!d) {
        plan.exitCode = 2;
        return plan;
    }
    plan.description = *d;
    plan.problem = cannotOpen(cl.file, fileError);
    return plan;
}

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
    const StartPlan plan = planStart(registry, cl);
    if (plan.exitCode != 0)
        return plan.exitCode;
    const std::optional<SceneDescription>& desc = plan.description;

    if (!cl.grab.isEmpty()) {
        GrabSession grab(registry, *desc);
        return grab.run(cl.grab, cl.after, cl.size, cl.hideCloths, cl.view);
    }

    MainWindow window(registry);
    window.setViewMode(cl.view);
    if (cl.paused || cl.measure > 0.0)
        window.setPlaying(false);
    QString problem = plan.problem;
    if (!plan.play.isEmpty()) {
        window.setPlaying(false);
        window.startWith(*desc);
        QString why;
        if (!openRecordingAt(window, plan.play, cl.at, &why)) {
            if (!cl.playGivenAsFile || cl.measure > 0.0)
                return 2;
            problem = cannotOpen(plan.play, why);
        }
    } else if (cl.file.isEmpty() || !plan.problem.isEmpty())
        window.startWith(*desc);
    else if (!window.openFile(cl.file))
        return 2;
    if (cl.size.isValid()) {
        window.resize(cl.size);
        window.sizeDocksForWindow();
    }
    window.show();
    if (!problem.isEmpty())
        QTimer::singleShot(0, &window, [&window, text = problem] {
            window.reportProblem(QCoreApplication::translate("Application", "Open"), text);
        });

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
