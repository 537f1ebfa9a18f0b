#include "RecordingTools.h"

#include "MainWindow.h"
#include "OffscreenRenderer.h"
#include "PlaybackController.h"
#include "RecordingExport.h"
#include "RecordingScene.h"
#include "TimelineDock.h"
#include "Viewport.h"

#include "io/PrintableText.h"
#include "io/SafeFile.h"
#include "recording/RecordingReader.h"

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>

#include <atomic>
#include <csignal>
#include <cstdio>

namespace telar::desktop {

namespace {
void say(const QString& s) {
    std::fprintf(stderr, "telar: %s\n", qPrintable(s));
}
constexpr int kExitIo = 4; // an OS reason (README "Exit codes")
std::atomic<bool> interrupted{false};
void onSignal(int) {
    interrupted = true;
}
} // namespace

int exportRecordingCommand(const PluginRegistry& registry, const QString& path,
                           const QString& formatName, const QString& out, QSize size) {
    RecordingReader rec;
    if (!rec.open(path)) {
        say(printable(rec.error()));
        return rec.ioError() ? kExitIo : 2;
    }
    for (const QString& w : rec.warnings())
        say(QStringLiteral("warning: %1").arg(printable(w)));
    const auto format = RecordingExport::formatFromName(formatName);
    if (!format) {
        say(QStringLiteral("--format: '%1' is not png, mp4 or obj-pc2").arg(formatName));
        return 2;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    Exporters::Options opts;
    opts.cancel = &interrupted;
    int lastPercent = -1;
    opts.progress = [&](std::uint64_t done, std::uint64_t total) {
        const int percent = total ? int(done * 100 / total) : 100;
        if (percent != lastPercent) {
            lastPercent = percent;
            std::fprintf(stderr, "\rexporting: %llu/%llu (%d%%)", (unsigned long long)done,
                         (unsigned long long)total, percent);
        }
        return true;
    };
    const Result<Exporters::Exported> r =
        RecordingExport::run(rec, *format, out, size, registry, opts);
    std::fprintf(stderr, "\n");
    if (r.cancelled()) {
        say(QStringLiteral("export interrupted; nothing was written"));
        return 130;
    }
    if (!r) {
        // A file that cannot be written is an I/O failure; a bad output path or a missing
        // tool is bad input for the command.
        say(printable(r.error()));
        return r.ioError() ? kExitIo : 2;
    }
    for (const QString& w : r->warnings)
        say(QStringLiteral("warning: %1").arg(printable(w)));
    std::printf(
        "%s\n",
        qPrintable(QStringLiteral("exported %1 file(s) to %2").arg(r->files.size()).arg(out)));
    return 0;
}

int grabRecording(const PluginRegistry& registry, const QString& path, double at,
                  const QString& png, QSize size) {
    if (!QFileInfo(png).absoluteDir().exists()) {
        say(QStringLiteral("--grab: folder '%1' does not exist")
                .arg(QFileInfo(png).absolutePath()));
        return 2;
    }
    RecordingReader rec;
    if (!rec.open(path)) {
        say(printable(rec.error()));
        return rec.ioError() ? kExitIo : 2;
    }
    if (rec.frameCount() == 0) {
        say(QStringLiteral("%1: the recording has no frames").arg(rec.name()));
        return 2;
    }
    if (at > rec.lastTime() + 1e-9)
        say(QStringLiteral("warning: --at %1 is past the end of the recording (%2 s): showing "
                           "its last frame")
                .arg(at)
                .arg(rec.lastTime()));
    QString note;
    OffscreenRenderer renderer(sceneInfoOfRecording(rec, registry, &note), size);
    if (!note.isEmpty())
        say(note);
    if (!renderer.viewport()->textureProblems().isEmpty()) {
        for (const QString& problem : renderer.viewport()->textureProblems())
            say(problem);
        return 2;
    }
    if (const auto desc = descriptionOfRecording(rec, registry, nullptr); desc && desc->hasCamera) {
        renderer.viewport()->setHomeCamera(desc->camera);
        renderer.viewport()->resetView();
    }
    for (const QString& t : renderer.settle())
        say(QStringLiteral("texture '%1' could not be loaded").arg(t));
    auto frame = std::make_shared<FrameSnapshot>();
    if (Status read = rec.readFrame(rec.frameAt(rec.firstTime() + at), frame.get()); !read) {
        say(read.error());
        return 2;
    }
    const QImage img = renderer.render(frame, 60000);
    if (img.isNull()) {
        say(QStringLiteral("no frame was rendered (Qt 3D needs an OpenGL-capable display, e.g. "
                           "xvfb-run; platform: %1)")
                .arg(QGuiApplication::platformName()));
        return kExitIo;
    }
    if (const QString bad = savePng(img, png); !bad.isEmpty()) {
        say(bad);
        return kExitIo;
    }
    return 0;
}

bool openRecordingAt(MainWindow& window, const QString& rec, double at, QString* error) {
    TimelineDock* timeline = window.timeline();
    if (!timeline->openRecording(rec)) {
        RecordingReader r;
        const QString why =
            r.open(rec) ? QStringLiteral("%1: cannot be shown").arg(rec) : r.error();
        say(why);
        if (error)
            *error = why;
        return false;
    }
    timeline->playback()->seek(timeline->playback()->startTime() + at);
    return true;
}

} // namespace telar::desktop
