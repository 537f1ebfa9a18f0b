// OBJ + PC2 export: byte layout, values, cancellation.
#include "RecordingTestData.h"
#include "recording/Exporters.h"
#include "recording/LittleEndianReader.h"
#include "recording/RecordingReader.h"
#include "recording/RecordingWriter.h"

#include <QBuffer>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QUrl>

#include <gtest/gtest.h>

#include <atomic>

using namespace telar;

namespace {
QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
} // namespace

TEST(Exporters, ObjAndPc2HaveTheDocumentedLayout) {
    RecordingReader rec;
    ASSERT_TRUE(rec.openBytes(test::sampleRecording(10)));
    QTemporaryDir tmp;
    const QString out = tmp.filePath("out");
    std::uint64_t lastDone = 0, calls = 0;
    Exporters::Options opts;
    opts.progress = [&](std::uint64_t done, std::uint64_t total) {
        EXPECT_EQ(total, 10u);
        EXPECT_GE(done, lastDone);
        lastDone = done;
        ++calls;
        return true;
    };
    const auto res = Exporters::exportObjPc2(rec, out, opts);
    ASSERT_TRUE(res.ok()) << res.error().toStdString();
    EXPECT_EQ(lastDone, 10u);
    EXPECT_EQ(calls, 11u);
    QStringList names = QDir(out).entryList(QDir::Files, QDir::Name);
    // The sample's texture is a resource this test does not have: a material without it.
    EXPECT_EQ(names, QStringList({"flag.mtl", "flag.obj", "flag.pc2", "small_one.mtl",
                                  "small_one.obj", "small_one.pc2"}));
    EXPECT_EQ(res->files.size(), 6);
    // ... and the export says so (issue 17 point 8: never silently dropped).
    ASSERT_EQ(res->warnings.size(), 1) << res->warnings.join('\n').toStdString();
    EXPECT_TRUE(res->warnings[0].contains(":/scenes/flag/spain.png"))
        << res->warnings[0].toStdString();
    EXPECT_TRUE(res->warnings[0].contains("flag.mtl")) << res->warnings[0].toStdString();

    const RecordingInfo info = test::sampleInfo();
    const QByteArray pc2 = readAll(out + "/flag.pc2");
    ASSERT_EQ(pc2.size(), 32 + 10 * 12 * 12);
    EXPECT_EQ(pc2.left(12), QByteArray("POINTCACHE2\0", 12));
    LittleEndianReader r(pc2);
    r.skip(12);
    EXPECT_EQ(r.i32(), 1);    // version
    EXPECT_EQ(r.i32(), 12);   // points
    EXPECT_EQ(r.f32(), 0.0f); // start frame
    EXPECT_EQ(r.f32(), 1.0f); // sampling
    EXPECT_EQ(r.i32(), 10);   // samples
    for (std::uint64_t k = 0; k < 10; ++k) {
        const FrameSnapshot f = test::sampleFrame(info, k);
        for (float want : f.cloths[0].positions)
            ASSERT_EQ(r.f32(), want) << "sample " << k;
    }
    EXPECT_EQ(r.left(), 0);
    EXPECT_FALSE(r.failed());

    const QList<QByteArray> lines = readAll(out + "/flag.obj").split('\n');
    int v = 0, vt = 0, faces = 0;
    const FrameSnapshot f0 = test::sampleFrame(info, 0);
    for (const QByteArray& line : lines) {
        const QList<QByteArray> w = line.split(' ');
        if (w[0] == "v") {
            ASSERT_EQ(w.size(), 4);
            for (int k = 0; k < 3; ++k)
                EXPECT_EQ(w[k + 1].toFloat(), f0.cloths[0].positions[std::size_t(3 * v + k)]);
            ++v;
        } else if (w[0] == "vt") {
            EXPECT_EQ(w[1].toFloat(), info.cloths[0].uvs[std::size_t(vt)][0]);
            ++vt;
        } else if (w[0] == "f") {
            ASSERT_EQ(w.size(), 4);
            const auto& t = info.cloths[0].triangles[std::size_t(faces)];
            for (int k = 0; k < 3; ++k) {
                const QByteArray n = QByteArray::number(t[std::size_t(k)] + 1);
                EXPECT_EQ(w[k + 1], n + "/" + n);
            }
            ++faces;
        }
    }
    EXPECT_EQ(v, 12);
    EXPECT_EQ(vt, 12);
    EXPECT_EQ(faces, 12);
}

