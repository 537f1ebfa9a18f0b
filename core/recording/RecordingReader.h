#pragma once
// Opens a .telarrec recording and gives random access to its frames.
//
// Opening walks the chunks once, checks every checksum and builds an index of the frame
// chunks, so frame k is one seek and one read. Damage is not fatal as long as the header
// and topology are sound:
//  - a file cut off (a crash or a full disk while recording) keeps every complete frame,
//    and damage() says at which byte it ends and how many frames/bytes were lost;
//  - a corrupted frame is reported with its byte offset and dropped, the frames after it
//    kept (each frame has its own CRC); a corrupted chunk whose header is intact is skipped
//    (its length can be trusted); after a corrupted chunk header the reader looks for the
//    next intact one; frames whose time does not move forward (duplicated, reordered) are
//    dropped and reported; lostFrames() lists what was dropped;
//  - a file without its END chunk (cut exactly between chunks) is reported as unfinished.
// Fatal problems (not a recording, wrong magic, newer major version, other byte order or
// float size, damaged header or topology) make open() return false with error() set.
// Every length read from the file is checked against the file size before use.
//
// Not thread-safe: readFrame() moves the device's position.
#include "RecordingInfo.h"
#include "runner/FrameSnapshot.h"
#include "util/Result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <vector>

class QIODevice;

namespace telar {

class RecordingReader {
public:
    struct Damage {
        enum class Kind {
            None,       ///< intact and finished
            Unfinished, ///< every chunk is sound but the END chunk is missing
            Truncated,  ///< the file stops inside a chunk
            Corrupted,  ///< a checksum or structure check failed
        };
        Kind kind = Kind::None;
        std::int64_t offset = -1;     ///< byte where the damage starts (chunk or frame)
        std::int64_t bytesLost = 0;   ///< bytes from the damage to the end of the file not used
        std::uint64_t framesLost = 0; ///< frames known (or estimated) to be lost
        bool framesLostEstimated = false;
        QString message; ///< one line, for people
    };

    RecordingReader();
    ~RecordingReader();
    RecordingReader(const RecordingReader&) = delete;
    RecordingReader& operator=(const RecordingReader&) = delete;

    /// Opens a file; a failure (an Io one for an OS reason) when it cannot be used at all. The
    /// reader keeps the message too (error(), ioError()) for the calls that follow.
    Status open(const QString& path);
    /// Reads from memory (the bytes are shared, not copied).
    Status openBytes(const QByteArray& bytes, const QString& name = QStringLiteral("recording"));
    /// Reads from a random-access device opened for reading, which the reader then owns.
    Status openDevice(std::unique_ptr<QIODevice> device, const QString& name);
    void close();

    bool isOpen() const { return device_ != nullptr; }
    QString error() const { return error_; }
    /// True when open() failed for an OS reason (permissions, a read error), not because
    /// of what the file holds.
    bool ioError() const { return ioError_; }
    /// The name used in messages (file name).
    QString name() const { return name_; }
    const Damage& damage() const { return damage_; }
    /// Damage and other remarks (trailing bytes, unknown chunks), one line each.
    QStringList warnings() const { return warnings_; }
    /// The frames dropped while reading, as written ordinals with the reason:
    /// "#4 (checksum mismatch)", "#7-#9 (time 0.2 s does not follow 0.3 s)".
    const QStringList& lostFrames() const { return lostFrames_; }

    std::uint16_t versionMajor() const { return versionMajor_; }
    std::uint16_t versionMinor() const { return versionMinor_; }
    const RecordingInfo& info() const { return info_; }
    const std::vector<RecordedAction>& actions() const { return actions_; }
    /// Drag events, in time order (recordings of version 1.1 and later).
    const std::vector<RecordedDrag>& drags() const { return drags_; }
    std::uint64_t frameCount() const { return frameCount_; }
    /// Simulated time of the first and last frames (0 when there are none).
    double firstTime() const { return firstTime_; }
    double lastTime() const { return lastTime_; }
    double duration() const { return lastTime_ - firstTime_; }
    std::int64_t fileSize() const { return size_; }
    /// True if the END chunk was read.
    bool finished() const { return finished_; }

    /// Reads frame k (0-based). Normals are computed from the triangles when `normals`.
    /// A failure if k is out of range or the bytes changed since open().
    Status readFrame(std::uint64_t k, FrameSnapshot* out, bool normals = true) const;
    /// The largest structural strain stored in the frames (each frame records its own), or
    /// 0 without frames. Reads 4 bytes per frame.
    double maxRecordedStrain() const;
    /// Index of the last frame whose time is <= t (0 if t is before the first).
    std::uint64_t frameAt(double t) const;

private:
    struct FrameChunk {
        std::int64_t offset; ///< byte of the first frame
        std::uint32_t count; ///< usable frames
        std::uint64_t firstFrame;
    };
    /// Success when open, else the failure error() and ioError() describe.
    Status status() const;
    bool fatal(const QString& why);
    bool ioFatal(const QString& why);
    bool readAt(std::int64_t offset, char* dst, std::int64_t n) const;
    bool walk();
    /// Offset of the first intact chunk header at or after `from` with a sequence number
    /// of at least `minSequence`, or -1.
    std::int64_t findChunkHeader(std::int64_t from, std::uint32_t minSequence) const;
    bool readFrameTime(std::uint64_t k, double* t) const;
    void setDamage(Damage::Kind kind, std::int64_t offset, std::uint64_t framesLost, bool estimated,
                   const QString& what);

    std::unique_ptr<QIODevice> device_;
    QString name_, error_;
    QStringList warnings_, lostFrames_;
    Damage damage_;
    RecordingInfo info_;
    std::vector<RecordedAction> actions_;
    std::vector<RecordedDrag> drags_;
    std::vector<FrameChunk> chunks_;
    std::uint64_t frameCount_ = 0;
    std::int64_t size_ = 0;
    std::uint16_t versionMajor_ = 0, versionMinor_ = 0;
    double firstTime_ = 0.0, lastTime_ = 0.0;
    bool finished_ = false;
    bool ioError_ = false;
};

} // namespace telar
