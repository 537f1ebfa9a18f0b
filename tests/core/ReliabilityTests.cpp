// Issue 16: hostile paths, lost frames, bounded work, honest labels, write errors that say
// why, and names that cannot inject lines. Each test names the behaviour it checks.
#include "CliSupport.h"
#include "RecordingTestData.h"
#include "TestSupport.h"

#include "io/PrintableText.h"
#include "io/SafeFile.h"
#include "params/ParamSchema.h"
#include "recording/Crc32.h"
#include "recording/Exporters.h"
#include "recording/RecordingCodec.h"
#include "recording/RecordingFormat.h"
#include "recording/RecordingReader.h"
#include "recording/RecordingWriter.h"
#include "recording/RunRecorder.h"
#include "runner/RunScene.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QBuffer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QtEndian>

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace telar;
using test::sampleFrame;
using test::sampleInfo;
using test::sampleRecording;
using test::testRegistry;

namespace {

using CliResult = test::CliRun;

/// Runs telar-cli with the test plugins; `fileSizeLimit` > 0 sets RLIMIT_FSIZE in the child
/// (with SIGXFSZ ignored, so a write past it fails with EFBIG as on a full disk).
CliResult cli(const QStringList& args, rlim_t fileSizeLimit = 0) {
    test::CliOptions o;
    o.timeoutMs = 60000;
    if (fileSizeLimit > 0)
        o.childSetup = [fileSizeLimit] {
            std::signal(SIGXFSZ, SIG_IGN);
            struct rlimit rl = {fileSizeLimit, fileSizeLimit};
            setrlimit(RLIMIT_FSIZE, &rl);
        };
    return test::runCli(args, o);
}

QString makeFifo(const QTemporaryDir& dir, const char* name) {
    const QString path = dir.filePath(name);
    EXPECT_EQ(mkfifo(QFile::encodeName(path).constData(), 0600), 0);
    return path;
}

QByteArray fileBytes(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void putU32(QByteArray& b, qsizetype at, std::uint32_t v) {
    const std::uint32_t le = qToLittleEndian(v);
    std::memcpy(b.data() + at, &le, 4);
}

struct ChunkAt {
    qsizetype pos;
    RecordingFormat::ChunkHeader h;
};

std::vector<ChunkAt> chunksOf(const QByteArray& b) {
    std::vector<ChunkAt> out;
    qsizetype pos = RecordingFormat::kFileHeaderSize;
    while (pos + RecordingFormat::kChunkHeaderSize <= b.size()) {
        const auto h = RecordingFormat::decodeChunkHeader(b.constData() + pos);
        out.push_back({pos, h});
        pos += RecordingFormat::kChunkHeaderSize + qsizetype(h.length);
    }
    return out;
}

const ChunkAt& firstChunk(const std::vector<ChunkAt>& chunks, const RecordingFormat::Tag& tag,
                          int nth = 0) {
    for (const ChunkAt& c : chunks)
        if (c.h.tag == tag && nth-- == 0)
            return c;
    throw std::runtime_error("no such chunk");
}

} // namespace

// --- 2. devices and FIFOs -------------------------------------------------------------

TEST(HostilePaths, SceneFileRefusesAFifoWithoutBlocking) {
    QTemporaryDir dir;
    const QString fifo = makeFifo(dir, "scene.telar");
    QElapsedTimer clock;
    clock.start();
    const Result<SceneFile::Contents> r = SceneFile::read(fifo, testRegistry());
    EXPECT_LT(clock.elapsed(), 5000);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.error().contains(fifo)) << r.error().toStdString();
    EXPECT_TRUE(r.error().contains("FIFO")) << r.error().toStdString();
}

TEST(HostilePaths, SceneFileRefusesALinkToDevZero) {
    QTemporaryDir dir;
    const QString link = dir.filePath("zero.telar");
    ASSERT_EQ(symlink("/dev/zero", QFile::encodeName(link).constData()), 0);
    const Result<SceneFile::Contents> r = SceneFile::read(link, testRegistry());
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.error().contains("not a regular file")) << r.error().toStdString();
    EXPECT_TRUE(r.error().contains("character device")) << r.error().toStdString();
}

TEST(HostilePaths, RecordingReaderRefusesAFifoAndADevice) {
    QTemporaryDir dir;
    const QString fifo = makeFifo(dir, "rec.telarrec");
    RecordingReader r;
    EXPECT_FALSE(r.open(fifo));
    EXPECT_TRUE(r.error().contains("FIFO")) << r.error().toStdString();
    EXPECT_FALSE(r.open("/dev/zero"));
    EXPECT_TRUE(r.error().contains("not a regular file")) << r.error().toStdString();
}

