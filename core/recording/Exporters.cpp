#include "Exporters.h"

#include "LittleEndianWriter.h"
#include "RecordingReader.h"
#include "io/PrintableText.h"
#include "io/SafeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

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
    QFile* add(const QString& finalPath, QString* error) {
        SafeFile::Temporary t = SafeFile::createTemporary(finalPath, error);
        if (!t)
            return nullptr;
        finals_ << finalPath;
        files_.push_back(std::move(t));
        return files_.back().file.get();
    }
    bool commit(QString* error) {
        for (auto& t : files_)
            t.file->close(); // unbuffered: every write has already reached the OS
        for (std::size_t i = 0; i < files_.size(); ++i) {
            if (!SafeFile::replace(files_[i].path, finals_[qsizetype(i)], error))
                return false;
            files_[i].file.reset(); // in place now: not a temporary to remove any more
        }
        files_.clear();
        return true;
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

QByteArray objText(const RecordingInfo& info, int ci, const FrameSnapshot& f0) {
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
    if (!look.texture.isEmpty())
        o += "# texture: " + printable(look.texture).toUtf8() + "\n";
    QByteArray objName = printable(c.name).toUtf8();
    for (char& ch : objName)
        if (ch == ' ' || ch == '\t')
            ch = '_';
    o += "o " + (objName.isEmpty() ? QByteArray("cloth") + QByteArray::number(ci) : objName) + "\n";
    const std::vector<float>& p = f0.cloths[std::size_t(ci)].positions;
    for (std::uint32_t v = 0; v < c.vertexCount; ++v)
        o += "v " + number(p[3 * v]) + ' ' + number(p[3 * v + 1]) + ' ' + number(p[3 * v + 2]) +
             '\n';
    for (const auto& uv : c.uvs)
        o += "vt " + number(uv[0]) + ' ' + number(uv[1]) + '\n';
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

Result exportObjPc2(const RecordingReader& rec, const QString& outDir, const Options& opts) {
    Result r;
    const RecordingInfo& info = rec.info();
    if (!rec.isOpen()) {
        r.error = tr("no recording is open");
        return r;
    }
    if (rec.frameCount() == 0) {
        r.error = tr("%1: the recording has no frames to export").arg(rec.name());
        return r;
    }
    if (info.cloths.empty()) {
        r.error = tr("%1: the recording has no cloth to export").arg(rec.name());
        return r;
    }
    if (rec.frameCount() > 0x7FFFFFFFull) {
        r.error = tr("%1: too many frames for a PC2 file").arg(rec.name());
        return r;
    }
    QDir dir(outDir);
    const bool created = !dir.exists();
    if (created && !QDir().mkpath(outDir)) {
        r.error = tr("%1: cannot create the folder").arg(outDir);
        r.ioError = true;
        return r;
    }
    auto removeCreatedDir = [&] {
        if (created)
            QDir().rmdir(outDir); // only if still empty
    };

    PendingFiles pending;
    std::vector<QFile*> pc2;
    QStringList taken;
    const auto frames = rec.frameCount();
    for (std::size_t ci = 0; ci < info.cloths.size(); ++ci) {
        const QString base = dir.filePath(clothFileName(info.cloths[ci].name, int(ci), &taken));
        QFile* f = pending.add(base + QStringLiteral(".pc2"), &r.error);
        if (!f || !SafeFile::writeAll(*f, pc2Header(info.cloths[ci].vertexCount, frames))) {
            r.ioError = true;
            if (f)
                r.error = SafeFile::writeError(*f, base + QStringLiteral(".pc2"));
            pending.discard();
            removeCreatedDir();
            return r;
        }
        pc2.push_back(f);
    }

    FrameSnapshot frame;
    QByteArray buf;
    for (std::uint64_t k = 0; k < frames; ++k) {
        if ((opts.cancel && opts.cancel->load()) || (opts.progress && !opts.progress(k, frames))) {
            r.cancelled = true;
            pending.discard();
            removeCreatedDir();
            return r;
        }
        if (!rec.readFrame(k, &frame, &r.error, false)) {
            pending.discard();
            removeCreatedDir();
            return r;
        }
        if (k == 0) {
            for (std::size_t ci = 0; ci < info.cloths.size(); ++ci) {
                const QString objPath = pending.finals()[qsizetype(ci)].chopped(4) + ".obj";
                QFile* obj = pending.add(objPath, &r.error);
                const QByteArray text = obj ? objText(info, int(ci), frame) : QByteArray();
                if (!obj || !SafeFile::writeAll(*obj, text)) {
                    r.ioError = true;
                    if (obj)
                        r.error = SafeFile::writeError(*obj, objPath);
                    pending.discard();
                    removeCreatedDir();
                    return r;
                }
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
            if (!SafeFile::writeAll(*pc2[ci], buf)) {
                r.ioError = true;
                r.error = SafeFile::writeError(*pc2[ci], pending.finals()[qsizetype(ci)]);
                pending.discard();
                removeCreatedDir();
                return r;
            }
        }
    }
    if (opts.progress)
        opts.progress(frames, frames);
    const QStringList finals = pending.finals();
    if (!pending.commit(&r.error)) {
        r.ioError = true;
        pending.discard();
        return r;
    }
    r.ok = true;
    r.files = finals;
    return r;
}

} // namespace telar::Exporters
