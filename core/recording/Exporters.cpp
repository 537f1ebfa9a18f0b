#include "Exporters.h"

#include "LittleEndianWriter.h"
#include "RecordingReader.h"
#include "io/PrintableText.h"
#include "io/SafeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QUrl>

#include <cstdio>
#include <memory>
#include <vector>

namespace telar::Exporters {
namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("Exporters", s);
}

/// Output files under fresh temporary names (created exclusively, SafeFile), renamed on
/// commit() and removed otherwise. Only the temporaries created here are ever removed.
class PendingFiles {
public:
    ~PendingFiles() { discard(); }
    Result<QFile*> add(const QString& finalPath) {
        Result<SafeFile::Temporary> t = SafeFile::createTemporary(finalPath);
        if (!t)
            return t.failure();
        finals_ << finalPath;
        files_.push_back(std::move(t).value());
        return files_.back().file.get();
    }
    Status commit() {
        for (auto& t : files_)
            t.file->close(); // unbuffered: every write has already reached the OS
        for (std::size_t i = 0; i < files_.size(); ++i) {
            if (Status moved = SafeFile::replace(files_[i].path, finals_[qsizetype(i)]); !moved)
                return moved;
            files_[i].file.reset(); // in place now: not a temporary to remove any more
        }
        files_.clear();
        return Status::success();
    }
    void discard() {
        for (auto& t : files_)
            t.discard();
        files_.clear();
    }
    QStringList finals() const { return finals_; }

private:
    std::vector<SafeFile::Temporary> files_;
    QStringList finals_;
};

QByteArray number(float v) {
    // %.9g round-trips binary32 exactly, so the OBJ's frame 0 equals the PC2's sample 0.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(v));
    return QByteArray(buf);
}

constexpr qint64 kMaxTexture = 64ll * 1024 * 1024;

/// The file a look's texture names: a Qt resource (":/..."; "qrc:/..." too), a file: URL,
/// or a path.
QString textureSource(const QString& texture) {
    if (texture.startsWith(QLatin1String("qrc:")))
        return texture.mid(3);
    if (texture.startsWith(QLatin1String("file:")))
        return QUrl(texture).toLocalFile();
    return texture;
}

/// The cloth's texture beside the OBJ: "<base>_texture.<ext>". Empty when it has none, or
/// when it cannot be copied: then *problem says why (the material keeps its colour only,
/// and the export says so).
QString textureCopyName(const ClothLook& look, const QString& base, QString* problem) {
    problem->clear();
    if (look.texture.isEmpty())
        return {};
    const QString path = textureSource(look.texture);
    const QFileInfo src(path);
    if (path.startsWith(QLatin1Char(':'))) {
        if (!src.isFile())
            *problem = tr("not a resource of this program");
    } else if (const QString why = SafeFile::whyNotRegular(path); !why.isEmpty()) {
        *problem = why;
    } else if (!src.isReadable()) {
        *problem = tr("cannot be read");
    }
    if (problem->isEmpty() && src.size() > kMaxTexture)
        *problem = tr("too large (%1 bytes; at most %2)").arg(src.size()).arg(kMaxTexture);
    if (!problem->isEmpty())
        return {};
    const QString ext = src.suffix().isEmpty() ? QStringLiteral("png") : src.suffix().toLower();
    return QFileInfo(base).fileName() + QStringLiteral("_texture.") + ext;
}

QByteArray colourText(const QString& name) {
    // "#rrggbb" → "r g b" in 0..1; white otherwise (QtCore only: no QColor here).
    bool ok = name.size() == 7 && name.startsWith(QLatin1Char('#'));
    const uint rgb = ok ? name.mid(1).toUInt(&ok, 16) : 0;
    if (!ok)
        return "1 1 1";
    return number(float((rgb >> 16) & 0xff) / 255.0f) + ' ' +
           number(float((rgb >> 8) & 0xff) / 255.0f) + ' ' + number(float(rgb & 0xff) / 255.0f);
}

/// A material per cloth (Wavefront MTL): its texture as map_Kd when it has one; a texture
/// that could not be copied is named in a comment (`missing`: why).
QByteArray mtlText(const QByteArray& material, const ClothLook& look, const QString& texture,
                   const QString& missing) {
    QByteArray m = "# Telar material\n";
    if (!missing.isEmpty())
        m += "# texture '" + printable(QFileInfo(textureSource(look.texture)).fileName()).toUtf8() +
             "' not exported: " + printable(missing).toUtf8() + "\n";
    m += "newmtl " + material + "\n";
    m += "Ka 0.2 0.2 0.2\nKd " +
         (texture.isEmpty() ? colourText(look.color) : QByteArray("1 1 1")) +
         "\nKs 0.05 0.05 0.05\nNs 6\nd 1\nillum 2\n";
    if (!texture.isEmpty())
        m += "map_Kd " + texture.toUtf8() + "\n";
    return m;
}

