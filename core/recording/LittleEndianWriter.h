#pragma once
// Appends little-endian values to a QByteArray: the on-disk byte order of .telarrec and
// PC2 is little-endian whatever the host, so every multi-byte value goes through
// qToLittleEndian instead of a raw memcpy of host memory.
#include <QByteArray>
#include <QString>
#include <QtEndian>

#include <bit>
#include <cstdint>

namespace telar {

class LittleEndianWriter {
public:
    explicit LittleEndianWriter(QByteArray* out) : out_(out) {}

    void u8(std::uint8_t v) { out_->append(char(v)); }
    void u16(std::uint16_t v) { put(v); }
    void u32(std::uint32_t v) { put(v); }
    void u64(std::uint64_t v) { put(v); }
    void i32(std::int32_t v) { put(std::bit_cast<std::uint32_t>(v)); }
    void f32(float v) { put(std::bit_cast<std::uint32_t>(v)); }
    void f64(double v) { put(std::bit_cast<std::uint64_t>(v)); }
    void bytes(const char* p, qsizetype n) { out_->append(p, n); }
    /// u32 byte length + UTF-8 bytes.
    void string(const QString& s) {
        const QByteArray u = s.toUtf8();
        u32(std::uint32_t(u.size()));
        out_->append(u);
    }
    void blob(const QByteArray& b) {
        u32(std::uint32_t(b.size()));
        out_->append(b);
    }

private:
    template <typename T> void put(T v) {
        const T le = qToLittleEndian(v);
        out_->append(reinterpret_cast<const char*>(&le), sizeof(T));
    }
    QByteArray* out_;
};

} // namespace telar