TEST(HostilePaths, ReadAllStopsAtTheLimitPlusOneByte) {
    QTemporaryDir dir;
    const QString path = dir.filePath("big.telar");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(1000, 'x'));
    f.close();
    const Result<QByteArray> got = SafeFile::readAll(path, 1000);
    EXPECT_TRUE(got.ok()) << got.error().toStdString();
    EXPECT_EQ(got.ok() ? got->size() : 0, 1000);
    const Result<QByteArray> over = SafeFile::readAll(path, 999);
    EXPECT_FALSE(over.ok());
    const QString error = over.error();
    EXPECT_TRUE(error.contains("too large")) << error.toStdString();
    EXPECT_TRUE(error.contains(path)) << error.toStdString();
}

TEST(HostilePaths, ReadAllDoesNotTrustTheSizeTheFileClaims) {
    // /proc files claim size 0 and hold more: the limit holds on the bytes actually read.
    const QString path = QStringLiteral("/proc/self/maps");
    ASSERT_EQ(QFileInfo(path).size(), 0);
    const Result<QByteArray> small = SafeFile::readAll(path, 16);
    EXPECT_FALSE(small.ok());
    EXPECT_TRUE(small.error().contains("too large")) << small.error().toStdString();
    const Result<QByteArray> got = SafeFile::readAll(path, 1 << 24);
    EXPECT_TRUE(got.ok()) << got.error().toStdString();
    EXPECT_GT(got.ok() ? got->size() : 0, 16);
}

TEST(HostilePaths, CliRunOnAFifoOrDevZeroFailsAtOnceWithBadInput) {
    QTemporaryDir dir;
    const QString fifo = makeFifo(dir, "scene.telar");
    const CliResult a = cli({"run", fifo});
    EXPECT_EQ(a.code, 2) << a.err.toStdString();
    EXPECT_TRUE(a.err.contains("FIFO")) << a.err.toStdString();
    const QString link = dir.filePath("zero.telar");
    ASSERT_EQ(symlink("/dev/zero", QFile::encodeName(link).constData()), 0);
    const CliResult b = cli({"run", link});
    EXPECT_EQ(b.code, 2) << b.err.toStdString();
    EXPECT_FALSE(b.err.contains("bad_alloc")) << b.err.toStdString();
    EXPECT_TRUE(b.err.contains("not a regular file")) << b.err.toStdString();
}

// --- 3. unbounded work --------------------------------------------------------------------

TEST(BoundedWork, TinyDtIsRefusedNamingTheValue) {
    SimulationSettings s;
    s.dt = 1e-12;
    s.substeps = 1;
    const QString why = runLengthProblem(s, 2.0);
    EXPECT_TRUE(why.contains("1e-12")) << why.toStdString();
    s.dt = 0.01;
    EXPECT_TRUE(runLengthProblem(s, 2.0).isEmpty());
    const CliResult r = cli({"run", "test-cloth", "--set", "simulation.dt=1e-12"});
    EXPECT_EQ(r.code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("simulation.dt=1e-12")) << r.err.toStdString();
    EXPECT_LT(r.ms, 30000);
}

TEST(BoundedWork, BenchRefusesADtWhoseStepCountOverflows) {
    const CliResult r = cli({"bench", "--grid", "4", "--dt", "1e-300"});
    EXPECT_EQ(r.code, 2) << r.out.toStdString() << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("--dt 1e-300")) << r.err.toStdString();
}

// --- 4. temporary files ---------------------------------------------------------------------

TEST(Temporaries, APlantedPartLinkIsNotFollowed) {
    QTemporaryDir dir;
    const QString victim = dir.filePath("victim");
    {
        QFile v(victim);
        ASSERT_TRUE(v.open(QIODevice::WriteOnly));
        v.write("precious");
    }
    const QString out = dir.filePath("out.telarrec");
    ASSERT_EQ(symlink(QFile::encodeName(victim).constData(),
                      QFile::encodeName(out + ".part").constData()),
              0);
    RecordingWriter w;
    QString error;
    ASSERT_TRUE(w.open(out, sampleInfo()).into(&error)) << error.toStdString();
    EXPECT_NE(w.temporaryPath(), out + ".part");
    for (int k = 0; k < 6; ++k)
        ASSERT_TRUE(w.addFrame(sampleFrame(sampleInfo(), k)));
    ASSERT_TRUE(w.finish().into(&error)) << error.toStdString();
    EXPECT_EQ(fileBytes(victim), QByteArray("precious"));
    RecordingReader r;
    ASSERT_TRUE(r.open(out)) << r.error().toStdString();
    EXPECT_EQ(r.frameCount(), 6u);
}

