#include "Crc32.h"

#include <array>

namespace telar::Crc32 {
namespace {
// Slicing-by-4 tables: about 4x faster than the byte-wise loop, which matters because
// every frame chunk is checksummed while recording (and on every open).
struct Tables {
    std::array<std::array<std::uint32_t, 256>, 4> t{};
    constexpr Tables() {
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k)
                c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[0][i] = c;
        }
        for (std::uint32_t i = 0; i < 256; ++i)
            for (int s = 1; s < 4; ++s)
                t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFu];
    }
};
constexpr Tables kTables;
} // namespace

std::uint32_t update(std::uint32_t crc, const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    const auto& t = kTables.t;
    crc = ~crc;
    while (size >= 4) {
        crc ^= std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
               (std::uint32_t(p[3]) << 24);
        crc = t[3][crc & 0xFFu] ^ t[2][(crc >> 8) & 0xFFu] ^ t[1][(crc >> 16) & 0xFFu] ^
              t[0][crc >> 24];
        p += 4;
        size -= 4;
    }
    while (size--)
        crc = t[0][(crc ^ *p++) & 0xFFu] ^ (crc >> 8);
    return ~crc;
}

} // namespace telar::Crc32
