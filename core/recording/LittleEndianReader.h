#pragma once
// Reads little-endian values from a byte range with a bounds check on every read. A read
// past the end (or a length that does not fit in what is left) sets failed() and
// returns zero/empty from then on, so a decoder can read a whole record and check once,
// and a corrupted length can never make it allocate more than the bytes it was given.
#include <QByteArray>
#include <QString>
#include <QtEndian>

#include <bit>
#include <cstdint>
#include <cstring>

namespace telar {

class LittleEndianReader {
public:
    LittleEndianReader(const char* data, qsizetype size) : p_(data), left_(size) {}
    explicit LittleEndianReader(const QByteArray& b) : p_(b.constData()), left_(b.size()) {}

    bool failed() const { return failed_; }
    qsizetype left() const { return failed_ ? 0 : left_; }
    /// Offset of the next byte from the start of the range.
    qsizetype position() const { return pos_; }

    std::uint8_t u8() {
        std::uint8_t v = 0;
        take(&v, 1);
        return v;
    }
    std::uint16_t u16() { return get<std::uint16_t>(); }
    std::uint32_t u32() { return get<std::uint32_t>(); }
    std::uint64_t u64() { return get<std::uint64_t>(); }
    std::int32_t i32() { return std::bit_cast<std::int32_t>(get<std::uint32_t>()); }
    float f32() { return std::bit_cast<float>(get<std::uint32_t>()); }
    double f64() { return std::bit_cast<double>(get<std::uint64_t>()); }
    /// Checks that `count` records of at least `minBytes` each can still follow; use it
    /// before reserving memory for a count read from the file.
    bool canHold(std::uint64_t count, std::uint64_t minBytes) {
        if (failed_ || (minBytes && count > std::uint64_t(left_) / minBytes))
            failed_ = true;
        return !failed_;
    }
    QByteArray blob() {
        const std::uint32_t n = u32();
        if (!canHold(n, 1))
            return {};
        QByteArray b(p_, qsizetype(n));
        skip(n);
        return b;
    }
    QString string() {
        const std::uint32_t n = u32();
        if (!canHold(n, 1))
            return {};
        QString s = QString::fromUtf8(p_, qsizetype(n));
        skip(n);
        return s;
    }
    void skip(std::uint64_t n) {
        if (!canHold(n, 1))
            return;
        p_ += n;
        left_ -= qsizetype(n);
        pos_ += qsizetype(n);
    }
    const char* current() const { return p_; }

private:
    template <typename T> T get() {
        T v{};
        take(&v, sizeof(T));
        return qFromLittleEndian(v);
    }
    void take(void* dst, qsizetype n) {
        if (failed_ || left_ < n) {
            failed_ = true;
            return;
        }
        std::memcpy(dst, p_, std::size_t(n));
        p_ += n;
        left_ -= n;
        pos_ += n;
    }
    const char* p_;
    qsizetype left_;
    qsizetype pos_ = 0;
    bool failed_ = false;
};

} // namespace telar