TEST(Temporaries, AKilledRunsPartSurvivesTheNextRun) {
    QTemporaryDir dir;
    const QString out = dir.filePath("out.telarrec");
    // What a killed run leaves (its only copy of its frames): an unfinished recording.
    const QByteArray killed = sampleRecording(8).left(600);
    {
        QFile part(out + ".part");
        ASSERT_TRUE(part.open(QIODevice::WriteOnly));
        part.write(killed);
    }
    RecordingWriter w;
    QString error;
    ASSERT_TRUE(w.open(out, sampleInfo()).into(&error)) << error.toStdString();
    ASSERT_TRUE(w.addFrame(sampleFrame(sampleInfo(), 0)));
    EXPECT_EQ(fileBytes(out + ".part"), killed); // not truncated while the new run goes
    ASSERT_TRUE(w.finish().into(&error));
    EXPECT_EQ(fileBytes(out + ".part"), killed);
    // A second run killed mid-way leaves its own .part, which reads as unfinished.
    auto* w2 = new RecordingWriter;
    ASSERT_TRUE(w2->open(out, sampleInfo()).into(&error));
    ASSERT_TRUE(w2->addFrame(sampleFrame(sampleInfo(), 0)));
    const QString temp = w2->temporaryPath();
    EXPECT_TRUE(QFile::exists(temp));
    EXPECT_TRUE(temp.endsWith(".part"));
    w2->abort(); // removes only its own temporary
    delete w2;
    EXPECT_FALSE(QFile::exists(temp));
    EXPECT_EQ(fileBytes(out + ".part"), killed);
}

TEST(Temporaries, ObjExportDoesNotWriteThroughPlantedLinks) {
    QTemporaryDir dir;
    const QString victim = dir.filePath("victim");
    {
        QFile v(victim);
        ASSERT_TRUE(v.open(QIODevice::WriteOnly));
        v.write("precious");
    }
    const QString out = dir.filePath("export");
    ASSERT_TRUE(QDir().mkpath(out));
    ASSERT_EQ(symlink(QFile::encodeName(victim).constData(),
                      QFile::encodeName(out + "/flag.pc2.part").constData()),
              0);
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(sampleRecording(5)));
    const Result<Exporters::Exported> res = Exporters::exportObjPc2(r, out);
    ASSERT_TRUE(res.ok()) << res.error().toStdString();
    EXPECT_EQ(fileBytes(victim), QByteArray("precious"));
    EXPECT_TRUE(QFileInfo(out + "/flag.pc2").isFile());
    EXPECT_FALSE(QFileInfo(out + "/flag.pc2").isSymLink());
}

// --- 5. one damaged byte ----------------------------------------------------------------------

TEST(DamagedRecording, AFlipInTheSceneChunkKeepsEveryFrame) {
    QByteArray bytes = sampleRecording(12, 4);
    const auto chunks = chunksOf(bytes);
    const ChunkAt& scen = firstChunk(chunks, RecordingFormat::kTagScene);
    bytes[scen.pos + RecordingFormat::kChunkHeaderSize + 3] ^= 0x20;
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(bytes, "bad.telarrec")) << r.error().toStdString();
    EXPECT_EQ(r.frameCount(), 12u);
    EXPECT_EQ(r.damage().kind, RecordingReader::Damage::Kind::Corrupted);
    EXPECT_TRUE(r.damage().message.contains("scene description"))
        << r.damage().message.toStdString();
    EXPECT_TRUE(r.info().sceneDescription.isEmpty());
}

