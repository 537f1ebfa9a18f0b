#include "PlaybackController.h"

#include "RecordingScene.h"

#include "recording/RecordingReader.h"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace telar::desktop {

PlaybackController::PlaybackController(const PluginRegistry& registry, QObject* parent)
    : QObject(parent), registry_(registry), reader_(std::make_unique<RecordingReader>()) {
    timer_ = new QTimer(this);
    timer_->setInterval(16);
    connect(timer_, &QTimer::timeout, this, &PlaybackController::tick);
}

PlaybackController::~PlaybackController() = default;

bool PlaybackController::open(const QString& path, QString* error, QString* note) {
    auto reader = std::make_unique<RecordingReader>();
    if (!reader->open(path)) {
        if (error)
            *error = reader->error();
        return false;
    }
    if (reader->frameCount() == 0) {
        if (error)
            *error = tr("%1: the recording has no frames").arg(reader->name());
        return false;
    }
    setPlaying(false);
    QString remark;
    scene_ = sceneInfoOfRecording(*reader, registry_, &remark);
    if (!reader->warnings().isEmpty())
        remark = (remark.isEmpty() ? QString() : remark + QStringLiteral("; ")) +
                 reader->warnings().join(QStringLiteral("; "));
    if (note)
        *note = remark;
    reader_ = std::move(reader);
    path_ = path;
    index_ = 0;
    show(0, reader_->firstTime());
    Q_EMIT opened();
    return true;
}

void PlaybackController::close() {
    setPlaying(false);
    reader_ = std::make_unique<RecordingReader>();
    path_.clear();
    scene_.reset();
    frame_.reset();
    Q_EMIT closed();
}

bool PlaybackController::isOpen() const {
    return reader_->isOpen();
}
std::uint64_t PlaybackController::frameCount() const {
    return reader_->frameCount();
}
double PlaybackController::startTime() const {
    return reader_->firstTime();
}
double PlaybackController::endTime() const {
    return reader_->lastTime();
}

void PlaybackController::seek(double t) {
    if (!isOpen())
        return;
    t = std::clamp(t, startTime(), endTime());
    show(reader_->frameAt(t), t);
}

void PlaybackController::seekFrame(std::uint64_t k) {
    if (!isOpen())
        return;
    k = std::min(k, frameCount() - 1);
    if (k == index_ && frame_) {
        time_ = frame_->time;
        Q_EMIT frameChanged();
        return;
    }
    show(k, -1.0);
}

void PlaybackController::show(std::uint64_t k, double t) {
    if (!frame_ || k != index_) {
        auto f = std::make_shared<FrameSnapshot>();
        if (!reader_->readFrame(k, f.get()))
            return; // the file changed under us: keep the last good frame
        frame_ = std::move(f);
        index_ = k;
    }
    time_ = t < 0.0 ? frame_->time : t;
    Q_EMIT frameChanged();
}

void PlaybackController::setPlaying(bool playing) {
    playing = playing && isOpen();
    if (playing == playing_)
        return;
    playing_ = playing;
    if (playing_) {
        if (time_ >= endTime())
            seek(startTime());
        wall_.start();
        timer_->start();
    } else {
        timer_->stop();
    }
    Q_EMIT playingChanged(playing_);
}

void PlaybackController::tick() {
    const double elapsed = double(wall_.nsecsElapsed()) * 1e-9;
    wall_.restart();
    double t = time_ + elapsed * speed_;
    if (t > endTime()) {
        if (loop_ && endTime() > startTime()) {
            t = startTime() + std::fmod(t - startTime(), endTime() - startTime());
        } else {
            seek(endTime());
            setPlaying(false);
            return;
        }
    }
    seek(t);
}

} // namespace telar::desktop
