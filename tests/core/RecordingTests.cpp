// .telarrec: round trip, random access, truncation, corruption, refusal of foreign files.
#include "RecordingTestData.h"
#include "recording/Crc32.h"
#include "recording/RecordingCodec.h"
#include "recording/RecordingFormat.h"
#include "recording/RecordingReader.h"
#include "recording/RecordingWriter.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstring>

using namespace telar;
using test::sampleFrame;
using test::sampleInfo;
using test::sampleRecording;

namespace {

struct Layout {
    struct Chunk {
        qsizetype offset;
        RecordingFormat::ChunkHeader header;
    };
    std::vector<Chunk> chunks;
    std::vector<qsizetype> frameEnds; ///< byte just past each frame, in order
    qsizetype topologyEnd = 0;        ///< byte just past the TOPO chunk
};

/// Walks the chunks of a sound recording (independently of RecordingReader).
Layout layoutOf(const QByteArray& bytes) {
    Layout l;
    const auto fs = qsizetype(sampleInfo().frameSize());
    qsizetype pos = RecordingFormat::kFileHeaderSize;
    while (pos < bytes.size()) {
        const auto h = RecordingFormat::decodeChunkHeader(bytes.constData() + pos);
        l.chunks.push_back({pos, h});
        const qsizetype payload = pos + RecordingFormat::kChunkHeaderSize;
        if (h.tag == RecordingFormat::kTagFrames)
            for (std::uint32_t i = 0; i < h.count; ++i)
                l.frameEnds.push_back(payload + (i + 1) * fs);
        pos = payload + qsizetype(h.length);
        if (h.tag == RecordingFormat::kTagTopology)
            l.topologyEnd = pos;
    }
    return l;
}

std::uint64_t framesEndingBy(const Layout& l, qsizetype offset) {
    std::uint64_t n = 0;
    for (qsizetype e : l.frameEnds)
        n += e <= offset ? 1 : 0;
    return n;
}

void expectFrame(const FrameSnapshot& got, const FrameSnapshot& want) {
    EXPECT_EQ(got.time, want.time);
    EXPECT_EQ(got.step, want.step);
    ASSERT_EQ(got.cloths.size(), want.cloths.size());
    for (std::size_t c = 0; c < got.cloths.size(); ++c)
        EXPECT_EQ(got.cloths[c].positions, want.cloths[c].positions) << "cloth " << c;
    ASSERT_EQ(got.bodies.size(), want.bodies.size());
    for (std::size_t b = 0; b < got.bodies.size(); ++b) {
        EXPECT_NEAR(got.bodies[b].position.y(), want.bodies[b].position.y(), 1e-6);
        EXPECT_FLOAT_EQ(float(got.bodies[b].radius), float(want.bodies[b].radius));
    }
}

QByteArray withHeader(QByteArray bytes, void (*edit)(RecordingFormat::FileHeader&)) {
    auto h = RecordingFormat::decodeHeader(bytes.constData());
    edit(h);
    bytes.replace(0, RecordingFormat::kFileHeaderSize, RecordingFormat::encodeHeader(h));
    return bytes;
}

} // namespace

TEST(Crc32, MatchesTheStandardCheckValue) {
    EXPECT_EQ(Crc32::of("123456789", 9), 0xCBF43926u);
    // Split updates equal one pass.
    EXPECT_EQ(Crc32::update(Crc32::of("12345", 5), "6789", 4), 0xCBF43926u);
    EXPECT_EQ(Crc32::of("", 0), 0u);
}

TEST(RecordingFormat, HeaderIsLittleEndianWithMagicAndSize) {
    const QByteArray h = RecordingFormat::encodeHeader(RecordingFormat::makeHeader());
    ASSERT_EQ(h.size(), 32);
    EXPECT_EQ(h.left(8), QByteArray("TELARREC"));
    EXPECT_EQ(h.mid(8, 4), QByteArray("\x01\x00\x01\x00", 4)); // major 1, minor 1 (DRAG chunks)
    EXPECT_EQ(h.mid(12, 4), QByteArray("\x04\x03\x02\x01", 4));
    EXPECT_EQ(h.mid(16, 4), QByteArray("\x04\x00\x20\x00", 4)); // float size 4, header 32
}