TEST(DamagedRecording, AFlipInFrameKLosesOnlyFrameK) {
    const QByteArray good = sampleRecording(12, 4);
    const auto chunks = chunksOf(good);
    const qsizetype fs = qsizetype(sampleInfo().frameSize());
    for (int k : {0, 5, 11}) {
        QByteArray bytes = good;
        const ChunkAt& frms = firstChunk(chunks, RecordingFormat::kTagFrames, k / 4);
        bytes[frms.pos + RecordingFormat::kChunkHeaderSize + (k % 4) * fs + 30] ^= 0x01;
        RecordingReader r;
        ASSERT_TRUE(r.openBytes(bytes, "bad.telarrec")) << r.error().toStdString();
        EXPECT_EQ(r.frameCount(), 11u) << "flip in frame " << k;
        EXPECT_EQ(r.damage().framesLost, 1u);
        ASSERT_EQ(r.lostFrames().size(), 1);
        EXPECT_TRUE(r.lostFrames()[0].startsWith(QStringLiteral("#%1 ").arg(k)))
            << r.lostFrames()[0].toStdString();
        // The frames kept are the others, in order.
        std::uint64_t want = 0;
        for (std::uint64_t i = 0; i < r.frameCount(); ++i, ++want) {
            if (want == std::uint64_t(k))
                ++want;
            FrameSnapshot f;
            ASSERT_TRUE(r.readFrame(i, &f));
            EXPECT_EQ(f.step, sampleFrame(sampleInfo(), want).step);
        }
    }
}

TEST(DamagedRecording, AFlipInAChunkHeaderLosesOnlyThatChunk) {
    QByteArray bytes = sampleRecording(12, 4);
    const auto chunks = chunksOf(bytes);
    const ChunkAt& second = firstChunk(chunks, RecordingFormat::kTagFrames, 1);
    bytes[second.pos + 5] ^= 0x40; // inside its length field
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(bytes, "bad.telarrec")) << r.error().toStdString();
    EXPECT_EQ(r.frameCount(), 8u); // frames 0-3 and 8-11
    EXPECT_EQ(r.damage().kind, RecordingReader::Damage::Kind::Corrupted);
    FrameSnapshot f;
    ASSERT_TRUE(r.readFrame(4, &f));
    EXPECT_EQ(f.step, sampleFrame(sampleInfo(), 8).step);
}

TEST(DamagedRecording, DuplicatedOrReorderedFramesAreDroppedAndReported) {
    QByteArray bytes = sampleRecording(12, 4);
    const auto chunks = chunksOf(bytes);
    const qsizetype fs = qsizetype(sampleInfo().frameSize());
    // Frame 5 overwritten by a copy of frame 4 (with its sound CRC), then the chunk's CRC
    // made right again: every checksum holds, only the times tell.
    const ChunkAt& c = firstChunk(chunks, RecordingFormat::kTagFrames, 1);
    const qsizetype payload = c.pos + RecordingFormat::kChunkHeaderSize;
    bytes.replace(payload + fs, fs, bytes.mid(payload, fs));
    putU32(bytes, c.pos + 16, Crc32::of(bytes.constData() + payload, std::size_t(c.h.length)));
    putU32(bytes, c.pos + 20, Crc32::of(bytes.constData() + c.pos, 20));
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(bytes, "dup.telarrec")) << r.error().toStdString();
    EXPECT_EQ(r.frameCount(), 11u);
    bool said = false;
    for (const QString& w : r.warnings())
        said = said || w.contains("out of time order");
    EXPECT_TRUE(said) << r.warnings().join('\n').toStdString();
    double last = -1;
    for (std::uint64_t k = 0; k < r.frameCount(); ++k) {
        FrameSnapshot f;
        ASSERT_TRUE(r.readFrame(k, &f));
        EXPECT_GT(f.time, last);
        last = f.time;
    }
}

// --- 6. labels --------------------------------------------------------------------------------

TEST(Labels, FpsAboveOneFramePerStepIsClampedTo1OverDt) {
    EXPECT_DOUBLE_EQ(RunRecorder::recordableFps(1000.0, 0.01), 100.0);
    EXPECT_DOUBLE_EQ(RunRecorder::recordableFps(30.0, 0.01), 30.0);
    EXPECT_DOUBLE_EQ(RunRecorder::recordableFps(60.0, 1.0 / 60.0), 60.0);
    QTemporaryDir dir;
    const QString rec = dir.filePath("fast.telarrec");
    const CliResult r =
        cli({"run", "test-cloth", "--duration", "1", "--fps", "1000", "--record", rec});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("--fps 1000")) << r.err.toStdString();
    RecordingReader reader;
    ASSERT_TRUE(reader.open(rec)) << reader.error().toStdString();
    // test-cloth runs at dt 0.005: 200 frames per second, and the label says so.
    EXPECT_DOUBLE_EQ(reader.info().fps, 200.0);
    EXPECT_NEAR(double(reader.frameCount() - 1) / reader.info().fps, reader.duration(), 1e-6);
}

