// telar-cli info REC [--json] and telar-cli export REC --format obj-pc2|png|mp4 -o OUT.
#include "ArgParser.h"
#include "ExitCodes.h"
#include "io/PrintableText.h"
#include "io/SafeFile.h"
#include "recording/Exporters.h"
#include "recording/RecordingReader.h"
#include "sdk/ScenePlugin.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace telar::cli {
namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("telar-cli", s);
}

/// "-o X" is the documented short form of "--output X".
std::vector<std::string> expandShort(std::vector<std::string> args) {
    for (std::string& a : args)
        if (a == "-o")
            a = "--output";
    return args;
}

std::string onePositional(const ArgParser& p, const char* what) {
    if (p.positional().size() != 1)
        throw UsageError(p.positional().empty() ? std::string("missing ") + what
                                                : "expected one " + std::string(what) + ", got " +
                                                      std::to_string(p.positional().size()));
    return p.positional().front();
}

const char* damageKind(RecordingReader::Damage::Kind k) {
    switch (k) {
    case RecordingReader::Damage::Kind::None:
        return "none";
    case RecordingReader::Damage::Kind::Unfinished:
        return "unfinished";
    case RecordingReader::Damage::Kind::Truncated:
        return "truncated";
    case RecordingReader::Damage::Kind::Corrupted:
        return "corrupted";
    }
    return "?";
}

QString seconds(double s) {
    return QString::number(s, 'f', 3);
}

/// The strain warning level the recording was made with (its scene description's
/// simulation.warnStrain; the default for recordings made before it existed).
double warnStrainOf(const RecordingInfo& info) {
    const QJsonValue v = QJsonDocument::fromJson(info.sceneDescription)
                             .object()
                             .value("simulation")
                             .toObject()
                             .value("warnStrain");
    return v.isDouble() && v.toDouble() > 0 ? v.toDouble() : SimulationSettings().warnStrain;
}

QJsonObject infoJson(const RecordingReader& r) {
    const RecordingInfo& info = r.info();
    QJsonObject o;
    o["file"] = r.name();
    o["bytes"] = double(r.fileSize());
    o["format"] = QStringLiteral("%1.%2").arg(r.versionMajor()).arg(r.versionMinor());
    o["app"] = info.appVersion;
    o["scene"] = info.sceneId;
    o["frames"] = double(r.frameCount());
    o["fps"] = info.fps;
    o["dt"] = info.dt;
    o["duration"] = r.duration();
    o["firstTime"] = r.firstTime();
    o["lastTime"] = r.lastTime();
    o["bytesPerFrame"] = double(info.frameSize());
    o["finished"] = r.finished();
    QJsonArray cloths;
    for (std::size_t i = 0; i < info.cloths.size(); ++i) {
        const auto& c = info.cloths[i];
        QJsonObject co;
        co["name"] = c.name;
        co["width"] = double(c.width);
        co["height"] = double(c.height);
        co["vertices"] = double(c.vertexCount);
        co["triangles"] = double(c.triangles.size());
        if (i < info.look.cloths.size()) {
            co["texture"] = info.look.cloths[i].texture;
            co["color"] = info.look.cloths[i].color;
        }
        cloths.append(co);
    }
    o["cloths"] = cloths;
    QJsonArray bodies;
    for (const auto& b : info.bodies)
        bodies.append(b.name);
    o["bodies"] = bodies;
    QJsonArray actions;
    for (const RecordedAction& a : r.actions())
        actions.append(QJsonObject{{"time", a.time}, {"id", a.id}, {"on", a.on}});
    o["actions"] = actions;
    QJsonArray drags;
    for (const RecordedDrag& e : r.drags())
        drags.append(dragEventJson(e));
    o["drags"] = drags;
    const auto& d = r.damage();
    if (d.kind == RecordingReader::Damage::Kind::None) {
        o["damage"] = QJsonValue::Null;
    } else {
        o["damage"] = QJsonObject{{"kind", damageKind(d.kind)},
                                  {"offset", double(d.offset)},
                                  {"bytesLost", double(d.bytesLost)},
                                  {"framesLost", double(d.framesLost)},
                                  {"framesLostEstimated", d.framesLostEstimated},
                                  {"message", d.message}};
    }
    o["warnings"] = QJsonArray::fromStringList(r.warnings());
    const double strain = r.maxRecordedStrain(), warn = warnStrainOf(info);
    o["maxStrain"] = strain;
    o["warnStrain"] = warn;
    o["strainWarning"] = strain > warn;
    // The scene it came from, when the description is JSON (it is for Telar's own files).
    const QJsonDocument scene = QJsonDocument::fromJson(info.sceneDescription);
    if (scene.isObject())
        o["description"] = scene.object();
    return o;
}