TEST(Recording, RoundTripKeepsEveryFrameExactly) {
    const QByteArray bytes = sampleRecording(10);
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(bytes, "rt.telarrec")) << r.error().toStdString();
    EXPECT_EQ(r.damage().kind, RecordingReader::Damage::Kind::None);
    EXPECT_TRUE(r.warnings().isEmpty()) << r.warnings().join('\n').toStdString();
    EXPECT_TRUE(r.finished());
    EXPECT_EQ(r.frameCount(), 10u);
    EXPECT_DOUBLE_EQ(r.duration(), 9.0 / 30.0);
    const RecordingInfo want = sampleInfo();
    const RecordingInfo& got = r.info();
    EXPECT_EQ(got.sceneId, "flag");
    EXPECT_EQ(got.appVersion, "0.1.0");
    EXPECT_EQ(got.fps, 30.0);
    EXPECT_EQ(got.dt, want.dt);
    EXPECT_EQ(got.cloths, want.cloths);
    EXPECT_EQ(got.bodies, want.bodies);
    EXPECT_EQ(got.sceneDescription, want.sceneDescription);
    ASSERT_EQ(got.look.cloths.size(), 2u);
    EXPECT_EQ(got.look.cloths[0].texture, ":/scenes/flag/spain.png");
    EXPECT_EQ(got.look.cloths[1].color, "#ff0000");
    ASSERT_EQ(got.look.props.size(), 1u);
    EXPECT_EQ(got.look.props[0].b.y(), 2.0);
    ASSERT_EQ(r.actions().size(), 1u);
    EXPECT_EQ(r.actions()[0], (RecordedAction{2.0 / 30.0, "cut-wind", true}));
    for (std::uint64_t k = 0; k < 10; ++k) {
        FrameSnapshot f;
        ASSERT_TRUE(r.readFrame(k, &f));
        expectFrame(f, sampleFrame(want, k));
        ASSERT_EQ(f.cloths[0].normals.size(), f.cloths[0].positions.size());
    }
    FrameSnapshot f;
    const Status read = r.readFrame(10, &f);
    EXPECT_FALSE(read.ok());
    const QString error = read.error();
    EXPECT_TRUE(error.contains("no frame 10")) << error.toStdString();
}

TEST(Recording, RandomAccessAndTimeLookup) {
    const QByteArray bytes = sampleRecording(23, 5);
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(bytes));
    FrameSnapshot f;
    for (std::uint64_t k : {22u, 0u, 17u, 4u, 5u, 9u, 10u}) {
        ASSERT_TRUE(r.readFrame(k, &f));
        expectFrame(f, sampleFrame(sampleInfo(), k));
    }
    EXPECT_EQ(r.frameAt(-1.0), 0u);
    EXPECT_EQ(r.frameAt(7.0 / 30.0 + 1e-9), 7u);
    EXPECT_EQ(r.frameAt(100.0), 22u);
}

TEST(Recording, SizeIsTopologyPlusFixedBytesPerFrame) {
    const QByteArray a = sampleRecording(8, 4), b = sampleRecording(16, 4);
    // 8 more frames = 2 more chunks of 4 frames.
    const auto fs = qsizetype(sampleInfo().frameSize());
    EXPECT_EQ(fs, 24 + 16 * 12 + 16 + 4);
    EXPECT_EQ(b.size() - a.size(), 8 * fs + 2 * RecordingFormat::kChunkHeaderSize);
}

TEST(Recording, SameInputGivesIdenticalBytes) {
    EXPECT_EQ(sampleRecording(12), sampleRecording(12));
}

TEST(Recording, WriterRefusesAFrameOfAnotherShape) {
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    RecordingWriter w;
    QString error;
    ASSERT_TRUE(w.open(&buf, sampleInfo()).into(&error));
    FrameSnapshot f = sampleFrame(sampleInfo(), 0);
    f.cloths[1].positions.pop_back();
    EXPECT_FALSE(w.addFrame(f).into(&error));
    EXPECT_TRUE(error.contains("cloth 1")) << error.toStdString();
    EXPECT_TRUE(w.addFrame(sampleFrame(sampleInfo(), 0)).into(&error));
    EXPECT_TRUE(w.finish().into(&error));
}

TEST(Recording, FileAppearsOnlyWhenFinished) {
    QTemporaryDir dir;
    const QString path = dir.filePath("run.telarrec");
    QString error;
    {
        RecordingWriter w;
        ASSERT_TRUE(w.open(path, sampleInfo()).into(&error)) << error.toStdString();
        for (int k = 0; k < 9; ++k)
            ASSERT_TRUE(w.addFrame(sampleFrame(sampleInfo(), std::uint64_t(k))));
        EXPECT_FALSE(QFile::exists(path));
        EXPECT_TRUE(QFile::exists(w.temporaryPath()));
        // What is on disk already is a readable (unfinished) recording of the full chunks.
        RecordingReader partial;
        ASSERT_TRUE(partial.open(w.temporaryPath())) << partial.error().toStdString();
        EXPECT_EQ(partial.frameCount(), 8u);
        EXPECT_EQ(partial.damage().kind, RecordingReader::Damage::Kind::Unfinished);
        ASSERT_TRUE(w.finish().into(&error)) << error.toStdString();
    }
    EXPECT_TRUE(QFile::exists(path));
    EXPECT_TRUE(QDir(dir.path()).entryList({QStringLiteral("*.part")}).isEmpty());
    RecordingReader r;
    ASSERT_TRUE(r.open(path));
    EXPECT_EQ(r.frameCount(), 9u);
    {
        RecordingWriter w;
        ASSERT_TRUE(w.open(dir.filePath("gone.telarrec"), sampleInfo()).into(&error));
        (void)w.addFrame(sampleFrame(sampleInfo(), 0));
        // destroyed without finish(): nothing left
    }
    EXPECT_FALSE(QFile::exists(dir.filePath("gone.telarrec")));
    EXPECT_TRUE(QDir(dir.path()).entryList({QStringLiteral("*.part")}).isEmpty());
}

