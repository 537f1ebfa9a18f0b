#include "RecordingExport.h"

#include "OffscreenRenderer.h"
#include "RecordingScene.h"
#include "Viewport.h"

#include "io/SafeFile.h"
#include "recording/RecordingReader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace telar::desktop::RecordingExport {

namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("RecordingExport", s);
}

using Outcome = Result<Exporters::Exported>;

Failure failed(const QString& why) {
    return Failure{why};
}

Failure cancelled() {
    return Failure::cancelled();
}

bool keepGoing(const Exporters::Options& opts, std::uint64_t done, std::uint64_t total) {
    if (opts.cancel && opts.cancel->load())
        return false;
    return !opts.progress || opts.progress(done, total);
}

/// Renders every frame into `dir` as frame_00000.png...; false when cancelled or failed.
Outcome renderFrames(const RecordingReader& rec, const QString& dir, QSize size,
                     const PluginRegistry& registry, const Exporters::Options& opts,
                     std::uint64_t total) {
    QString note;
    OffscreenRenderer renderer(sceneInfoOfRecording(rec, registry, &note), size);
    if (!renderer.viewport()->scene())
        return failed(tr("the recording has no scene to show"));
    if (!renderer.viewport()->textureProblems().isEmpty())
        return failed(renderer.viewport()->textureProblems().join(QStringLiteral("; ")));
    // The camera stored with the scene, as the window and --grab show it.
    if (const auto desc = descriptionOfRecording(rec, registry, nullptr); desc && desc->hasCamera) {
        renderer.viewport()->setHomeCamera(desc->camera);
        renderer.viewport()->resetView();
    }
    renderer.settle();
    Exporters::Exported r;
    for (std::uint64_t k = 0; k < rec.frameCount(); ++k) {
        if (!keepGoing(opts, k, total))
            return cancelled();
        auto frame = std::make_shared<FrameSnapshot>();
        if (Status read = rec.readFrame(k, frame.get()); !read)
            return failed(read.error());
        const QImage img = renderer.render(frame);
        if (img.isNull())
            return failed(tr("no frame was rendered (Qt 3D needs an OpenGL-capable display, "
                             "e.g. xvfb-run)"));
        const QString file =
            QDir(dir).filePath(QStringLiteral("frame_%1.png").arg(k, 5, 10, QLatin1Char('0')));
        QFile f(file);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered) || !img.save(&f, "PNG"))
            return Failure::io(SafeFile::writeError(f, file));
        r.files << file;
    }
    keepGoing(opts, rec.frameCount(), total); // the last frame is done (MP4: encoding is next)
    return r;
}
} // namespace

std::optional<Format> formatFromName(const QString& name) {
    if (name == QLatin1String("obj-pc2") || name == QLatin1String("obj"))
        return Format::ObjPc2;
    if (name == QLatin1String("png"))
        return Format::Png;
    if (name == QLatin1String("mp4"))
        return Format::Mp4;
    return std::nullopt;
}

QString formatName(Format f) {
    switch (f) {
    case Format::ObjPc2:
        return QStringLiteral("obj-pc2");
    case Format::Png:
        return QStringLiteral("png");
    case Format::Mp4:
        return QStringLiteral("mp4");
    }
    return {};
}

QString ffmpeg() {
    return QStandardPaths::findExecutable(QStringLiteral("ffmpeg"));
}

Outcome run(const RecordingReader& rec, Format format, const QString& out, QSize size,
            const PluginRegistry& registry, const Exporters::Options& opts) {
    if (format == Format::ObjPc2)
        return Exporters::exportObjPc2(rec, out, opts);
    const QFileInfo target(out);
    if (!target.absoluteDir().exists())
        return failed(tr("folder '%1' does not exist").arg(target.absolutePath()));
    const std::uint64_t frames = rec.frameCount();

    if (format == Format::Png) {
        if (target.isFile())
            return failed(tr("'%1' is a file, not a folder").arg(out));
        if (target.isDir() && !QDir(out).isEmpty())
            return failed(tr("folder '%1' is not empty").arg(out));
        // A fresh folder of our own: an existing OUT.part (someone else's) is never touched,
        // and only this folder is removed on failure.
        const Result<QString> made = SafeFile::createTemporaryFolder(target.absoluteFilePath());
        if (!made)
            return made.failure();
        const QString part = *made;
        Outcome r = renderFrames(rec, part, size, registry, opts, frames);
        if (!r) {
            QDir(part).removeRecursively();
            return r;
        }
        if (target.isDir())
            QDir().rmdir(target.absoluteFilePath());
        if (!QDir().rename(part, target.absoluteFilePath())) {
            QDir(part).removeRecursively();
            return failed(tr("cannot rename '%1' to '%2'").arg(part, out));
        }
        for (QString& f : r->files)
            f.replace(part, target.absoluteFilePath());
        return r;
    }

    // MP4: frames into a temporary folder, then ffmpeg.
    const QString encoder = ffmpeg();
    if (encoder.isEmpty())
        return failed(tr("ffmpeg is not installed: MP4 export needs it (export a PNG sequence "
                         "instead)"));
    if (target.isDir())
        return failed(tr("'%1' is a folder, not a file").arg(out));
    QTemporaryDir tmp(QDir::tempPath() + QStringLiteral("/telar-export-XXXXXX"));
    if (!tmp.isValid())
        return failed(tr("cannot create a temporary folder: %1").arg(tmp.errorString()));
    Outcome r = renderFrames(rec, tmp.path(), size, registry, opts, frames + 1);
    if (!r)
        return r;
    // A fresh, exclusively created name for ffmpeg to fill: never a planted link, never a
    // file of someone else's.
    Result<SafeFile::Temporary> temp = SafeFile::createTemporary(target.absoluteFilePath());
    if (!temp)
        return temp.failure();
    temp->file->close();
    const QString part = temp->path;
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    const double fps = rec.info().fps > 0.0 ? rec.info().fps : 30.0;
    p.start(encoder,
            {QStringLiteral("-y"), QStringLiteral("-loglevel"), QStringLiteral("error"),
             QStringLiteral("-framerate"), QString::number(fps), QStringLiteral("-i"),
             QDir(tmp.path()).filePath(QStringLiteral("frame_%05d.png")), QStringLiteral("-vf"),
             QStringLiteral("scale=trunc(iw/2)*2:trunc(ih/2)*2"), QStringLiteral("-c:v"),
             QStringLiteral("libx264"), QStringLiteral("-pix_fmt"), QStringLiteral("yuv420p"),
             QStringLiteral("-f"), QStringLiteral("mp4"), part});
    if (!p.waitForStarted(10000)) {
        QFile::remove(part);
        return failed(tr("cannot start ffmpeg (%1)").arg(encoder));
    }
    while (!p.waitForFinished(100)) {
        if (!keepGoing(opts, frames, frames + 1)) {
            p.kill();
            p.waitForFinished(5000);
            QFile::remove(part);
            return cancelled();
        }
    }
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        QFile::remove(part);
        return failed(
            tr("ffmpeg failed: %1")
                .arg(QString::fromLocal8Bit(p.readAll()).trimmed().section(QLatin1Char('\n'), -1)));
    }
    if (const Status moved = SafeFile::replace(part, target.absoluteFilePath()); !moved) {
        QFile::remove(part);
        return moved.failure();
    }
    keepGoing(opts, frames + 1, frames + 1);
    Exporters::Exported done;
    done.files << target.absoluteFilePath();
    return done;
}

} // namespace telar::desktop::RecordingExport