void printInfo(const RecordingReader& r) {
    // Every text below comes from the file: printable() shows its control characters as
    // escapes instead of sending them to the terminal.
    const auto P = [](const QString& s) { return printable(s); };
    const RecordingInfo& info = r.info();
    QString s;
    s += tr("recording: %1 (%2 bytes, format %3.%4, written by Telar %5)\n")
             .arg(P(r.name()))
             .arg(r.fileSize())
             .arg(r.versionMajor())
             .arg(r.versionMinor())
             .arg(info.appVersion.isEmpty() ? tr("?") : P(info.appVersion));
    // The description is the .telar JSON: show what decides the run at a glance.
    const QJsonObject desc = QJsonDocument::fromJson(info.sceneDescription).object();
    const QJsonObject sim = desc.value("simulation").toObject();
    QString settings;
    if (!sim.isEmpty())
        settings = tr("integrator %1, %2 substeps, seed %3, %4 forces; ")
                       .arg(P(sim.value("integrator").toString()))
                       .arg(sim.value("substeps").toInt())
                       .arg(P(sim.value("seed").toVariant().toString()))
                       .arg(desc.value("forces").toArray().size());
    s += tr("scene: %1 (%2description: %3 bytes)\n")
             .arg(info.sceneId.isEmpty() ? tr("?") : P(info.sceneId), settings)
             .arg(info.sceneDescription.size());
    s += tr("frames: %1 at %2 fps, %3 s (t = %4 to %5 s), %6 bytes each; dt %7 s\n")
             .arg(r.frameCount())
             .arg(info.fps)
             .arg(seconds(r.duration()), seconds(r.firstTime()), seconds(r.lastTime()))
             .arg(info.frameSize())
             .arg(info.dt);
    const double strain = r.maxRecordedStrain(), warn = warnStrainOf(info);
    s += tr("largest strain: %1 %%2\n")
             .arg(strain * 100.0, 0, 'f', 1)
             .arg(strain > warn ? tr("  WARNING: above the warning level of %1 % "
                                     "(simulation.warnStrain)")
                                      .arg(warn * 100.0, 0, 'f', 0)
                                : QString());
    s += tr("cloths: %1\n").arg(info.cloths.size());
    for (std::size_t i = 0; i < info.cloths.size(); ++i) {
        const auto& c = info.cloths[i];
        const QString look = i < info.look.cloths.size() && !info.look.cloths[i].texture.isEmpty()
                                 ? tr(", texture %1").arg(P(info.look.cloths[i].texture))
                                 : QString();
        s += tr("  %1: %2x%3 grid, %4 vertices, %5 triangles%6\n")
                 .arg(P(c.name))
                 .arg(c.width)
                 .arg(c.height)
                 .arg(c.vertexCount)
                 .arg(c.triangles.size())
                 .arg(look);
    }
    QStringList bodies;
    for (const auto& b : info.bodies)
        bodies << P(b.name);
    s += tr("bodies: %1%2\n")
             .arg(info.bodies.size())
             .arg(bodies.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(bodies.join(", ")));
    s += tr("actions: %1\n").arg(r.actions().size());
    for (const RecordedAction& a : r.actions())
        s += QStringLiteral("  %1 s  %2%3\n")
                 .arg(seconds(a.time), P(a.id), a.on ? QString() : tr(" (off)"));
    s += tr("drag events: %1\n").arg(r.drags().size());
    s += tr("damage: %1\n")
             .arg(r.damage().kind == RecordingReader::Damage::Kind::None ? tr("none")
                                                                         : P(r.damage().message));
    for (const QString& w : r.warnings())
        if (w != r.damage().message)
            s += tr("warning: %1\n").arg(P(w));
    std::cout << s.toStdString();
}

std::atomic<bool> gInterrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
extern "C" void onSigint(int) {
    gInterrupted.store(true);
}

} // namespace

int runInfo(const std::vector<std::string>& args) {
    ArgParser p(args, {}, {"json"});
    const std::string path = onePositional(p, "recording (telar-cli info REC)");
    RecordingReader r;
    if (!r.open(QString::fromStdString(path))) {
        std::cerr << "telar-cli info: " << printable(r.error()).toStdString() << "\n";
        return r.ioError() ? kExitIo : kExitBadInput;
    }
    if (p.flag("json"))
        std::cout << QJsonDocument(infoJson(r)).toJson(QJsonDocument::Compact).toStdString()
                  << "\n";
    else
        printInfo(r);
    return kExitOk;
}