TEST(Recording, CutAtEveryChunkBoundaryKeepsTheCompleteChunks) {
    const QByteArray bytes = sampleRecording(10, 4);
    const Layout l = layoutOf(bytes);
    int checked = 0;
    for (const auto& c : l.chunks) {
        RecordingReader r;
        const bool ok = r.openBytes(bytes.left(c.offset), "cut.telarrec").ok();
        if (c.offset < l.topologyEnd) {
            EXPECT_FALSE(ok);
            EXPECT_FALSE(r.error().isEmpty());
            continue;
        }
        ASSERT_TRUE(ok) << r.error().toStdString();
        EXPECT_EQ(r.frameCount(), framesEndingBy(l, c.offset));
        EXPECT_EQ(r.damage().kind, RecordingReader::Damage::Kind::Unfinished);
        EXPECT_FALSE(r.warnings().isEmpty());
        EXPECT_TRUE(r.damage().message.contains("not finished"))
            << r.damage().message.toStdString();
        ++checked;
    }
    EXPECT_GE(checked, 5);
}

TEST(Recording, CutAtEveryByteKeepsEveryCompleteFrame) {
    const QByteArray bytes = sampleRecording(10, 4);
    const Layout l = layoutOf(bytes);
    const RecordingInfo info = sampleInfo();
    for (qsizetype cut = 0; cut < bytes.size(); ++cut) {
        RecordingReader r;
        const bool ok = r.openBytes(bytes.left(cut), "cut.telarrec").ok();
        if (cut < l.topologyEnd) {
            EXPECT_FALSE(ok) << cut;
            EXPECT_FALSE(r.error().isEmpty());
            continue;
        }
        ASSERT_TRUE(ok) << "cut at " << cut << ": " << r.error().toStdString();
        const std::uint64_t want = framesEndingBy(l, cut);
        ASSERT_EQ(r.frameCount(), want) << "cut at " << cut;
        EXPECT_NE(r.damage().kind, RecordingReader::Damage::Kind::None);
        EXPECT_NE(r.damage().kind, RecordingReader::Damage::Kind::Corrupted) << cut;
        EXPECT_FALSE(r.damage().message.isEmpty());
        if (want > 0) {
            FrameSnapshot f;
            ASSERT_TRUE(r.readFrame(want - 1, &f));
            expectFrame(f, sampleFrame(info, want - 1));
        }
    }
}

TEST(Recording, CutInsideAFrameChunkSaysWhatWasLost) {
    const QByteArray bytes = sampleRecording(10, 4);
    const Layout l = layoutOf(bytes);
    // Cut in the middle of frame 6 (the second chunk holds frames 4..7).
    const qsizetype fs = qsizetype(sampleInfo().frameSize());
    const qsizetype cut = l.frameEnds[6] - fs / 2;
    RecordingReader r;
    ASSERT_TRUE(r.openBytes(bytes.left(cut), "cut.telarrec"));
    EXPECT_EQ(r.frameCount(), 6u);
    const auto& d = r.damage();
    EXPECT_EQ(d.kind, RecordingReader::Damage::Kind::Truncated);
    EXPECT_EQ(d.framesLost, 2u); // frames 6 and 7 of that chunk
    EXPECT_EQ(d.offset, l.frameEnds[5]);
    EXPECT_EQ(d.bytesLost, cut - l.frameEnds[5]);
    EXPECT_TRUE(d.message.contains("2 frames lost")) << d.message.toStdString();
    EXPECT_TRUE(d.message.startsWith("cut.telarrec: cut off")) << d.message.toStdString();
}