QByteArray objText(const RecordingInfo& info, int ci, const FrameSnapshot& f0,
                   const QString& mtlFile) {
    const RecordingInfo::Cloth& c = info.cloths[std::size_t(ci)];
    QByteArray o;
    o.reserve(qsizetype(c.vertexCount) * 64 + qsizetype(c.triangles.size()) * 32);
    // Names come from the file: printable() keeps a newline in one from starting an OBJ line.
    o += "# Telar " + printable(info.appVersion).toUtf8() + " export: scene '" +
         printable(info.sceneId).toUtf8() + "', cloth '" + printable(c.name).toUtf8() +
         "', frame 0\n";
    o += "# " + QByteArray::number(c.vertexCount) +
         " vertices in recording order; animate "
         "with the .pc2 point cache beside it. Units: metres, y up.\n";
    const ClothLook look =
        std::size_t(ci) < info.look.cloths.size() ? info.look.cloths[std::size_t(ci)] : ClothLook{};
    QByteArray objName = printable(c.name).toUtf8();
    for (char& ch : objName)
        if (ch == ' ' || ch == '\t')
            ch = '_';
    if (objName.isEmpty())
        objName = QByteArray("cloth") + QByteArray::number(ci);
    o += "mtllib " + mtlFile.toUtf8() + "\n";
    o += "o " + objName + "\n";
    const std::vector<float>& p = f0.cloths[std::size_t(ci)].positions;
    for (std::uint32_t v = 0; v < c.vertexCount; ++v)
        o += "v " + number(p[3 * v]) + ' ' + number(p[3 * v + 1]) + ' ' + number(p[3 * v + 2]) +
             '\n';
    for (const auto& uv : c.uvs)
        o += "vt " + number(uv[0]) + ' ' + number(uv[1]) + '\n';
    o += "usemtl " + objName + "\n";
    o += "s 1\n";
    for (const auto& t : c.triangles) {
        o += 'f';
        for (std::uint32_t i : t) {
            const QByteArray n = QByteArray::number(i + 1);
            o += ' ' + n + '/' + n;
        }
        o += '\n';
    }
    return o;
}

QByteArray pc2Header(std::uint32_t points, std::uint64_t samples) {
    QByteArray h;
    LittleEndianWriter w(&h);
    w.bytes("POINTCACHE2\0", 12);
    w.i32(1);
    w.i32(std::int32_t(points));
    w.f32(0.0f); // start frame: sample k is frame k of the recording
    w.f32(1.0f); // sampling: one sample per recorded frame
    w.i32(std::int32_t(samples));
    return h;
}

} // namespace

QString clothFileName(const QString& name, int index, QStringList* taken) {
    QString s;
    for (QChar ch : name)
        s += (ch.isLetterOrNumber() || ch == '-' || ch == '_' || ch == '.') ? ch : QChar('_');
    while (s.startsWith('.'))
        s.remove(0, 1);
    if (s.isEmpty())
        s = QStringLiteral("cloth%1").arg(index);
    QString unique = s;
    for (int n = 2; taken->contains(unique, Qt::CaseInsensitive); ++n)
        unique = QStringLiteral("%1_%2").arg(s).arg(n);
    taken->append(unique);
    return unique;
}

