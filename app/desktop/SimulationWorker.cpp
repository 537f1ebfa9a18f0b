#include "SimulationWorker.h"

#include "plugin/PluginRegistry.h"
#include "runner/Runner.h"

#include <QMutexLocker>
#include <QTimer>

namespace telar::desktop {

namespace {
constexpr int kTickMs = 4;                   // how often the thread looks at the clock
constexpr qint64 kTickBudgetNs = 25'000'000; // longest run of steps between two looks at the queue
constexpr qint64 kPublishNs = 8'000'000;     // at most ~120 snapshots a second
constexpr double kMaxLag = 0.1;              // s behind real time before giving up catching up
} // namespace

SimulationWorker::SimulationWorker(const PluginRegistry& registry)
    : runner_(std::make_unique<Runner>(registry)) {
    timer_ = new QTimer(this); // moves to the simulation thread with its parent
    timer_->setTimerType(Qt::PreciseTimer);
    timer_->setInterval(kTickMs);
    connect(timer_, &QTimer::timeout, this, &SimulationWorker::tick);
    wall_.start();
}

SimulationWorker::~SimulationWorker() = default;

bool SimulationWorker::load(const SceneDescription& d, QString* error) {
    if (!runner_->load(d).into(error))
        return false;
    publishScene(true);
    checkHealth();
    return true;
}

void SimulationWorker::setValue(const QString& path, const QVariant& value) {
    const Result<ParamPath> p = ParamPath::parse(path);
    const Result<EditEffect> r =
        p ? runner_->edit(*p, value) : Result<EditEffect>::failure(p.error());
    if (!r) {
        Q_EMIT errorOccurred(r.error());
        return;
    }
    // A rebuilt scene may have other cloths and bodies: the viewport takes it whole.
    if (*r == EditEffect::SceneRebuilt || !sameLook(lastLook_, runner_->look()))
        publishScene(false);
    else
        publishFrame();
    checkHealth();
}

void SimulationWorker::applyDescription(const SceneDescription& d) {
    if (const Result<EditEffect> r = runner_->apply(d); !r)
        Q_EMIT errorOccurred(r.error());
    publishScene(false);
    checkHealth();
}

void SimulationWorker::action(const QString& id, bool on) {
    if (const Status s = runner_->action(id, on); !s)
        Q_EMIT errorOccurred(s.error());
    if (!playing_) {
        // Paused: the action takes effect with the next step, like a key on a paused game.
    }
}

void SimulationWorker::grab(int cloth, int column, int row, const physics::Vec3& target) {
    if (const Status s = runner_->grab(cloth, column, row, target); !s)
        Q_EMIT errorOccurred(s.error());
}

void SimulationWorker::moveGrab(const physics::Vec3& target) {
    if (const Status s = runner_->moveGrab(target); !s)
        Q_EMIT errorOccurred(s.error());
}

void SimulationWorker::release() {
    runner_->release();
}

void SimulationWorker::setPlaying(bool playing) {
    if (playing && !runner_->healthy())
        playing = false;
    if (playing == playing_)
        return;
    playing_ = playing;
    if (playing_) {
        simAnchor_ = runner_->time();
        wallAnchorNs_ = wall_.nsecsElapsed();
        rateWindowNs_ = wallAnchorNs_;
        rateSteps_ = 0;
        timer_->start();
    } else {
        timer_->stop();
        stepsPerSecond_ = 0.0;
        behind_ = false;
        lastBehindNs_ = 0;
        publishFrame();
    }
    Q_EMIT playingChanged(playing_);
}

void SimulationWorker::stepOnce() {
    setPlaying(false);
    if (runner_->healthy()) {
        runner_->step();
        ++totalSteps_;
        if (stepHook_)
            stepHook_(*runner_);
    }
    publishFrame();
    checkHealth();
}

void SimulationWorker::reset() {
    if (const Status s = runner_->reset(); !s)
        Q_EMIT errorOccurred(s.error());
    simAnchor_ = runner_->time();
    wallAnchorNs_ = wall_.nsecsElapsed();
    publishScene(false);
    checkHealth();
}

void SimulationWorker::advanceTo(double t) {
    runner_->advanceTo(t);
    publishFrame();
    checkHealth();
}

void SimulationWorker::withRunner(const std::function<void(Runner&)>& fn, bool rebuilt) {
    fn(*runner_);
    if (rebuilt) {
        simAnchor_ = runner_->time();
        wallAnchorNs_ = wall_.nsecsElapsed();
        publishScene(false);
    } else {
        publishFrame();
    }
    checkHealth();
}

void SimulationWorker::tick() {
    if (!playing_)
        return;
    const qint64 start = wall_.nsecsElapsed();
    const double target = simAnchor_ + double(start - wallAnchorNs_) * 1e-9;
    std::uint64_t steps = 0;
    while (runner_->time() < target && runner_->healthy()) {
        runner_->step();
        ++steps;
        if (stepHook_)
            stepHook_(*runner_);
        if (wall_.nsecsElapsed() - start > kTickBudgetNs)
            break; // let queued edits and actions in
    }
    totalSteps_ += steps;
    rateSteps_ += steps;
    const qint64 now = wall_.nsecsElapsed();
    if (target - runner_->time() > kMaxLag) { // slower than real time: stop owing time
        simAnchor_ = runner_->time();
        wallAnchorNs_ = now;
        lastBehindNs_ = now;
    }
    behind_ = lastBehindNs_ > 0 && now - lastBehindNs_ < 1'000'000'000;
    if (now - rateWindowNs_ >= 500'000'000) {
        stepsPerSecond_ = double(rateSteps_) * 1e9 / double(now - rateWindowNs_);
        rateSteps_ = 0;
        rateWindowNs_ = now;
    }
    if (steps > 0 && now - lastPublishNs_ >= kPublishNs)
        publishFrame();
    checkHealth();
}

void SimulationWorker::publishFrame() {
    auto frame = std::make_shared<FrameSnapshot>(runner_->snapshot());
    frame->stepsPerSecond = stepsPerSecond_.load();
    lastPublishNs_ = wall_.nsecsElapsed();
    QMutexLocker lock(&frameMutex_);
    latest_ = std::move(frame);
}

void SimulationWorker::publishScene(bool fresh) {
    auto info = SceneInfo::fromRunner(*runner_);
    info->generation = ++generation_;
    lastLook_ = info->look;
    publishFrame();
    Q_EMIT sceneChanged(info, fresh);
}

void SimulationWorker::checkHealth() {
    const bool healthy = runner_->healthy();
    if (healthy == wasHealthy_)
        return;
    wasHealthy_ = healthy;
    if (!healthy) {
        setPlaying(false);
        publishFrame();
    }
    Q_EMIT healthChanged(healthy,
                         healthy ? QString() : QString::fromStdString(runner_->issue()->message()));
}

FramePtr SimulationWorker::latestFrame() const {
    QMutexLocker lock(&frameMutex_);
    return latest_;
}

} // namespace telar::desktop
