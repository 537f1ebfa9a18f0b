#pragma once
// CRC-32 (IEEE 802.3, the zlib/PNG polynomial 0xEDB88320 reflected). qChecksum is only a
// CRC-16, too weak for multi-megabyte chunks, so the recording format carries its own.
#include <cstddef>
#include <cstdint>

namespace telar::Crc32 {

/// Continues a running CRC: crc = update(crc, ...) over pieces equals one call over the
/// concatenation. Start with 0.
std::uint32_t update(std::uint32_t crc, const void* data, std::size_t size);
inline std::uint32_t of(const void* data, std::size_t size) {
    return update(0, data, size);
}

} // namespace telar::Crc32