Result<Exported> exportObjPc2(const RecordingReader& rec, const QString& outDir,
                              const Options& opts) {
    const RecordingInfo& info = rec.info();
    if (!rec.isOpen())
        return Failure{tr("no recording is open")};
    if (rec.frameCount() == 0)
        return Failure{tr("%1: the recording has no frames to export").arg(rec.name())};
    if (info.cloths.empty())
        return Failure{tr("%1: the recording has no cloth to export").arg(rec.name())};
    if (rec.frameCount() > 0x7FFFFFFFull)
        return Failure{tr("%1: too many frames for a PC2 file").arg(rec.name())};
    QDir dir(outDir);
    const bool created = !dir.exists();
    if (created && !QDir().mkpath(outDir))
        return Failure::io(tr("%1: cannot create the folder").arg(outDir));
    PendingFiles pending;
    // Every failure below leaves nothing behind: the temporaries and a folder made here go.
    auto fail = [&](Failure f) {
        pending.discard();
        if (created)
            QDir().rmdir(outDir); // only if still empty
        return f;
    };

    Exported done;
    std::vector<QFile*> pc2;
    QStringList taken;
    const auto frames = rec.frameCount();
    for (std::size_t ci = 0; ci < info.cloths.size(); ++ci) {
        const QString base = dir.filePath(clothFileName(info.cloths[ci].name, int(ci), &taken));
        const Result<QFile*> f = pending.add(base + QStringLiteral(".pc2"));
        if (!f)
            return fail(Failure::io(f.error()));
        if (!SafeFile::writeAll(**f, pc2Header(info.cloths[ci].vertexCount, frames)))
            return fail(Failure::io(SafeFile::writeError(**f, base + QStringLiteral(".pc2"))));
        pc2.push_back(*f);
    }

    FrameSnapshot frame;
    QByteArray buf;
    for (std::uint64_t k = 0; k < frames; ++k) {
        if ((opts.cancel && opts.cancel->load()) || (opts.progress && !opts.progress(k, frames)))
            return fail(Failure::cancelled());
        if (Status read = rec.readFrame(k, &frame, false); !read)
            return fail(read.failure());
        if (k == 0) {
            for (std::size_t ci = 0; ci < info.cloths.size(); ++ci) {
                const QString base = pending.finals()[qsizetype(ci)].chopped(4);
                const QString objPath = base + ".obj";
                const ClothLook look =
                    ci < info.look.cloths.size() ? info.look.cloths[ci] : ClothLook{};
                // The material and the texture beside the OBJ, so Blender finds them.
                QString missing;
                const QString texture = textureCopyName(look, base, &missing);
                if (!missing.isEmpty())
                    done.warnings << tr("%1: the texture '%2' was not exported (%3); the "
                                        "material has the cloth's colour only")
                                         .arg(QFileInfo(base).fileName() + QStringLiteral(".mtl"),
                                              printable(look.texture), missing);
                if (!texture.isEmpty()) {
                    const QString src = textureSource(look.texture);
                    // No temporary file for the copy is the system's fault (exit 4); a
                    // texture that cannot be read is the texture's (below, exit 2).
                    const Result<QFile*> copy = pending.add(dir.filePath(texture));
                    if (!copy)
                        return fail(Failure::io(copy.error()));
                    QByteArray bytes;
                    QString readError;
                    if (src.startsWith(QLatin1Char(':'))) { // a Qt resource: Qt's own bytes
                        QFile resource(src);
                        if (resource.open(QIODevice::ReadOnly) && resource.size() <= kMaxTexture)
                            bytes = resource.readAll();
                        else
                            readError = tr("%1: not an embedded resource").arg(src);
                    } else if (Result<QByteArray> read = SafeFile::readAll(src, kMaxTexture)) {
                        bytes = std::move(read).value();
                    } else {
                        readError = read.error();
                    }
                    if (bytes.isEmpty() || !SafeFile::writeAll(**copy, bytes))
                        return fail(Failure{tr("%1: cannot copy the texture '%2'%3")
                                                .arg(dir.filePath(texture), look.texture,
                                                     readError.isEmpty()
                                                         ? QString()
                                                         : QStringLiteral(": ") + readError)});
                }
                QByteArray material = printable(info.cloths[ci].name).toUtf8();
                for (char& ch : material)
                    if (ch == ' ' || ch == '\t')
                        ch = '_';
                if (material.isEmpty())
                    material = QByteArray("cloth") + QByteArray::number(int(ci));
                const QString mtlName = QFileInfo(base).fileName() + QStringLiteral(".mtl");
                const Result<QFile*> mtl = pending.add(dir.filePath(mtlName));
                if (!mtl)
                    return fail(Failure::io(mtl.error()));
                if (!SafeFile::writeAll(**mtl, mtlText(material, look, texture, missing)))
                    return fail(Failure::io(SafeFile::writeError(**mtl, dir.filePath(mtlName))));
                const Result<QFile*> obj = pending.add(objPath);
                if (!obj)
                    return fail(Failure::io(obj.error()));
                if (!SafeFile::writeAll(**obj, objText(info, int(ci), frame, mtlName)))
                    return fail(Failure::io(SafeFile::writeError(**obj, objPath)));
            }
        }
        for (std::size_t ci = 0; ci < info.cloths.size(); ++ci) {
            const std::vector<float>& p = frame.cloths[ci].positions;
            buf.clear();
            LittleEndianWriter w(&buf);
            if constexpr (Q_BYTE_ORDER == Q_LITTLE_ENDIAN)
                w.bytes(reinterpret_cast<const char*>(p.data()), qsizetype(p.size() * 4));
            else
                for (float x : p)
                    w.f32(x);
            if (!SafeFile::writeAll(*pc2[ci], buf))
                return fail(
                    Failure::io(SafeFile::writeError(*pc2[ci], pending.finals()[qsizetype(ci)])));
        }
    }
    if (opts.progress)
        opts.progress(frames, frames);
    const QStringList finals = pending.finals();
    if (Status moved = pending.commit(); !moved) {
        pending.discard();
        return Failure::io(moved.error());
    }
    done.files = finals;
    return done;
}

} // namespace telar::Exporters
