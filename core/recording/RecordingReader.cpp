#include "RecordingReader.h"

#include "Crc32.h"
#include "LittleEndianReader.h"
#include "RecordingCodec.h"
#include "RecordingFormat.h"
#include "io/SafeFile.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace telar {
namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("RecordingReader", s);
}
QString tagName(const RecordingFormat::Tag& t) {
    QString s;
    for (char c : t)
        s += (c >= 0x20 && c < 0x7f) ? QChar(c) : QChar('?');
    return s.trimmed();
}
} // namespace

RecordingReader::RecordingReader() = default;
RecordingReader::~RecordingReader() = default;

void RecordingReader::close() {
    device_.reset();
    error_.clear();
    warnings_.clear();
    damage_ = {};
    info_ = {};
    actions_.clear();
    drags_.clear();
    chunks_.clear();
    frameCount_ = 0;
    size_ = 0;
    versionMajor_ = versionMinor_ = 0;
    firstTime_ = lastTime_ = 0.0;
    finished_ = false;
    ioError_ = false;
    lostFrames_.clear();
}

Status RecordingReader::status() const {
    if (isOpen())
        return Status::success();
    return ioError_ ? Status(Failure::io(error_)) : Status(Failure{error_});
}

Status RecordingReader::open(const QString& path) {
    const QString name = QFileInfo(path).fileName();
    // Regular files only: a FIFO would block the reader forever and a device has no size.
    Result<std::unique_ptr<QFile>> file = SafeFile::openForReading(path);
    if (!file) {
        close();
        name_ = name;
        error_ = file.error();
        ioError_ = file.ioError();
        return status();
    }
    return openDevice(std::move(file).value(), name);
}

Status RecordingReader::openBytes(const QByteArray& bytes, const QString& name) {
    auto buffer = std::make_unique<QBuffer>();
    buffer->setData(bytes);
    buffer->open(QIODevice::ReadOnly);
    return openDevice(std::move(buffer), name);
}

Status RecordingReader::openDevice(std::unique_ptr<QIODevice> device, const QString& name) {
    close();
    name_ = name;
    if (!device || !device->isOpen() || !device->isReadable() || device->isSequential()) {
        fatal(tr("cannot read: not a random-access device open for reading"));
        return status();
    }
    device_ = std::move(device);
    if (!walk())
        device_.reset();
    return status();
}

bool RecordingReader::fatal(const QString& why) {
    error_ = tr("%1: %2").arg(name_, why);
    return false;
}

bool RecordingReader::ioFatal(const QString& why) {
    ioError_ = true;
    return fatal(why);
}

bool RecordingReader::readAt(std::int64_t offset, char* dst, std::int64_t n) const {
    if (offset < 0 || n < 0 || offset > size_ || n > size_ - offset)
        return false;
    return device_->seek(offset) && device_->read(dst, n) == n;
}

void RecordingReader::setDamage(Damage::Kind kind, std::int64_t offset, std::uint64_t framesLost,
                                bool estimated, const QString& what) {
    damage_.kind = kind;
    damage_.offset = offset;
    damage_.bytesLost = std::max<std::int64_t>(0, size_ - offset);
    damage_.framesLost = framesLost;
    damage_.framesLostEstimated = estimated;
    damage_.message = tr("%1: %2").arg(name_, what);
    warnings_.prepend(damage_.message);
}

