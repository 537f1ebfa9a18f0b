#pragma once
// The .telarrec byte layout. Everything on disk is little-endian (written through
// qToLittleEndian, never by dumping host structs), floats are IEEE-754 binary32.
//
//   FileHeader (32 bytes)
//   Chunk*     each: ChunkHeader (24 bytes) + payload (ChunkHeader::length bytes)
//
// Chunk order written by RecordingWriter:
//   META  app version, scene id, fps, dt, frames per chunk
//   TOPO  per cloth: name, grid size, vertex count, triangles, UVs; per body: name;
//         the look (textures, colours, props, sky, camera)
//   SCEN  the scene description it came from (.telar JSON bytes)
//   then, as the run goes on, repeated:
//   ACTN  actions the user took since the previous chunk (time, id, on/off)
//   DRAG  (since 1.1) particles the user dragged since the previous chunk: per event f64
//         time, u8 kind (0 grab, 1 move, 2 release), u32 cloth, column, row, f64 x, y, z
//         of the target (doubles, so that a replay steers exactly as the run did)
//   FRMS  `count` frames of equal size (see frameSize())
//   END   frame count, action count, duration: the recording was finished cleanly
//
// A chunk's header carries its own CRC-32, so a reader can tell a file that was cut off
// (a sound header announcing more bytes than are left) from a corrupted one (a header or
// payload whose checksum does not match). Unknown chunk tags with sound checksums are
// skipped, so a newer minor version can add chunks.
//
// One frame inside FRMS (all little-endian):
//   f64 time (s), u64 step, f32 kinetic energy (J), f32 max structural strain,
//   per cloth: f32 x,y,z per vertex; per body: f32 x,y,z, radius (m);
//   u32 CRC-32 of the frame's bytes before it.
// The per-frame CRC lets a reader keep the complete frames of a chunk that was cut off
// or damaged part-way, not only whole chunks.
#include <QByteArray>

#include <array>
#include <cstdint>

namespace telar::RecordingFormat {

inline constexpr char kMagic[8] = {'T', 'E', 'L', 'A', 'R', 'R', 'E', 'C'};
inline constexpr std::uint16_t kVersionMajor = 1;
inline constexpr std::uint16_t kVersionMinor = 1; ///< 1: DRAG chunks
/// Written as a little-endian u32: bytes 04 03 02 01. A file whose bytes read 01 02 03 04
/// came from a writer that used big-endian and is refused.
inline constexpr std::uint32_t kEndianMarker = 0x01020304u;
inline constexpr std::uint32_t kEndianMarkerSwapped = 0x04030201u;

/// The fixed file header (the in-memory mirror of the first 32 bytes of the file; the
/// bytes are produced field by field by encodeHeader()).
struct FileHeader {             // 32 bytes
    char magic[8];              ///< "TELARREC"
    std::uint16_t versionMajor; ///< a reader refuses a newer major
    std::uint16_t versionMinor; ///< newer minors only add chunks
    std::uint32_t endianMarker; ///< kEndianMarker
    std::uint16_t floatSize;    ///< sizeof(float) of the position data: 4
    std::uint16_t headerSize;   ///< bytes before the first chunk (>= 32)
    std::uint32_t flags;        ///< 0, reserved
    std::uint32_t reserved;     ///< 0
    std::uint32_t headerCrc;    ///< CRC-32 of the 28 bytes before it
};
static_assert(sizeof(FileHeader) == 32, "FileHeader must have no padding");
inline constexpr int kFileHeaderSize = 32;

using Tag = std::array<char, 4>;
inline constexpr Tag kTagMeta = {'M', 'E', 'T', 'A'};
inline constexpr Tag kTagTopology = {'T', 'O', 'P', 'O'};
inline constexpr Tag kTagScene = {'S', 'C', 'E', 'N'};
inline constexpr Tag kTagActions = {'A', 'C', 'T', 'N'};
inline constexpr Tag kTagDrags = {'D', 'R', 'A', 'G'};
inline constexpr Tag kTagFrames = {'F', 'R', 'M', 'S'};
inline constexpr Tag kTagEnd = {'E', 'N', 'D', ' '};

struct ChunkHeader {          // 24 bytes
    Tag tag;                  ///< kTag*
    std::uint32_t length;     ///< payload bytes after this header
    std::uint32_t count;      ///< FRMS: frames; ACTN: actions; DRAG: events; others: 0
    std::uint32_t sequence;   ///< 0, 1, 2... in file order: catches spliced files
    std::uint32_t payloadCrc; ///< CRC-32 of the payload
    std::uint32_t headerCrc;  ///< CRC-32 of the 20 bytes before it
};
static_assert(sizeof(ChunkHeader) == 24, "ChunkHeader must have no padding");
inline constexpr int kChunkHeaderSize = 24;

/// Bytes of one frame before the per-cloth data.
inline constexpr std::uint64_t kFramePrefixSize = 8 + 8 + 4 + 4;
/// Bytes per body in a frame.
inline constexpr std::uint64_t kBodyFrameSize = 16;
/// Bytes of one frame after the body data (its CRC-32).
inline constexpr std::uint64_t kFrameSuffixSize = 4;

/// Largest non-frame chunk a reader accepts (a sanity bound on top of the file size).
inline constexpr std::uint32_t kMaxMetaChunk = 256u << 20;

QByteArray encodeHeader(const FileHeader& h);
/// Decodes 32 bytes (no checks besides the size).
FileHeader decodeHeader(const char* p);
FileHeader makeHeader();

QByteArray encodeChunkHeader(const ChunkHeader& h); ///< fills headerCrc
ChunkHeader decodeChunkHeader(const char* p);
/// True if the stored headerCrc matches the other 20 bytes.
bool chunkHeaderIntact(const char* p);

} // namespace telar::RecordingFormat
