#include "RecordingWriter.h"

#include "Crc32.h"
#include "LittleEndianWriter.h"
#include "RecordingCodec.h"
#include "RecordingFormat.h"
#include "io/SafeFile.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace telar {
namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("RecordingWriter", s);
}
} // namespace

RecordingWriter::RecordingWriter() = default;

RecordingWriter::~RecordingWriter() {
    abort();
}

QString RecordingWriter::temporaryPath() const {
    return temp_.path;
}

Failure RecordingWriter::fail(const QString& why) {
    if (failure_.isEmpty())
        failure_ = why;
    return Failure{why, ioError_ ? Failure::Kind::Io : Failure::Kind::Invalid};
}

Status RecordingWriter::open(const QString& path, const RecordingInfo& info) {
    abort();
    ioError_ = false;
    // Refuse a folder, a device or a missing folder now, not after the whole run.
    if (const Status usable = SafeFile::checkDestination(path); !usable) {
        ioError_ = usable.ioError();
        return fail(usable.error());
    }
    // A fresh, exclusively created temporary: never a planted symbolic link, never the
    // .part of an earlier (killed) run, which keeps its frames.
    Result<SafeFile::Temporary> temp = SafeFile::createTemporary(path);
    if (!temp) {
        ioError_ = true;
        return fail(temp.error());
    }
    temp_ = std::move(temp).value();
    path_ = path;
    device_ = temp_.file.get();
    return start(info);
}

Status RecordingWriter::open(QIODevice* device, const RecordingInfo& info) {
    abort();
    ioError_ = false;
    device_ = device;
    return start(info);
}

Status RecordingWriter::start(const RecordingInfo& info) {
    info_ = info;
    if (info_.framesPerChunk == 0)
        info_.framesPerChunk = 1;
    failure_.clear();
    frames_ = actions_ = written_ = 0;
    sequence_ = 0;
    pendingFrames_.clear();
    pendingCount_ = 0;
    pendingActions_.clear();
    pendingDrags_.clear();
    lastTime_ = 0.0;
    if (info_.frameSize() > 0xFFFFFFFFull / info_.framesPerChunk)
        info_.framesPerChunk = std::uint32_t(std::max<std::uint64_t>(
            1, 0x7FFFFFFFull / std::max<std::uint64_t>(1, info_.frameSize())));
    const QByteArray header = RecordingFormat::encodeHeader(RecordingFormat::makeHeader());
    if (!SafeFile::writeAll(*device_, header)) {
        const QString why = writeFailure();
        abort();
        return fail(why);
    }
    written_ += std::uint64_t(header.size());
    Status s = writeChunk(RecordingFormat::kTagMeta, 0, RecordingCodec::encodeMeta(info_));
    if (s)
        s = writeChunk(RecordingFormat::kTagTopology, 0, RecordingCodec::encodeTopology(info_));
    if (s)
        s = writeChunk(RecordingFormat::kTagScene, 0, info_.sceneDescription);
    if (!s)
        abort();
    return s;
}

Status RecordingWriter::writeChunk(const std::array<char, 4>& tag, std::uint32_t count,
                                   const QByteArray& payload) {
    RecordingFormat::ChunkHeader h{};
    h.tag = tag;
    h.length = std::uint32_t(payload.size());
    h.count = count;
    h.sequence = sequence_++;
    h.payloadCrc = Crc32::of(payload.constData(), std::size_t(payload.size()));
    const QByteArray hb = RecordingFormat::encodeChunkHeader(h);
    // The file is unbuffered: each chunk reaches the OS at once (a crash of the app loses at
    // most the chunk being filled) and a failed write (full disk) is seen here, at once.
    if (!SafeFile::writeAll(*device_, hb) || !SafeFile::writeAll(*device_, payload))
        return fail(writeFailure());
    written_ += std::uint64_t(hb.size() + payload.size());
    return Status::success();
}