// --- 8. write errors ---------------------------------------------------------------------------

TEST(WriteErrors, AFullDeviceGivesTheOsReasonAtTheFirstWrite) {
    QFile full("/dev/full");
    ASSERT_TRUE(full.open(QIODevice::WriteOnly | QIODevice::Unbuffered));
    RecordingWriter w;
    QString error;
    EXPECT_FALSE(w.open(&full, sampleInfo()).into(&error));
    EXPECT_TRUE(error.contains(SafeFile::osReason(ENOSPC))) << error.toStdString();
    EXPECT_TRUE(w.ioError());
}

TEST(WriteErrors, RecordingToAFolderIsRefusedBeforeTheRun) {
    QTemporaryDir dir;
    const CliResult r = cli({"run", "test-cloth", "--duration", "600", "--record", dir.path()});
    EXPECT_EQ(r.code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("is a folder")) << r.err.toStdString();
    EXPECT_LT(r.ms, 20000); // not after 600 simulated seconds
}

TEST(WriteErrors, AFailedWriteStopsTheRunWithTheOsReasonAndExitCode4) {
    QTemporaryDir dir;
    const QString rec = dir.filePath("big.telarrec");
    // 64 KiB: the header and the first chunks fit, the run's later frames do not.
    const CliResult r =
        cli({"run", "test-cloth", "--duration", "600", "--fps", "200", "--record", rec}, 65536);
    EXPECT_EQ(r.code, 4) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(SafeFile::osReason(EFBIG).toUtf8())) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("stopped at t =")) << r.err.toStdString();
    EXPECT_LT(r.ms, 30000); // stopped at the first failed write, not after 600 s
    EXPECT_FALSE(QFile::exists(rec));
    EXPECT_TRUE(QDir(dir.path()).entryList({"*.part"}).isEmpty());
}

// --- 9. injection ---------------------------------------------------------------------------

TEST(Injection, ANewlineInAClothNameCannotStartAnObjLine) {
    RecordingInfo info = sampleInfo();
    info.cloths[0].name = "flag\nmtllib /etc/passwd";
    info.sceneId = "flag\r\nusemtl x";
    QBuffer buf;
    buf.open(QIODevice::WriteOnly);
    RecordingWriter w;
    QString error;
    ASSERT_TRUE(w.open(&buf, info).into(&error));
    for (int k = 0; k < 3; ++k)
        ASSERT_TRUE(w.addFrame(sampleFrame(info, k)));
    ASSERT_TRUE(w.finish().into(&error));
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(buf.data()));
    QTemporaryDir dir;
    const Result<Exporters::Exported> res = Exporters::exportObjPc2(r, dir.filePath("out"));
    ASSERT_TRUE(res.ok()) << res.error().toStdString();
    for (const QString& f : res->files) {
        if (!f.endsWith(".obj"))
            continue;
        // The exporter's own material lines (one of each, naming the .mtl beside the OBJ)
        // and no other: the names cannot start a line of their own.
        int mtllib = 0, usemtl = 0;
        for (const QByteArray& line : fileBytes(f).split('\n')) {
            if (line.startsWith("mtllib")) {
                ++mtllib;
                const QByteArray target = line.mid(7);
                EXPECT_FALSE(target.contains('/')) << line.toStdString();
                EXPECT_TRUE(
                    res->files.contains(QFileInfo(f).dir().filePath(QString::fromUtf8(target))))
                    << "mtllib names the exported .mtl: " << line.toStdString();
            }
            usemtl += line.startsWith("usemtl");
            EXPECT_FALSE(line.contains('\r'));
        }
        EXPECT_LE(mtllib, 1) << f.toStdString();
        EXPECT_LE(usemtl, 1) << f.toStdString();
    }
}

TEST(Injection, PrintableShowsControlCharactersAsEscapes) {
    EXPECT_EQ(printable("a\nb"), QString("a\\x0ab"));
    EXPECT_EQ(printable("\x1b[2J"), QString("\\x1b[2J"));
    EXPECT_EQ(printable(QString::fromUtf8("año")), QString::fromUtf8("año"));
    EXPECT_TRUE(isPrintable("plain name"));
}

