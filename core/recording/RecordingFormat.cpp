#include "RecordingFormat.h"

#include "Crc32.h"
#include "LittleEndianReader.h"
#include "LittleEndianWriter.h"

#include <cstring>

namespace telar::RecordingFormat {

FileHeader makeHeader() {
    FileHeader h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.versionMajor = kVersionMajor;
    h.versionMinor = kVersionMinor;
    h.endianMarker = kEndianMarker;
    h.floatSize = sizeof(float);
    h.headerSize = kFileHeaderSize;
    return h;
}

QByteArray encodeHeader(const FileHeader& h) {
    QByteArray b;
    b.reserve(kFileHeaderSize);
    LittleEndianWriter w(&b);
    w.bytes(h.magic, sizeof h.magic);
    w.u16(h.versionMajor);
    w.u16(h.versionMinor);
    w.u32(h.endianMarker);
    w.u16(h.floatSize);
    w.u16(h.headerSize);
    w.u32(h.flags);
    w.u32(h.reserved);
    w.u32(Crc32::of(b.constData(), std::size_t(b.size())));
    return b;
}

FileHeader decodeHeader(const char* p) {
    FileHeader h{};
    LittleEndianReader r(p, kFileHeaderSize);
    std::memcpy(h.magic, p, sizeof h.magic);
    r.skip(sizeof h.magic);
    h.versionMajor = r.u16();
    h.versionMinor = r.u16();
    h.endianMarker = r.u32();
    h.floatSize = r.u16();
    h.headerSize = r.u16();
    h.flags = r.u32();
    h.reserved = r.u32();
    h.headerCrc = r.u32();
    return h;
}

QByteArray encodeChunkHeader(const ChunkHeader& h) {
    QByteArray b;
    b.reserve(kChunkHeaderSize);
    LittleEndianWriter w(&b);
    w.bytes(h.tag.data(), 4);
    w.u32(h.length);
    w.u32(h.count);
    w.u32(h.sequence);
    w.u32(h.payloadCrc);
    w.u32(Crc32::of(b.constData(), std::size_t(b.size())));
    return b;
}

ChunkHeader decodeChunkHeader(const char* p) {
    ChunkHeader h{};
    std::memcpy(h.tag.data(), p, 4);
    LittleEndianReader r(p + 4, kChunkHeaderSize - 4);
    h.length = r.u32();
    h.count = r.u32();
    h.sequence = r.u32();
    h.payloadCrc = r.u32();
    h.headerCrc = r.u32();
    return h;
}

bool chunkHeaderIntact(const char* p) {
    return Crc32::of(p, kChunkHeaderSize - 4) == decodeChunkHeader(p).headerCrc;
}

} // namespace telar::RecordingFormat