Status RecordingWriter::addAction(const RecordedAction& a) {
    if (!device_)
        return fail(tr("the recording is not open"));
    pendingActions_.push_back(a);
    ++actions_;
    return Status::success();
}

Status RecordingWriter::addDrag(const RecordedDrag& e) {
    if (!device_)
        return fail(tr("the recording is not open"));
    pendingDrags_.push_back(e);
    return Status::success();
}

Status RecordingWriter::flushFrames() {
    if (!pendingDrags_.empty()) {
        if (Status s = writeChunk(RecordingFormat::kTagDrags, std::uint32_t(pendingDrags_.size()),
                                  RecordingCodec::encodeDrags(pendingDrags_));
            !s)
            return s;
        pendingDrags_.clear();
    }
    if (!pendingActions_.empty()) {
        if (Status s =
                writeChunk(RecordingFormat::kTagActions, std::uint32_t(pendingActions_.size()),
                           RecordingCodec::encodeActions(pendingActions_));
            !s)
            return s;
        pendingActions_.clear();
    }
    if (pendingCount_ > 0) {
        if (Status s = writeChunk(RecordingFormat::kTagFrames, pendingCount_, pendingFrames_); !s)
            return s;
        pendingFrames_.resize(0); // keeps the capacity for the next chunk
        pendingCount_ = 0;
    }
    return Status::success();
}

Status RecordingWriter::addFrame(const FrameSnapshot& frame) {
    if (!device_)
        return fail(tr("the recording is not open"));
    if (!failure_.isEmpty())
        return fail(failure_);
    const QString bad = RecordingCodec::checkFrame(info_, frame);
    if (!bad.isEmpty())
        return Failure{tr("frame %1 does not fit the recording: %2").arg(frames_).arg(bad)};
    if (pendingCount_ == 0)
        pendingFrames_.reserve(qsizetype(info_.frameSize() * info_.framesPerChunk));
    RecordingCodec::encodeFrame(info_, frame, &pendingFrames_);
    ++pendingCount_;
    ++frames_;
    lastTime_ = frame.time;
    if (pendingCount_ >= info_.framesPerChunk)
        return flushFrames();
    return Status::success();
}

Status RecordingWriter::finish() {
    if (!device_)
        return fail(tr("the recording is not open"));
    if (!failure_.isEmpty()) {
        const QString why = failure_;
        abort();
        return fail(why);
    }
    QByteArray end;
    LittleEndianWriter w(&end);
    w.u64(frames_);
    w.u64(actions_);
    w.f64(lastTime_);
    Status s = flushFrames();
    if (s)
        s = writeChunk(RecordingFormat::kTagEnd, 0, end);
    if (!s) {
        abort();
        return s;
    }
    if (temp_) {
        temp_.file->close();
        // rename(2) replaces an existing file atomically; QFile::rename would refuse.
        if (Status moved = SafeFile::replace(temp_.path, path_); !moved) {
            // The recording is complete: keep it under its temporary name rather than lose it.
            const QString why =
                tr("%1; the finished recording is kept as %2").arg(moved.error(), temp_.path);
            ioError_ = true;
            temp_.file.reset();
            temp_.path.clear();
            abort();
            return fail(why);
        }
        temp_.file.reset();
        temp_.path.clear();
    }
    device_ = nullptr;
    path_.clear();
    return Status::success();
}

QString RecordingWriter::writeFailure() {
    ioError_ = true;
    const QString where = path_.isEmpty() ? tr("the recording") : QFileInfo(path_).fileName();
    const QFileDevice* f = qobject_cast<const QFileDevice*>(device_);
    if (f && f->error() == QFileDevice::NoError)
        return tr("%1: cannot write: short write (disk full or file too large)").arg(where);
    return tr("%1: cannot write: %2").arg(where, device_->errorString());
}

void RecordingWriter::abort() {
    temp_.discard(); // only the temporary this writer created
    device_ = nullptr;
    path_.clear();
    pendingFrames_.clear();
    pendingCount_ = 0;
    pendingActions_.clear();
    pendingDrags_.clear();
}

} // namespace telar