TEST(Injection, InfoPrintsNoEscapeSequencesFromTheFile) {
    RecordingInfo info = sampleInfo();
    info.cloths[0].name = "\x1b]0;owned\x07\x1b[2J";
    info.bodies[0].name = "ball\nfake: line";
    QTemporaryDir dir;
    const QString path = dir.filePath("esc.telarrec");
    RecordingWriter w;
    QString error;
    ASSERT_TRUE(w.open(path, info).into(&error)) << error.toStdString();
    ASSERT_TRUE(w.addFrame(sampleFrame(info, 0)));
    ASSERT_TRUE(w.finish().into(&error));
    const CliResult r = cli({"info", path});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_FALSE(r.out.contains('\x1b')) << r.out.toStdString();
    EXPECT_FALSE(r.out.contains('\x07'));
    EXPECT_FALSE(r.out.contains("\nfake: line"));
    EXPECT_TRUE(r.out.contains("\\x1b")) << r.out.toStdString();
}

TEST(Injection, ErrorsQuotingTheSceneFileSendNoEscapeSequences) {
    // The duplicate key's name, quoted by the error, carries ESC and a newline.
    QTemporaryDir dir;
    const QString path = dir.filePath("esc.telar");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"telar-scene\", \"version\": 1, \"scene\": {\"id\": \"test-cloth\",\n"
            " \"\\u001b[2Jx\\nfake\": 1, \"\\u001b[2Jx\\nfake\": 2}}");
    f.close();
    const CliResult r = cli({"run", path, "--duration", "0.1"});
    EXPECT_EQ(r.code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("duplicate key")) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains('\x1b')) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains("\nfake"));
    EXPECT_TRUE(r.err.contains("\\x1b")) << r.err.toStdString();
}

// --- 10. messages ----------------------------------------------------------------------------

