// libFuzzer target: RecordingReader on arbitrary bytes, read twice: as given, and with
// every checksum made right (so that mutations reach the decoders behind the CRC checks
// instead of all being stopped by them). Then every frame is read and the time lookup used.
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
        QString error;
        if (h.tag == F::kTagMeta)
            RecordingCodec::decodeMeta(b.mid(payload, len), &info, &error);
        if (h.tag == F::kTagTopology)
            haveTopo = RecordingCodec::decodeTopology(b.mid(payload, len), &info, &error);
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
        if (!r.readFrame(k, &f, nullptr, true))
            __builtin_trap(); // frames counted at open must be readable
    (void)r.frameAt(r.firstTime());
    (void)r.frameAt(r.lastTime() * 0.5);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), qsizetype(size));
    exercise(bytes);
    exercise(withChecksumsFixed(bytes));
    return 0;
}