bool RecordingReader::walk() {
    using namespace RecordingFormat;
    size_ = device_->size();
    char hb[kFileHeaderSize];
    const bool magicOk = size_ >= 8 && readAt(0, hb, 8) && std::memcmp(hb, kMagic, 8) == 0;
    if (!magicOk)
        return fatal(tr("not a Telar recording (it does not start with TELARREC)"));
    if (size_ < kFileHeaderSize || !readAt(0, hb, kFileHeaderSize))
        return fatal(
            tr("cut off inside the file header (%1 of %2 bytes)").arg(size_).arg(kFileHeaderSize));
    const FileHeader h = decodeHeader(hb);
    if (Crc32::of(hb, kFileHeaderSize - 4) != h.headerCrc)
        return fatal(tr("the file header is corrupted (checksum mismatch)"));
    if (h.endianMarker == kEndianMarkerSwapped)
        return fatal(tr("written in big-endian byte order; Telar recordings are little-endian"));
    if (h.endianMarker != kEndianMarker)
        return fatal(tr("unknown byte-order marker 0x%1").arg(h.endianMarker, 8, 16, QChar('0')));
    versionMajor_ = h.versionMajor;
    versionMinor_ = h.versionMinor;
    if (h.versionMajor > kVersionMajor || h.versionMajor == 0)
        return fatal(tr("recording format version %1.%2 is not supported (this Telar reads %3.x)")
                         .arg(h.versionMajor)
                         .arg(h.versionMinor)
                         .arg(kVersionMajor));
    if (h.floatSize != sizeof(float))
        return fatal(tr("positions are stored as %1-byte floats; this Telar reads 4-byte floats")
                         .arg(h.floatSize));
    if (h.headerSize < kFileHeaderSize || h.headerSize > size_)
        return fatal(tr("invalid header size %1").arg(h.headerSize));

    bool haveMeta = false, haveTopo = false, warnedUnknown = false;
    std::uint32_t expectedSeq = 0;
    std::int64_t pos = h.headerSize;
    auto framesAfter = [&](std::int64_t from) -> std::uint64_t {
        return haveTopo ? std::uint64_t(std::max<std::int64_t>(0, size_ - from)) / info_.frameSize()
                        : 0;
    };
    auto corrupted = [&](std::int64_t at, const QString& what) {
        const std::uint64_t lost = framesAfter(at);
        setDamage(Damage::Kind::Corrupted, at, lost, true,
                  tr("corrupted at byte %1 (%2): frames from #%3 on are ignored (%4 bytes, "
                     "about %5 frames)")
                      .arg(at)
                      .arg(what)
                      .arg(frameCount_)
                      .arg(size_ - at)
                      .arg(lost));
    };

    // Frames are checked one by one (each has its own CRC) and must move forward in time:
    // a damaged or out-of-order frame is dropped and reported, the frames after it kept.
    std::uint64_t written = 0; // frames the file announces so far, kept or not
    std::uint64_t dropped = 0, backwards = 0;
    double lastKept = -std::numeric_limits<double>::infinity();
    QStringList lostRanges;
    auto noteLost = [&](std::uint64_t first, std::uint64_t count, const QString& why) {
        if (count == 0)
            return;
        dropped += count;
        lostRanges << (count == 1 ? tr("#%1 (%2)").arg(first).arg(why)
                                  : tr("#%1-#%2 (%3)").arg(first).arg(first + count - 1).arg(why));
    };
    // Scans `count` frames at `at` (within `available` bytes); returns how many were read.
    auto scanChunk = [&](std::int64_t at, std::int64_t available, std::uint32_t count,
                         std::uint32_t* crcOut, bool* readFailed) -> std::uint32_t {
        const auto frameSize = std::int64_t(info_.frameSize());
        QByteArray buf(qsizetype(frameSize), Qt::Uninitialized);
        std::uint32_t crc = 0, i = 0;
        bool adjacent = false; // the previous frame of this chunk was kept
        std::uint64_t badFrom = 0, badCount = 0;
        QString badWhy;
        auto flushBad = [&] {
            noteLost(badFrom, badCount, badWhy);
            badCount = 0;
        };
        for (; i < count && std::int64_t(i + 1) * frameSize <= available; ++i) {
            const std::int64_t off = at + std::int64_t(i) * frameSize;
            if (!readAt(off, buf.data(), frameSize)) {
                *readFailed = true;
                break;
            }
            crc = Crc32::update(crc, buf.constData(), std::size_t(frameSize));
            QString why;
            double t = 0;
            if (!RecordingCodec::frameIntact(info_, buf.constData())) {
                why = tr("checksum mismatch");
            } else {
                LittleEndianReader r(buf.constData(), 8);
                t = r.f64();
                if (!(t > lastKept)) {
                    why = tr("time %1 s does not follow %2 s").arg(t).arg(lastKept);
                    ++backwards;
                }
            }
            const std::uint64_t ordinal = written + i;
            if (!why.isEmpty()) {
                if (badCount > 0 && (why != badWhy || badFrom + badCount != ordinal))
                    flushBad();
                if (badCount == 0) {
                    badFrom = ordinal;
                    badWhy = why;
                }
                ++badCount;
                if (damage_.kind == Damage::Kind::None)
                    setDamage(Damage::Kind::Corrupted, off, 0, false,
                              tr("corrupted at byte %1: frame #%2 (in the frame chunk at byte "
                                 "%3): %4")
                                  .arg(off)
                                  .arg(ordinal)
                                  .arg(at - kChunkHeaderSize)
                                  .arg(why));
                adjacent = false;
                continue;
            }
            flushBad();
            if (adjacent)
                ++chunks_.back().count;
            else
                chunks_.push_back({off, 1, frameCount_});
            adjacent = true;
            ++frameCount_;
            lastKept = t;
        }
        flushBad();
        if (crcOut)
            *crcOut = crc;
        return i;
    };

    while (true) {
        const std::int64_t remaining = size_ - pos;
        if (remaining == 0)
            break;
        if (remaining < kChunkHeaderSize) {
            setDamage(Damage::Kind::Truncated, pos, 0, true,
                      tr("cut off at byte %1 inside a chunk header: %2 bytes ignored; the "
                         "frames being written then are lost")
                          .arg(size_)
                          .arg(remaining));
            break;
        }
        char chb[kChunkHeaderSize];
        if (!readAt(pos, chb, kChunkHeaderSize))
            return ioFatal(tr("read error at byte %1: %2").arg(pos).arg(device_->errorString()));
        if (!chunkHeaderIntact(chb)) {
            // Its length cannot be trusted: look for the next intact chunk header.
            const std::int64_t next = haveTopo ? findChunkHeader(pos + 1, expectedSeq) : -1;
            if (next < 0) {
                corrupted(pos, tr("chunk header checksum mismatch"));
                break;
            }
            const std::uint64_t lost =
                std::uint64_t(next - pos) / std::max<std::uint64_t>(1, info_.frameSize());
            if (damage_.kind == Damage::Kind::None)
                setDamage(Damage::Kind::Corrupted, pos, 0, true,
                          tr("corrupted at byte %1 (chunk header checksum mismatch): %2 bytes "
                             "up to the next chunk at byte %3 skipped")
                              .arg(pos)
                              .arg(next - pos)
                              .arg(next));
            else
                warnings_ << tr("%1: corrupted chunk header at byte %2: %3 bytes skipped")
                                 .arg(name_)
                                 .arg(pos)
                                 .arg(next - pos);
            if (lost > 0) {
                noteLost(written, lost, tr("in a damaged chunk, about"));
                written += lost;
                damage_.framesLostEstimated = true;
            }
            char nb[kChunkHeaderSize];
            readAt(next, nb, kChunkHeaderSize);
            expectedSeq = decodeChunkHeader(nb).sequence;
            pos = next;
            continue;
        }
        const ChunkHeader c = decodeChunkHeader(chb);
        const std::int64_t payloadPos = pos + kChunkHeaderSize;
        const std::int64_t available = remaining - kChunkHeaderSize;
        if (c.sequence != expectedSeq) {
            corrupted(pos, tr("chunk number %1 where %2 was expected (duplicated, reordered "
                              "or spliced chunks)")
                               .arg(c.sequence)
                               .arg(expectedSeq));
            break;
        }
        const bool isFrames = c.tag == kTagFrames;
        if (isFrames && !haveTopo)
            return fatal(tr("frames at byte %1 come before the topology").arg(pos));
        if (isFrames && std::uint64_t(c.length) != std::uint64_t(c.count) * info_.frameSize()) {
            corrupted(pos, tr("a frame chunk of %1 bytes cannot hold %2 frames of %3 bytes")
                               .arg(c.length)
                               .arg(c.count)
                               .arg(info_.frameSize()));
            break;
        }
        if (std::int64_t(c.length) > available) {
            if (isFrames) {
                bool readFailed = false;
                const std::uint64_t before = frameCount_;
                const std::uint32_t scanned =
                    scanChunk(payloadPos, available, c.count, nullptr, &readFailed);
                if (readFailed)
                    return ioFatal(
                        tr("read error at byte %1: %2").arg(pos).arg(device_->errorString()));
                const std::uint64_t kept = frameCount_ - before;
                written += scanned;
                const std::int64_t used =
                    payloadPos + std::int64_t(scanned) * std::int64_t(info_.frameSize());
                const Damage earlier = damage_;
                setDamage(Damage::Kind::Truncated, used, c.count - scanned, false,
                          tr("cut off at byte %1: the last frame chunk (byte %2) has %3 of its "
                             "%4 frames complete; %5 frames lost, %6 bytes ignored")
                              .arg(size_)
                              .arg(pos)
                              .arg(kept)
                              .arg(c.count)
                              .arg(c.count - scanned)
                              .arg(size_ - used));
                if (earlier.kind == Damage::Kind::Corrupted) // the first damage is the one kept
                    damage_ = earlier;
            } else {
                setDamage(Damage::Kind::Truncated, pos, 0, true,
                          tr("cut off at byte %1 inside the %2 chunk at byte %3: %4 bytes "
                             "ignored")
                              .arg(size_)
                              .arg(tagName(c.tag))
                              .arg(pos)
                              .arg(remaining));
            }
            break;
        }
        ++expectedSeq;
        if (isFrames) {
            std::uint32_t crc = 0;
            bool readFailed = false;
            scanChunk(payloadPos, c.length, c.count, &crc, &readFailed);
            if (readFailed)
                return ioFatal(
                    tr("read error at byte %1: %2").arg(pos).arg(device_->errorString()));
            written += c.count;
            if (crc != c.payloadCrc && damage_.kind == Damage::Kind::None)
                corrupted(pos, tr("frame chunk checksum mismatch"));
            pos = payloadPos + c.length;
            continue;
        }
        if (c.length > kMaxMetaChunk) {
            corrupted(pos, tr("a %1 chunk of %2 bytes").arg(tagName(c.tag)).arg(c.length));
            break;
        }
        QByteArray payload(qsizetype(c.length), Qt::Uninitialized);
        if (!readAt(payloadPos, payload.data(), c.length))
            return ioFatal(tr("read error at byte %1: %2").arg(pos).arg(device_->errorString()));
        if (Crc32::of(payload.constData(), payload.size()) != c.payloadCrc) {
            if (c.tag == kTagMeta || c.tag == kTagTopology || !haveTopo) {
                corrupted(pos, tr("%1 chunk checksum mismatch").arg(tagName(c.tag)));
                break;
            }
            // The header is sound, so its length is: skip only this chunk.
            const QString what =
                c.tag == kTagScene     ? tr("the scene description is lost")
                : c.tag == kTagActions ? tr("%1 recorded actions are lost").arg(c.count)
                : c.tag == kTagDrags   ? tr("%1 recorded drag events are lost").arg(c.count)
                                       : tr("skipped");
            if (damage_.kind == Damage::Kind::None)
                setDamage(Damage::Kind::Corrupted, pos, 0, false,
                          tr("corrupted at byte %1 (%2 chunk checksum mismatch): %3; the frames "
                             "after it are kept")
                              .arg(pos)
                              .arg(tagName(c.tag), what));
            else
                warnings_ << tr("%1: corrupted %2 chunk at byte %3: %4")
                                 .arg(name_, tagName(c.tag))
                                 .arg(pos)
                                 .arg(what);
            if (c.tag == kTagEnd) {
                pos = payloadPos + c.length;
                break;
            }
            pos = payloadPos + c.length;
            continue;
        }
        if (c.tag == kTagMeta) {
            if (Status s = RecordingCodec::decodeMeta(payload, &info_); !s)
                return fatal(s.error());
            haveMeta = true;
        } else if (c.tag == kTagTopology) {
            if (!haveMeta)
                return fatal(tr("the topology comes before the META chunk"));
            if (haveTopo)
                return fatal(tr("a second topology chunk at byte %1").arg(pos));
            if (Status s = RecordingCodec::decodeTopology(payload, &info_); !s)
                return fatal(s.error());
            haveTopo = true;
        } else if (c.tag == kTagScene) {
            info_.sceneDescription = payload;
        } else if (c.tag == kTagActions) {
            if (Status s = RecordingCodec::decodeActions(payload, c.count, &actions_); !s) {
                corrupted(pos, s.error());
                break;
            }
        } else if (c.tag == kTagDrags) {
            if (Status s = RecordingCodec::decodeDrags(payload, c.count, &drags_); !s) {
                corrupted(pos, s.error());
                break;
            }
        } else if (c.tag == kTagEnd) {
            finished_ = true;
            pos = payloadPos + c.length;
            if (pos < size_)
                warnings_ << tr("%1: %2 bytes after the end of the recording are ignored")
                                 .arg(name_)
                                 .arg(size_ - pos);
            break;
        } else if (!warnedUnknown) {
            warnedUnknown = true;
            warnings_ << tr("%1: unknown chunk '%2' at byte %3 skipped (written by a newer "
                            "Telar?)")
                             .arg(name_, tagName(c.tag))
                             .arg(pos);
        }
        pos = payloadPos + c.length;
    }
    if (dropped > 0) {
        damage_.framesLost += dropped;
        lostFrames_ = lostRanges;
        const QString list = lostRanges.mid(0, 8).join(QStringLiteral(", ")) +
                             (lostRanges.size() > 8 ? tr(", ...") : QString());
        warnings_ << tr("%1: %2 of %3 frames lost: %4; the %5 others are kept")
                         .arg(name_)
                         .arg(dropped)
                         .arg(written)
                         .arg(list)
                         .arg(frameCount_);
    }
    if (backwards > 0)
        warnings_ << tr("%1: %2 frames out of time order (duplicated or reordered) dropped")
                         .arg(name_)
                         .arg(backwards);

    if (!haveMeta || !haveTopo) {
        const QString missing = !haveMeta ? tr("no META chunk") : tr("no topology chunk");
        return fatal(damage_.kind != Damage::Kind::None ? tr("%1; %2").arg(missing, damage_.message)
                                                        : missing);
    }
    if (!finished_ && damage_.kind == Damage::Kind::None)
        setDamage(Damage::Kind::Unfinished, size_, 0, true,
                  tr("the recording was not finished (no end marker): its %1 frames are "
                     "intact, later ones may be missing")
                      .arg(frameCount_));
    if (frameCount_ > 0 &&
        (!readFrameTime(0, &firstTime_) || !readFrameTime(frameCount_ - 1, &lastTime_)))
        return ioFatal(tr("read error: %1").arg(device_->errorString()));
    return true;
}

