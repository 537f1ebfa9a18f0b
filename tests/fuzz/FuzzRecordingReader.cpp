// libFuzzer target: RecordingReader on arbitrary bytes, read twice: as given, and with
// every checksum made right (so that mutations reach the decoders behind the CRC checks
// instead of all being stopped by them). Then every frame is read and the time lookup used.
//
// A structure-aware custom mutator (LLVMFuzzerCustomMutator) keeps most inputs valid
// recordings: it mutates inside one chunk (its payload, resizing the chunk's length to
// match, or its header fields), duplicates, swaps or drops frames inside a frame chunk,
// duplicates or swaps whole chunks, and then recomputes every checksum; a quarter of the
// time it damages bytes as a disk would, without fixing the checksums.
#include "recording/Crc32.h"
#include "recording/LittleEndianReader.h"
#include "recording/RecordingCodec.h"
#include "recording/RecordingFormat.h"
#include "recording/RecordingReader.h"

#include <QByteArray>
#include <QtEndian>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

using namespace telar;
namespace F = telar::RecordingFormat;

namespace {

void putU32(QByteArray& b, qsizetype at, std::uint32_t v) {
    const std::uint32_t le = qToLittleEndian(v);
    std::memcpy(b.data() + at, &le, 4);
}

/// Recomputes the header CRC, each chunk's payload and header CRC, and (once the topology
/// decodes) each frame's CRC, following the lengths as the reader would.
QByteArray withChecksumsFixed(QByteArray b) {
    if (b.size() < F::kFileHeaderSize)
        return b;
    putU32(b, 28, Crc32::of(b.constData(), 28));
    qsizetype pos = qFromLittleEndian<std::uint16_t>(b.constData() + 18);
    pos = std::max<qsizetype>(pos, F::kFileHeaderSize);
    RecordingInfo info;
    bool haveTopo = false;
    while (pos + F::kChunkHeaderSize <= b.size()) {
        const F::ChunkHeader h = F::decodeChunkHeader(b.constData() + pos);
        const qsizetype payload = pos + F::kChunkHeaderSize;
        const qsizetype len = std::min<qsizetype>(qsizetype(h.length), b.size() - payload);
        if (h.tag == F::kTagMeta)
            (void)RecordingCodec::decodeMeta(b.mid(payload, len), &info);
        if (h.tag == F::kTagTopology)
            haveTopo = RecordingCodec::decodeTopology(b.mid(payload, len), &info).ok();
        if (h.tag == F::kTagFrames && haveTopo) {
            const auto fs = qsizetype(info.frameSize());
            for (qsizetype f = payload; f + fs <= payload + len; f += fs)
                putU32(b, f + fs - 4, Crc32::of(b.constData() + f, std::size_t(fs - 4)));
        }
        putU32(b, pos + 16, Crc32::of(b.constData() + payload, std::size_t(len)));
        putU32(b, pos + 20, Crc32::of(b.constData() + pos, 20));
        if (len < qsizetype(h.length))
            break;
        pos = payload + len;
    }
    return b;
}

struct ChunkSpan {
    qsizetype pos, payload, length;
    F::ChunkHeader header;
};

std::vector<ChunkSpan> chunksOf(const QByteArray& b) {
    std::vector<ChunkSpan> out;
    if (b.size() < F::kFileHeaderSize)
        return out;
    qsizetype pos = std::max<qsizetype>(qFromLittleEndian<std::uint16_t>(b.constData() + 18),
                                        F::kFileHeaderSize);
    while (pos + F::kChunkHeaderSize <= b.size()) {
        const F::ChunkHeader h = F::decodeChunkHeader(b.constData() + pos);
        const qsizetype payload = pos + F::kChunkHeaderSize;
        if (qsizetype(h.length) > b.size() - payload)
            break;
        out.push_back({pos, payload, qsizetype(h.length), h});
        pos = payload + qsizetype(h.length);
    }
    return out;
}

/// Frame size of a recording whose META and TOPO decode, else 0.
qsizetype frameSizeOf(const QByteArray& b, const std::vector<ChunkSpan>& chunks) {
    RecordingInfo info;
    bool meta = false;
    for (const ChunkSpan& c : chunks) {
        if (c.header.tag == F::kTagMeta)
            meta = RecordingCodec::decodeMeta(b.mid(c.payload, c.length), &info).ok();
        if (c.header.tag == F::kTagTopology && meta &&
            RecordingCodec::decodeTopology(b.mid(c.payload, c.length), &info))
            return qsizetype(info.frameSize());
    }
    return 0;
}

void exercise(const QByteArray& bytes) {
    RecordingReader r;
    if (!r.openBytes(bytes, QStringLiteral("fuzz.telarrec"))) {
        if (r.error().isEmpty())
            __builtin_trap(); // a refusal must say why
        return;
    }
    (void)r.warnings();
    FrameSnapshot f;
    const std::uint64_t n = std::min<std::uint64_t>(r.frameCount(), 64);
    for (std::uint64_t k = 0; k < n; ++k)
        if (!r.readFrame(k, &f, true))
            __builtin_trap(); // frames counted at open must be readable
    (void)r.frameAt(r.firstTime());
    (void)r.frameAt(r.lastTime() * 0.5);
}

} // namespace

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t maxSize, unsigned seed) {
    std::uint64_t rng = seed * 0x9E3779B97F4A7C15ull + 1;
    auto next = [&](std::uint64_t n) {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        return n ? rng % n : 0;
    };
    if (next(4) == 0) // damage as a disk would: checksums left wrong
        return LLVMFuzzerMutate(data, size, maxSize);
    QByteArray b(reinterpret_cast<const char*>(data), qsizetype(size));
    const std::vector<ChunkSpan> chunks = chunksOf(b);
    if (chunks.empty()) {
        const std::size_t n = LLVMFuzzerMutate(data, size, maxSize);
        b = QByteArray(reinterpret_cast<const char*>(data), qsizetype(n));
    } else {
        const ChunkSpan c = chunks[next(chunks.size())];
        const qsizetype fs = frameSizeOf(b, chunks);
        const bool frames = c.header.tag == F::kTagFrames && fs > 0 && c.length >= fs;
        switch (next(frames ? 6 : 4)) {
        case 0:
        case 1: { // mutate inside the payload; the chunk's length follows its new size
            QByteArray p = b.mid(c.payload, c.length);
            const qsizetype room =
                std::max<qsizetype>(p.size(), qsizetype(maxSize) - (b.size() - p.size()));
            p.resize(std::max<qsizetype>(room, 1));
            const std::size_t n = LLVMFuzzerMutate(reinterpret_cast<std::uint8_t*>(p.data()),
                                                   std::size_t(c.length), std::size_t(p.size()));
            p.resize(qsizetype(n));
            putU32(b, c.pos + 4, std::uint32_t(p.size()));
            b.replace(c.payload, c.length, p);
            break;
        }
        case 2: { // mutate the header's fields (tag, length, count, sequence)
            const std::size_t n =
                LLVMFuzzerMutate(reinterpret_cast<std::uint8_t*>(b.data()) + c.pos, 16, 16);
            (void)n;
            break;
        }
        case 3: { // duplicate or swap whole chunks
            const ChunkSpan d = chunks[next(chunks.size())];
            const QByteArray whole = b.mid(c.pos, c.payload + c.length - c.pos);
            if (next(2) == 0 && b.size() + whole.size() <= qsizetype(maxSize))
                b.insert(d.pos, whole);
            else if (d.pos > c.pos) {
                const QByteArray other = b.mid(d.pos, d.payload + d.length - d.pos);
                b.replace(d.pos, other.size(), whole);
                b.replace(c.pos, whole.size(), other);
            }
            break;
        }
        default: { // frames: duplicate one, swap two or drop one (count and length follow)
            const qsizetype count = c.length / fs;
            const qsizetype i = qsizetype(next(std::uint64_t(count)));
            const qsizetype j = qsizetype(next(std::uint64_t(count)));
            QByteArray p = b.mid(c.payload, count * fs);
            const int op = int(next(3));
            if (op == 0 && b.size() + fs <= qsizetype(maxSize))
                p.insert(j * fs, p.mid(i * fs, fs));
            else if (op == 1 && i != j) {
                const QByteArray a = p.mid(i * fs, fs), z = p.mid(j * fs, fs);
                p.replace(i * fs, fs, z);
                p.replace(j * fs, fs, a);
            } else if (count > 1)
                p.remove(i * fs, fs);
            putU32(b, c.pos + 4, std::uint32_t(p.size()));
            putU32(b, c.pos + 8, std::uint32_t(p.size() / fs));
            b.replace(c.payload, c.length, p);
            break;
        }
        }
        b = withChecksumsFixed(b);
    }
    if (b.size() > qsizetype(maxSize))
        b.truncate(qsizetype(maxSize));
    std::memcpy(data, b.constData(), std::size_t(b.size()));
    return std::size_t(b.size());
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), qsizetype(size));
    exercise(bytes);
    exercise(withChecksumsFixed(bytes));
    return 0;
}
