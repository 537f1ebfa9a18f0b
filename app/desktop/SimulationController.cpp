#include "SimulationController.h"

#include "SimulationWorker.h"

namespace telar::desktop {

SimulationController::SimulationController(const PluginRegistry& registry, QObject* parent)
    : QObject(parent) {
    qRegisterMetaType<SceneInfoPtr>();
    qRegisterMetaType<FramePtr>();
    worker_ = new SimulationWorker(registry);
    worker_->moveToThread(&thread_);
    thread_.setObjectName(QStringLiteral("telar-simulation"));
    connect(worker_, &SimulationWorker::sceneChanged, this, [this](SceneInfoPtr info, bool fresh) {
        scene_ = info;
        Q_EMIT sceneChanged(info, fresh);
    });
    connect(worker_, &SimulationWorker::playingChanged, this, [this](bool playing) {
        playing_ = playing;
        Q_EMIT playingChanged(playing);
    });
    connect(worker_, &SimulationWorker::healthChanged, this,
            [this](bool healthy, const QString& message) {
                healthy_ = healthy;
                healthMessage_ = message;
                Q_EMIT healthChanged(healthy, message);
            });
    connect(worker_, &SimulationWorker::errorOccurred, this, &SimulationController::errorOccurred);
    thread_.start();
}

SimulationController::~SimulationController() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->setPlaying(false); }, Qt::BlockingQueuedConnection);
    thread_.quit();
    thread_.wait();
    delete worker_; // its thread has finished: safe from here
}

bool SimulationController::load(const SceneDescription& d, QString* error) {
    bool ok = false;
    QString message;
    QMetaObject::invokeMethod(
        worker_, [&] { ok = worker_->load(d, &message); }, Qt::BlockingQueuedConnection);
    if (!ok && error)
        *error = message;
    return ok;
}

void SimulationController::setValue(const QString& path, const QVariant& value) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, path, value] { w->setValue(path, value); }, Qt::QueuedConnection);
}

void SimulationController::applyDescription(const SceneDescription& d) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, d] { w->applyDescription(d); }, Qt::QueuedConnection);
}

void SimulationController::action(const QString& id, bool on) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, id, on] { w->action(id, on); }, Qt::QueuedConnection);
}

void SimulationController::setPlaying(bool playing) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, playing] { w->setPlaying(playing); }, Qt::QueuedConnection);
}

void SimulationController::step() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->stepOnce(); }, Qt::QueuedConnection);
}

void SimulationController::reset() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->reset(); }, Qt::QueuedConnection);
}

void SimulationController::advanceToBlocking(double t) {
    QMetaObject::invokeMethod(
        worker_,
        [w = worker_, t] {
            w->setPlaying(false);
            w->advanceTo(t);
        },
        Qt::BlockingQueuedConnection);
}

void SimulationController::withRunner(const std::function<void(Runner&)>& fn, bool rebuilt) {
    QMetaObject::invokeMethod(
        worker_, [&] { worker_->withRunner(fn, rebuilt); }, Qt::BlockingQueuedConnection);
}

void SimulationController::setStepHook(std::function<void(const Runner&)> hook) {
    QMetaObject::invokeMethod(
        worker_, [&] { worker_->setStepHook(std::move(hook)); }, Qt::BlockingQueuedConnection);
}

FramePtr SimulationController::latestFrame() const {
    return worker_->latestFrame();
}
double SimulationController::stepsPerSecond() const {
    return worker_->stepsPerSecond();
}
std::uint64_t SimulationController::totalSteps() const {
    return worker_->totalSteps();
}
bool SimulationController::behindRealTime() const {
    return worker_->behindRealTime();
}

} // namespace telar::desktop
