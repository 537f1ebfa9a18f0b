#pragma once
// Streams a .telarrec file while the simulation runs. Frames are buffered into chunks of
// `framesPerChunk` frames; each full chunk is checksummed and written out at once, so
// memory stays at one chunk whatever the length of the run, and a crash leaves a file
// whose complete chunks are all readable.
//
// The file is written under a fresh temporary name (`<path>.XXXXXX.part`, created
// exclusively: never through a planted symbolic link, never over the .part of an earlier
// run) and renamed to `path` by finish(), so a file with the final name is always a
// finished recording. A killed run's .part stays, readable as an unfinished recording. The bytes
// depend only on the info, frames and actions given (no timestamps, no host-dependent
// layout): the same run records to the same bytes.
#include "RecordingInfo.h"
#include "io/SafeFile.h"
#include "runner/FrameSnapshot.h"
#include "util/Result.h"

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

class QIODevice;

namespace telar {

class RecordingWriter {
public:
    RecordingWriter();
    /// Aborts (removes the temporary file) unless finish() succeeded.
    ~RecordingWriter();
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;

    /// Starts `path` (through `<path>.part`): writes the header, META, TOPO and SCEN chunks.
    Status open(const QString& path, const RecordingInfo& info);
    /// Writes into a caller-owned open device (tests, fuzz seeds); finish() does not close it.
    Status open(QIODevice* device, const RecordingInfo& info);

    /// Logs an action at simulated time t; written before the frames that follow it.
    Status addAction(const RecordedAction& a);
    /// A drag event, written with the next chunk of frames (DRAG).
    Status addDrag(const RecordedDrag& e);
    /// Appends a frame (its shape must match the topology given to open()).
    Status addFrame(const FrameSnapshot& frame);

    /// Flushes the last chunk, writes END and renames the file into place.
    Status finish();
    /// Stops and removes the temporary file.
    void abort();

    bool isOpen() const { return device_ != nullptr; }
    const RecordingInfo& info() const { return info_; }
    std::uint64_t frameCount() const { return frames_; }
    /// Bytes written to the device so far (chunks still buffered not included).
    std::uint64_t bytesWritten() const { return written_; }
    /// The temporary file being written (empty for device output).
    QString temporaryPath() const;
    /// The final path given to open() (empty for device output or once finished).
    QString path() const { return path_; }
    /// True when the last failure was the OS's (a write failed: full disk, no permission),
    /// not a frame that does not fit.
    bool ioError() const { return ioError_; }

private:
    Status start(const RecordingInfo& info);
    Status writeChunk(const std::array<char, 4>& tag, std::uint32_t count,
                      const QByteArray& payload);
    Status flushFrames();
    /// Keeps the first failure (later frames are refused with it); Io when ioError_.
    Failure fail(const QString& why);
    QString writeFailure();

    RecordingInfo info_;
    SafeFile::Temporary temp_;
    QIODevice* device_ = nullptr;
    QString path_;
    QByteArray pendingFrames_;
    std::uint32_t pendingCount_ = 0;
    std::vector<RecordedAction> pendingActions_;
    std::vector<RecordedDrag> pendingDrags_;
    std::uint64_t frames_ = 0, actions_ = 0, written_ = 0;
    std::uint32_t sequence_ = 0;
    double lastTime_ = 0.0;
    QString failure_;
    bool ioError_ = false;
};

} // namespace telar