TEST(Recording, FlippedByteIsReportedAndOtherFramesKept) {
    const QByteArray bytes = sampleRecording(10, 4);
    const Layout l = layoutOf(bytes);
    std::uint64_t oneLost = 0;
    for (qsizetype at = 0; at < bytes.size(); ++at) {
        QByteArray bad = bytes;
        bad[at] = char(bad[at] ^ 0x10);
        RecordingReader r;
        const bool ok = r.openBytes(bad, "bad.telarrec").ok();
        if (at < l.topologyEnd) {
            EXPECT_FALSE(ok) << at;
            EXPECT_FALSE(r.error().isEmpty()) << at;
            continue;
        }
        ASSERT_TRUE(ok) << "flip at " << at << ": " << r.error().toStdString();
        EXPECT_EQ(r.damage().kind, RecordingReader::Damage::Kind::Corrupted) << at;
        EXPECT_LE(r.damage().offset, at);
        EXPECT_TRUE(r.damage().message.contains("corrupted")) << r.damage().message.toStdString();
        EXPECT_TRUE(r.damage().message.contains(QString::number(r.damage().offset)));
        // Every frame before the damage is kept, and what is kept is sound and in order.
        ASSERT_GE(r.frameCount(), framesEndingBy(l, at)) << "flip at " << at;
        std::int64_t previous = -1;
        for (std::uint64_t k = 0; k < r.frameCount(); ++k) {
            FrameSnapshot f;
            ASSERT_TRUE(r.readFrame(k, &f));
            const auto index = std::int64_t(f.step / 20);
            EXPECT_GT(index, previous) << "flip at " << at;
            previous = index;
            expectFrame(f, sampleFrame(sampleInfo(), std::uint64_t(index)));
        }
        oneLost += r.frameCount() == 9 ? 1 : 0;
    }
    // A flip inside a frame loses that frame only: 10 frames of frameSize bytes each.
    EXPECT_GE(oneLost, 10 * (sampleInfo().frameSize() - 4));
}

TEST(Recording, ForeignFilesAreRefusedWithAReason) {
    const QByteArray good = sampleRecording(3);
    auto refuse = [](const QByteArray& b, const char* needle) {
        RecordingReader r;
        EXPECT_FALSE(r.openBytes(b, "x.telarrec"));
        EXPECT_TRUE(r.error().contains(needle)) << r.error().toStdString();
        EXPECT_TRUE(r.error().startsWith("x.telarrec: ")) << r.error().toStdString();
    };
    refuse(QByteArray(), "not a Telar recording");
    refuse(QByteArray("{\"format\": \"telar-scene\"}"), "not a Telar recording");
    QByteArray magic = good;
    magic[3] = 'X';
    refuse(magic, "TELARREC");
    refuse(good.left(20), "cut off inside the file header");
    refuse(withHeader(good, [](auto& h) { h.versionMajor = 2; }), "version 2.1 is not supported");
    refuse(withHeader(good, [](auto& h) { h.endianMarker = 0x04030201u; }), "big-endian");
    refuse(withHeader(good, [](auto& h) { h.endianMarker = 0x12345678u; }), "byte-order");
    refuse(withHeader(good, [](auto& h) { h.floatSize = 8; }), "8-byte floats");
    refuse(withHeader(good, [](auto& h) { h.headerSize = 0xFFFF; }), "header size");
    QByteArray crc = good;
    crc[9] = 1; // minor version changed without fixing the checksum
    refuse(crc, "header is corrupted");
    // A newer minor version is read.
    RecordingReader r;
    EXPECT_TRUE(r.openBytes(withHeader(good, [](auto& h) { h.versionMinor = 7; })));
    EXPECT_EQ(r.versionMinor(), 7);
}

TEST(Recording, AbsurdCountsDoNotAllocate) {
    // A hand-made TOPO chunk claiming 2^32-1 cloths, with sound checksums.
    RecordingInfo info = sampleInfo();
    QByteArray bytes = RecordingFormat::encodeHeader(RecordingFormat::makeHeader());
    auto chunk = [&](RecordingFormat::Tag tag, std::uint32_t seq, const QByteArray& payload) {
        RecordingFormat::ChunkHeader h{};
        h.tag = tag;
        h.length = std::uint32_t(payload.size());
        h.sequence = seq;
        h.payloadCrc = Crc32::of(payload.constData(), std::size_t(payload.size()));
        bytes += RecordingFormat::encodeChunkHeader(h) + payload;
    };
    chunk(RecordingFormat::kTagMeta, 0, RecordingCodec::encodeMeta(info));
    chunk(RecordingFormat::kTagTopology, 1, QByteArray("\xff\xff\xff\xff", 4));
    RecordingReader r;
    EXPECT_FALSE(r.openBytes(bytes, "huge.telarrec"));
    EXPECT_TRUE(r.error().contains("4294967295 cloths")) << r.error().toStdString();
}