std::int64_t RecordingReader::findChunkHeader(std::int64_t from, std::uint32_t minSequence) const {
    using namespace RecordingFormat;
    constexpr std::int64_t kBlock = 1 << 20;
    QByteArray buf;
    for (std::int64_t at = from; at + kChunkHeaderSize <= size_;) {
        const std::int64_t n = std::min<std::int64_t>(kBlock + kChunkHeaderSize, size_ - at);
        buf.resize(qsizetype(n));
        if (!readAt(at, buf.data(), n))
            return -1;
        for (std::int64_t i = 0; i + kChunkHeaderSize <= n; ++i)
            if (chunkHeaderIntact(buf.constData() + i) &&
                decodeChunkHeader(buf.constData() + i).sequence >= minSequence)
                return at + i;
        at += n - kChunkHeaderSize + 1;
    }
    return -1;
}

bool RecordingReader::readFrameTime(std::uint64_t k, double* t) const {
    auto it =
        std::upper_bound(chunks_.begin(), chunks_.end(), k,
                         [](std::uint64_t v, const FrameChunk& c) { return v < c.firstFrame; });
    if (it == chunks_.begin())
        return false;
    --it;
    char b[8];
    if (!readAt(it->offset + std::int64_t((k - it->firstFrame) * info_.frameSize()), b, 8))
        return false;
    LittleEndianReader r(b, 8);
    *t = r.f64();
    return true;
}