namespace {
/// A 3-frame recording whose cloth 0 has `texture` as its texture.
QByteArray recordingWithTexture(const QString& texture) {
    RecordingInfo info = test::sampleInfo();
    info.look.cloths[0].texture = texture;
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    RecordingWriter w;
    QString error;
    if (!w.open(&buf, info).into(&error))
        return {};
    for (std::uint64_t k = 0; k < 3; ++k)
        if (!w.addFrame(test::sampleFrame(info, k)).into(&error))
            return {};
    return w.finish().into(&error) ? bytes : QByteArray();
}
} // namespace

TEST(Exporters, ObjHasAMaterialAndItsTextureBesideIt) {
    QTemporaryDir tmp;
    const QByteArray png = "\x89PNG\r\n\x1a\n-not-decoded-by-the-exporter";
    const QString texture = tmp.filePath("print.png");
    {
        QFile f(texture);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(png);
    }
    const QByteArray bytes = recordingWithTexture(texture);
    ASSERT_FALSE(bytes.isEmpty()) << "the sample recording could not be written";
    RecordingReader rec;
    ASSERT_TRUE(rec.openBytes(bytes));
    const QString out = tmp.filePath("out");
    const auto res = Exporters::exportObjPc2(rec, out);
    ASSERT_TRUE(res.ok()) << res.error().toStdString();
    // The texture travels with the OBJ, and nothing points at a path of this machine.
    EXPECT_EQ(readAll(out + "/flag_texture.png"), png);
    const QByteArray obj = readAll(out + "/flag.obj");
    EXPECT_TRUE(obj.contains("mtllib flag.mtl\n"));
    EXPECT_TRUE(obj.contains("usemtl flag\n"));
    EXPECT_FALSE(obj.contains(texture.toUtf8()));
    const QByteArray mtl = readAll(out + "/flag.mtl");
    EXPECT_TRUE(mtl.contains("newmtl flag\n"));
    EXPECT_TRUE(mtl.contains("map_Kd flag_texture.png\n")) << mtl.toStdString();
    // The untextured cloth gets its colour (#ff0000).
    EXPECT_TRUE(readAll(out + "/small_one.mtl").contains("Kd 1 0 0\n"));
}