/// PNG and MP4 need Qt 3D (and so QtGui and a display), which telar-cli does not link:
/// they run `telar --export` from the same folder, which shares the app's off-screen
/// renderer (RecordingExport.cpp).
int runDesktopExport(const std::string& path, const std::string& format, const std::string& out,
                     const std::string& size) {
    if (out.empty())
        throw UsageError("-o OUT is required (png: a new folder; mp4: a file)");
    const QString telar = QCoreApplication::applicationDirPath() + QStringLiteral("/telar");
    if (!QFileInfo(telar).isExecutable()) {
        std::cerr << "telar-cli export: --format " << format << " needs the desktop app 'telar' "
                  << "next to telar-cli (" << telar.toStdString() << ": "
                  << SafeFile::whyNotRegular(telar).toStdString() << "): build or install it\n";
        return kExitIo;
    }
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) {
        std::cerr << "telar-cli export: --format " << format
                  << " renders with Qt 3D and needs a display (none: DISPLAY is not set); "
                     "run it under a virtual one, e.g. xvfb-run -a -s \"-screen 0 1280x800x24\" "
                     "telar-cli export ...\n";
        return kExitBadInput;
    }
    QStringList args = {QStringLiteral("--export"), QString::fromStdString(path),
                        QStringLiteral("--format"), QString::fromStdString(format),
                        QStringLiteral("-o"),       QString::fromStdString(out)};
    if (!size.empty())
        args << QStringLiteral("--size") << QString::fromStdString(size);
    QProcess proc;
    proc.setProcessChannelMode(QProcess::ForwardedChannels);
    proc.start(telar, args);
    if (!proc.waitForStarted(10000)) {
        std::cerr << "telar-cli export: cannot start " << telar.toStdString() << ": "
                  << proc.errorString().toStdString() << "\n";
        return kExitIo;
    }
    proc.waitForFinished(-1);
    if (proc.exitStatus() != QProcess::NormalExit) {
        std::cerr << "telar-cli export: " << telar.toStdString()
                  << " stopped abnormally (it crashed or was killed); nothing was exported\n";
        return kExitIo;
    }
    // telar --export uses the same exit codes; anything else is reported as an I/O failure
    // so that telar-cli only ever returns documented codes.
    const int code = proc.exitCode();
    return code == kExitOk || code == kExitBadInput || code == kExitIo || code == kExitInterrupted
               ? code
               : kExitIo;
}

int runExport(const std::vector<std::string>& args) {
    ArgParser p(expandShort(args), {"format", "output", "size"}, {});
    const std::string path = onePositional(p, "recording (telar-cli export REC ...)");
    const std::string format = p.string("format", "");
    if (format.empty())
        throw UsageError("--format is required: obj-pc2, png or mp4");
    if (format == "png" || format == "mp4")
        return runDesktopExport(path, format, p.string("output", ""), p.string("size", ""));
    if (format != "obj-pc2")
        throw UsageError("unknown --format '" + format + "' (obj-pc2, png or mp4)");
    const std::string out = p.string("output", "");
    if (out.empty())
        throw UsageError("-o OUT (the output folder) is required");
    if (QFileInfo(QString::fromStdString(out)).isFile()) {
        std::cerr << "telar-cli export: " << out << ": is a file, not a folder\n";
        return kExitBadInput;
    }

    RecordingReader r;
    if (!r.open(QString::fromStdString(path))) {
        std::cerr << "telar-cli export: " << printable(r.error()).toStdString() << "\n";
        return r.ioError() ? kExitIo : kExitBadInput;
    }
    for (const QString& w : r.warnings())
        std::cerr << "telar-cli export: warning: " << printable(w).toStdString() << "\n";

    const bool tty = isatty(STDERR_FILENO) != 0;
    int lastTenth = -1, lastPercent = -1;
    Exporters::Options opts;
    opts.cancel = &gInterrupted;
    opts.progress = [&](std::uint64_t done, std::uint64_t total) {
        const int percent = total ? int(done * 100 / total) : 100;
        if (tty) {
            if (percent == lastPercent && done != total)
                return true; // redraw only when the figure changes
            lastPercent = percent;
            std::fprintf(stderr, "\rexporting: %llu/%llu frames (%d%%)",
                         static_cast<unsigned long long>(done),
                         static_cast<unsigned long long>(total), percent);
            if (done == total)
                std::fputc('\n', stderr);
            std::fflush(stderr);
        } else if (percent / 10 != lastTenth) {
            // Logs get a line per 10%, not one per frame.
            lastTenth = percent / 10;
            std::fprintf(stderr, "exporting: %llu/%llu frames (%d%%)\n",
                         static_cast<unsigned long long>(done),
                         static_cast<unsigned long long>(total), percent);
        }
        return true;
    };
    gInterrupted.store(false);
    struct sigaction sa = {}, old = {};
    sa.sa_handler = onSigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old);
    const auto res = Exporters::exportObjPc2(r, QString::fromStdString(out), opts);
    sigaction(SIGINT, &old, nullptr);
    if (res.cancelled()) {
        if (tty)
            std::fputc('\n', stderr);
        std::cerr << "telar-cli export: interrupted; no files were written\n";
        return kExitInterrupted;
    }
    if (!res) {
        std::cerr << "telar-cli export: " << printable(res.error()).toStdString() << "\n";
        return res.ioError() ? kExitIo : kExitBadInput;
    }
    for (const QString& w : res->warnings)
        std::cerr << "telar-cli export: warning: " << printable(w).toStdString() << "\n";
    std::cout << "wrote " << res->files.size() << " files to " << out << " (" << r.frameCount()
              << " frames, " << r.info().cloths.size() << " cloths at " << r.info().fps
              << " fps)\n";
    QStringList files = res->files;
    files.sort();
    for (const QString& f : files)
        std::cout << "  " << QFileInfo(f).fileName().toStdString() << "\n";
    return 0;
}

} // namespace telar::cli