Status RecordingReader::readFrame(std::uint64_t k, FrameSnapshot* out, bool normals) const {
    if (!device_ || k >= frameCount_)
        return Failure{
            tr("%1: no frame %2 (the recording has %3)").arg(name_).arg(k).arg(frameCount_)};
    auto it =
        std::upper_bound(chunks_.begin(), chunks_.end(), k,
                         [](std::uint64_t v, const FrameChunk& c) { return v < c.firstFrame; });
    --it; // chunks_ starts at frame 0, so it != begin()
    const auto fs = std::int64_t(info_.frameSize());
    const std::int64_t at = it->offset + std::int64_t(k - it->firstFrame) * fs;
    QByteArray buf(qsizetype(fs), Qt::Uninitialized);
    if (!readAt(at, buf.data(), fs) || !RecordingCodec::frameIntact(info_, buf.constData()))
        return Failure{tr("%1: frame %2 at byte %3 cannot be read or changed since the file was "
                          "opened")
                           .arg(name_)
                           .arg(k)
                           .arg(at)};
    RecordingCodec::decodeFrame(info_, buf.constData(), out, normals);
    return Status::success();
}

double RecordingReader::maxRecordedStrain() const {
    float worst = 0.0f;
    const auto fs = std::int64_t(info_.frameSize());
    for (const FrameChunk& c : chunks_)
        for (std::uint32_t i = 0; i < c.count; ++i) {
            char b[4];
            if (!readAt(c.offset + std::int64_t(i) * fs + 20, b, 4))
                return double(worst);
            LittleEndianReader r(b, 4);
            const float s = r.f32();
            if (std::isfinite(s))
                worst = std::max(worst, s);
        }
    return double(worst);
}

std::uint64_t RecordingReader::frameAt(double t) const {
    // Frame times grow with k: binary search over times read on demand.
    std::uint64_t lo = 0, hi = frameCount_;
    while (hi - lo > 1) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        double tm = 0;
        if (!readFrameTime(mid, &tm))
            break;
        if (tm <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

} // namespace telar