TEST(Exporters, ATextureThatCannotBeCopiedIsReportedAndNamedInTheMaterial) {
    // Issue 17 point 8: a missing, unreadable or non-file texture is not silently dropped
    // from the .mtl: the result carries a warning line per cloth and the .mtl says why.
    QTemporaryDir tmp;
    const QString missing = tmp.filePath("gone/print.png");
    const QString folder = tmp.filePath("a-folder.png");
    ASSERT_TRUE(QDir().mkpath(folder));
    for (const QString& texture : {missing, QUrl::fromLocalFile(missing).toString(), folder}) {
        SCOPED_TRACE(texture.toStdString());
        RecordingReader rec;
        ASSERT_TRUE(rec.openBytes(recordingWithTexture(texture)));
        const QString out = tmp.filePath("out");
        QDir(out).removeRecursively();
        const auto res = Exporters::exportObjPc2(rec, out);
        ASSERT_TRUE(res.ok()) << res.error().toStdString() << " (the geometry is still exported)";
        ASSERT_EQ(res->warnings.size(), 1) << res->warnings.join('\n').toStdString();
        const QString w = res->warnings[0];
        EXPECT_TRUE(w.contains(texture)) << w.toStdString();
        EXPECT_TRUE(w.contains("flag.mtl")) << w.toStdString();
        EXPECT_TRUE(w.contains(texture == folder ? "folder" : "No such file"))
            << "says why: " << w.toStdString();
        EXPECT_TRUE(QDir(out).entryList({QStringLiteral("*_texture.*")}).isEmpty());
        const QByteArray mtl = readAll(out + "/flag.mtl");
        EXPECT_TRUE(mtl.contains("# texture 'print.png' not exported: ") ||
                    mtl.contains("# texture 'a-folder.png' not exported: "))
            << mtl.toStdString();
        EXPECT_FALSE(mtl.contains("map_Kd")) << mtl.toStdString();
        EXPECT_FALSE(mtl.contains(tmp.path().toUtf8())) << "no path of this machine";
        EXPECT_TRUE(mtl.contains("newmtl flag\n"));
    }
    // A texture that is there gives no warning.
    QFile ok(tmp.filePath("print.png"));
    ASSERT_TRUE(ok.open(QIODevice::WriteOnly));
    ok.write("\x89PNG\r\n\x1a\n");
    ok.close();
    RecordingReader rec;
    ASSERT_TRUE(rec.openBytes(recordingWithTexture(ok.fileName())));
    const auto res = Exporters::exportObjPc2(rec, tmp.filePath("fine"));
    ASSERT_TRUE(res.ok()) << res.error().toStdString();
    EXPECT_TRUE(res->warnings.isEmpty()) << res->warnings.join('\n').toStdString();
    EXPECT_TRUE(readAll(tmp.filePath("fine/flag.mtl")).contains("map_Kd flag_texture.png\n"));
}

TEST(Exporters, CancelledExportLeavesNothing) {
    RecordingReader rec;
    ASSERT_TRUE(rec.openBytes(test::sampleRecording(10)));
    QTemporaryDir tmp;
    // Into a new folder: the folder goes too.
    Exporters::Options opts;
    opts.progress = [](std::uint64_t done, std::uint64_t) { return done < 5; };
    const QString fresh = tmp.filePath("fresh");
    auto res = Exporters::exportObjPc2(rec, fresh, opts);
    EXPECT_FALSE(res.ok());
    EXPECT_TRUE(res.cancelled());
    EXPECT_FALSE(QDir(fresh).exists());
    // Into an existing folder: its other files stay, nothing is added.
    const QString existing = tmp.filePath("existing");
    QDir().mkpath(existing);
    QFile keep(existing + "/keep.txt");
    ASSERT_TRUE(keep.open(QIODevice::WriteOnly));
    keep.close();
    std::atomic<bool> cancel{true};
    Exporters::Options opts2;
    opts2.cancel = &cancel;
    res = Exporters::exportObjPc2(rec, existing, opts2);
    EXPECT_TRUE(res.cancelled());
    EXPECT_EQ(QDir(existing).entryList(QDir::Files), QStringList({"keep.txt"}));
}

TEST(Exporters, FailureIsOneLine) {
    RecordingReader rec;
    ASSERT_TRUE(rec.openBytes(test::sampleRecording(2)));
    QTemporaryDir tmp;
    QFile blocker(tmp.filePath("file"));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const auto res = Exporters::exportObjPc2(rec, tmp.filePath("file/sub"));
    EXPECT_FALSE(res.ok());
    EXPECT_FALSE(res.cancelled());
    EXPECT_FALSE(res.error().isEmpty());
    EXPECT_FALSE(res.error().contains('\n'));
}

TEST(Exporters, ClothFileNamesAreSafeAndUnique) {
    QStringList taken;
    EXPECT_EQ(Exporters::clothFileName("flag", 0, &taken), "flag");
    EXPECT_EQ(Exporters::clothFileName("Flag", 1, &taken), "Flag_2");
    EXPECT_EQ(Exporters::clothFileName("../etc/passwd", 2, &taken), "_etc_passwd");
    EXPECT_EQ(Exporters::clothFileName("", 3, &taken), "cloth3");
}
