#include "SimulationController.h"

#include "SimulationWorker.h"

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace telar::desktop {

namespace {
/// The simulation thread yields to the GUI and render threads when the cores are busy
/// (software rendering, other programs): the window must keep drawing and answering
/// however costly the physics is. The simulation then runs slower than real time, which
/// the status bar reports. On Linux a thread has its own nice value; QThread's priorities
/// do nothing there for ordinary threads.
void lowerCurrentThreadPriority() {
#ifdef Q_OS_LINUX
    constexpr int kNice = 5; // about a third of the CPU share of a default thread
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kNice);
#else
    QThread::currentThread()->setPriority(QThread::LowPriority);
#endif
}
} // namespace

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
    QMetaObject::invokeMethod(
        worker_, [] { lowerCurrentThreadPriority(); }, Qt::QueuedConnection);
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

void SimulationController::grab(int cloth, int column, int row, const physics::Vec3& target) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, cloth, column, row, target] { w->grab(cloth, column, row, target); },
        Qt::QueuedConnection);
}

void SimulationController::moveGrab(const physics::Vec3& target) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, target] { w->moveGrab(target); }, Qt::QueuedConnection);
}

void SimulationController::release() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->release(); }, Qt::QueuedConnection);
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

void SimulationController::withRunnerAsync(std::function<void(Runner&)> fn, bool rebuilt,
                                           std::function<void()> done) {
    QMetaObject::invokeMethod(
        worker_,
        [this, fn = std::move(fn), rebuilt, done = std::move(done)]() mutable {
            worker_->withRunner(fn, rebuilt);
            // Queued after the worker's own signals (sceneChanged): done() sees the new scene.
            QMetaObject::invokeMethod(this, std::move(done), Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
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