TEST(Messages, RunningOutOfMemorySaysSoInASentence) {
    // A 1024 x 1024 cloth in 300 MB of address space: std::bad_alloc deep in the solver.
    QProcess p;
    p.setChildProcessModifier([] {
        struct rlimit rl = {300u << 20, 300u << 20};
        setrlimit(RLIMIT_AS, &rl);
    });
    p.start(TELAR_CLI_PATH, {"bench", "--grid", "1024", "--duration", "0.01", "--threads", "1"});
    ASSERT_TRUE(p.waitForFinished(60000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    EXPECT_EQ(p.exitStatus(), QProcess::NormalExit) << err.toStdString();
    EXPECT_EQ(p.exitCode(), 2) << err.toStdString();
    EXPECT_TRUE(err.contains("out of memory")) << err.toStdString();
    EXPECT_FALSE(err.contains("bad_alloc")) << err.toStdString();
}

TEST(Messages, AnActionAfterTheEndIsRefused) {
    const CliResult r = cli({"run", "test-cloth", "--duration", "1", "--action", "5:release"});
    EXPECT_EQ(r.code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("--action 5:release")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("after the last step of the run starts")) << r.err.toStdString();
}

// test-cloth steps dt = 0.005 s: a 1 s run's last step starts at 0.995 s. An action between
// that start and the end would never fire; it used to be accepted and dropped silently.
TEST(Messages, AnActionInsideTheLastStepIsRefusedNotDropped) {
    CliResult r = cli({"run", "test-cloth", "--duration", "1", "--action", "0.997:release"});
    EXPECT_EQ(r.code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("--action 0.997:release: at 0.997 s, after the last step of the "
                               "run starts (0.995 s"))
        << r.err.toStdString();
    r = cli({"run", "test-cloth", "--duration", "1", "--action", "0.995:release"});
    EXPECT_EQ(r.code, 0) << "the last step's own start still fires: " << r.err.toStdString();
}

TEST(Messages, AFailedSetNamesTheSetAsGiven) {
    const CliResult r =
        cli({"run", "test-cloth", "--set", "width=8", "--set", "height=abc", "--duration", "0.1"});
    EXPECT_EQ(r.code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("--set height=abc")) << r.err.toStdString();
}

// --- exit codes (issue 11) ----------------------------------------------------------------------

TEST(ExitCodes, NewToAnUnwritableFileIsAnIoFailure) {
    // /proc/self is a folder nobody may create files in, root included.
    const CliResult r = cli({"new", "test-cloth", "-o", "/proc/self/x.telar"});
    EXPECT_EQ(r.code, 4) << r.err.toStdString();
    EXPECT_EQ(QString::fromUtf8(r.err).trimmed().count('\n'), 0) << r.err.toStdString();
}

TEST(ExitCodes, UsageListsExitCode4) {
    const CliResult r = cli({"--help"});
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(r.out.contains("4 a file could not be read or written")) << r.out.toStdString();
}

TEST(Injection, DuplicateJsonKeysAreRefusedWithTheirLocation) {
    const QByteArray bytes = "{\"format\": \"telar-scene\", \"version\": 1,\n"
                             " \"scene\": {\"id\": \"test-cloth\"},\n"
                             " \"scene\": {\"id\": \"test-cloth\", \"values\": {\"width\": 9}}}";
    const Result<SceneFile::Contents> r = SceneFile::parse(bytes, "dup.telar", testRegistry());
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.error().startsWith("dup.telar:3:2: duplicate key \"scene\""))
        << r.error().toStdString();
    // Nested objects too, and an escaped spelling of the same key.
    const QByteArray nested = "{\"format\": \"telar-scene\", \"version\": 1, \"scene\": "
                              "{\"id\": \"test-cloth\", \"\\u0069d\": \"x\"}}";
    const Result<SceneFile::Contents> n = SceneFile::parse(nested, "n.telar", testRegistry());
    EXPECT_FALSE(n.ok());
    EXPECT_TRUE(n.error().contains("duplicate key \"id\"")) << n.error().toStdString();
}

// --- 7. honest health --------------------------------------------------------------------------

namespace {
RunSummary runTestCloth(const QStringList& sets, double duration, bool* healthy) {
    SceneDescription d;
    QString e;
    const Result<SceneDescription> made = makeDefaultDescription(testRegistry(), "test-cloth");
    if (made)
        d = *made;
    EXPECT_TRUE(made.into(&e)) << e.toStdString();
    Runner runner(testRegistry());
    EXPECT_TRUE(runner.load(d).into(&e)) << e.toStdString();
    for (const QString& s : sets)
        EXPECT_TRUE(runner.setValueText(s.section('=', 0, 0), s.section('=', 1)).into(&e))
            << e.toStdString();
    const auto issue = runScene(runner, duration);
    *healthy = !issue.has_value();
    return runner.summary();
}
} // namespace

TEST(Health, StrainAboveTheWarningLevelIsReportedButTheRunGoesOn) {
    bool healthy = false;
    const RunSummary calm = runTestCloth({}, 0.5, &healthy);
    EXPECT_TRUE(healthy);
    EXPECT_FALSE(calm.strainWarning) << calm.maxStrain;
    EXPECT_DOUBLE_EQ(calm.warnStrain, 0.5);
    ASSERT_GT(calm.maxStrain, 0.0);
    // The same run with a warning level below what it reaches.
    const QString low = QStringLiteral("simulation.warnStrain=%1").arg(calm.maxStrain / 2);
    const RunSummary warned = runTestCloth({low}, 0.5, &healthy);
    EXPECT_TRUE(healthy);
    EXPECT_TRUE(warned.strainWarning);
    EXPECT_EQ(warned.steps, calm.steps);
}

TEST(Health, RealScenesInA60MetrePerSecondWindAreReportedOverStretched) {
    // The issue's case: strips and curtain at 60 m/s under implicit Euler stretch far beyond
    // any cloth (measured 696 % and 234 %) yet stay "healthy"; the warning says so, the exit
    // code stays 0. (The curtain's own default is XPBD now, which holds it: below.)
    for (const char* scene : {"strips", "curtain"}) {
        const CliResult r =
            cli({"run", scene, "--duration", "6", "--set", "force.2.velocity=[60,0,0]", "--set",
                 "simulation.integrator=implicit", "--json"});
        ASSERT_EQ(r.code, 0) << scene << ": " << r.err.toStdString();
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        EXPECT_TRUE(o.value("strainWarning").toBool()) << scene << ": " << r.out.toStdString();
        EXPECT_GT(o.value("maxStrain").toDouble(), 1.0) << scene;
        EXPECT_TRUE(r.err.contains("above the warning level")) << r.err.toStdString();
    }
    // The curtain at its defaults (XPBD, issue 13) in the same gale stays a believable cloth.
    const CliResult r =
        cli({"run", "curtain", "--duration", "6", "--set", "force.2.velocity=[60,0,0]", "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    EXPECT_FALSE(o.value("strainWarning").toBool()) << r.out.toStdString();
    EXPECT_LT(o.value("maxStrain").toDouble(), 0.5);
    EXPECT_FALSE(r.err.contains("above the warning level")) << r.err.toStdString();
}

TEST(Health, TheUnhealthyLevelIsConfigurable) {
    bool healthy = true;
    const RunSummary calm = runTestCloth({}, 0.5, &healthy);
    ASSERT_TRUE(healthy);
    const QString low =
        QStringLiteral("simulation.unhealthyStrain=%1").arg(std::max(0.01, calm.maxStrain / 2));
    const RunSummary stopped = runTestCloth({low}, 0.5, &healthy);
    EXPECT_FALSE(healthy);
    EXPECT_LT(stopped.steps, calm.steps);
}

TEST(Health, CliSummaryJsonAndInfoCarryTheWarning) {
    QTemporaryDir dir;
    const QString rec = dir.filePath("warn.telarrec");
    const CliResult r = cli({"run", "test-cloth", "--duration", "0.5", "--set",
                             "simulation.warnStrain=0.000001", "--record", rec, "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    EXPECT_TRUE(o["strainWarning"].toBool()) << r.out.toStdString();
    EXPECT_DOUBLE_EQ(o["warnStrain"].toDouble(), 1e-6);
    EXPECT_TRUE(r.err.contains("warning level")) << r.err.toStdString();
    const CliResult info = cli({"info", rec, "--json"});
    ASSERT_EQ(info.code, 0) << info.err.toStdString();
    const QJsonObject io = QJsonDocument::fromJson(info.out).object();
    EXPECT_TRUE(io["strainWarning"].toBool()) << info.out.toStdString();
    EXPECT_GT(io["maxStrain"].toDouble(), 1e-6);
    const CliResult text = cli({"info", rec});
    EXPECT_TRUE(text.out.contains("WARNING: above the warning level")) << text.out.toStdString();
}

TEST(Messages, AVectorIsAcceptedAsTheFileFormatWritesIt) {
    ParamSchema s;
    s.addVec3("velocity", "Velocity", "Wind", physics::Vec3(0, 0, 0), -100, 100);
    for (const char* text : {"[60,0,0]", "[60, 0, 0]", "60,0,0", "60 0 0"}) {
        const Result<QVariant> v = s.parse("velocity", text, "force.2.");
        EXPECT_TRUE(v.ok()) << text << ": " << v.error().toStdString();
        EXPECT_EQ(paramVec3({{"velocity", v.ok() ? *v : QVariant()}}, "velocity"),
                  physics::Vec3(60, 0, 0))
            << text;
    }
}

TEST(Messages, ATruncatedTopologySaysItEndedEarly) {
    QString error;
    QByteArray topo = RecordingCodec::encodeTopology(sampleInfo());
    // Cut just before the body count.
    topo.truncate(topo.size() - 2);
    for (qsizetype cut : {qsizetype(0), qsizetype(2), topo.size()}) {
        RecordingInfo meta = sampleInfo();
        EXPECT_FALSE(RecordingCodec::decodeTopology(topo.left(cut), &meta).into(&error));
        EXPECT_FALSE(error.contains("announces 0")) << error.toStdString();
        EXPECT_TRUE(error.contains("ends")) << error.toStdString();
    }
    RecordingInfo meta = sampleInfo();
    EXPECT_FALSE(RecordingCodec::decodeTopology(QByteArray(2, '\0'), &meta).into(&error));
    EXPECT_TRUE(error.contains("ends before its cloth count")) << error.toStdString();
}

TEST(Temporaries, ATemporaryFolderNeverTakesAnExistingPartFolder) {
    QTemporaryDir dir;
    const QString out = dir.filePath("frames");
    // Someone else's OUT.part with a file in it (PNG export used to delete it).
    ASSERT_TRUE(QDir().mkpath(out + ".part"));
    {
        QFile keep(out + ".part/keep.txt");
        ASSERT_TRUE(keep.open(QIODevice::WriteOnly));
        keep.write("mine");
    }
    const Result<QString> madeA = SafeFile::createTemporaryFolder(out);
    const Result<QString> madeB = SafeFile::createTemporaryFolder(out);
    const QString a = madeA.ok() ? *madeA : QString();
    const QString b = madeB.ok() ? *madeB : QString();
    ASSERT_FALSE(a.isEmpty()) << madeA.error().toStdString();
    EXPECT_NE(a, out + ".part");
    EXPECT_NE(a, b);
    EXPECT_TRUE(QDir(a).isEmpty());
    EXPECT_EQ(fileBytes(out + ".part/keep.txt"), QByteArray("mine"));
}
