#pragma once
#include "SceneInfo.h"

#include "scene/SceneDescription.h"

#include <QElapsedTimer>
#include <QMutex>
#include <QObject>

#include <atomic>
#include <functional>
#include <memory>

class QTimer;

namespace telar {
class PluginRegistry;
class Runner;
} // namespace telar

namespace telar::desktop {

/// Lives on the simulation thread and owns the Runner. Everything it is asked to do
/// arrives as a queued call and is applied between two steps; the only thing it shares
/// with the GUI thread is the newest finished FrameSnapshot (behind a mutex) and a few
/// atomic figures.
///
/// Pacing: while playing it steps until simulated time catches up with wall-clock time
/// since Play. When a step costs more than real time allows it does not try to catch
/// up (which would spiral): it re-anchors, so the simulation runs slower than real time
/// and the display simply shows fewer, newer frames.
class SimulationWorker : public QObject {
    Q_OBJECT
public:
    explicit SimulationWorker(const PluginRegistry& registry);
    ~SimulationWorker() override;

    // --- called on the simulation thread (queued from SimulationController) ---------
    bool load(const SceneDescription& d, QString* error);
    void setValue(const QString& path, const QVariant& value);
    void applyDescription(const SceneDescription& d);
    void action(const QString& id, bool on);
    /// Drags (Runner::grab, moveGrab, release): take effect with the next step.
    void grab(int cloth, int column, int row, const physics::Vec3& target);
    void moveGrab(const physics::Vec3& target);
    void release();
    void setPlaying(bool playing);
    void stepOnce();
    void reset();
    /// Deterministic: steps to exactly t (no pacing), then publishes.
    void advanceTo(double t);
    // --- timeline (recording, branching) -----------------------------------------------
    /// Runs fn on the runner between two steps; republishes the scene when `rebuilt`.
    void withRunner(const std::function<void(Runner&)>& fn, bool rebuilt);
    /// Called after every step taken while playing or stepping (empty: none).
    void setStepHook(std::function<void(const Runner&)> hook) { stepHook_ = std::move(hook); }

    // --- thread-safe ------------------------------------------------------------------
    FramePtr latestFrame() const;
    double stepsPerSecond() const { return stepsPerSecond_.load(); }
    std::uint64_t totalSteps() const { return totalSteps_.load(); }
    /// True while playing slower than real time (the simulation is the bottleneck).
    bool behindRealTime() const { return behind_.load(); }

Q_SIGNALS:
    /// A new topology or look; fresh = a newly loaded scene (the camera may reset).
    void sceneChanged(telar::desktop::SceneInfoPtr info, bool fresh);
    void playingChanged(bool playing);
    /// healthy = false: the simulation stopped; message says when and where.
    void healthChanged(bool healthy, const QString& message);
    void errorOccurred(const QString& message);

private:
    void tick();
    void publishFrame();
    void publishScene(bool fresh);
    void checkHealth();

    std::unique_ptr<Runner> runner_;
    QTimer* timer_ = nullptr;
    bool playing_ = false;
    bool wasHealthy_ = true;
    SceneLook lastLook_;
    std::uint64_t generation_ = 0;
    std::function<void(const Runner&)> stepHook_;

    QElapsedTimer wall_;
    double simAnchor_ = 0.0;  ///< simulated time at the pacing anchor, s
    qint64 wallAnchorNs_ = 0; ///< wall time at the pacing anchor, ns
    qint64 lastPublishNs_ = 0;
    qint64 rateWindowNs_ = 0;
    std::uint64_t rateSteps_ = 0;

    mutable QMutex frameMutex_;
    FramePtr latest_;
    std::atomic<double> stepsPerSecond_{0.0};
    std::atomic<std::uint64_t> totalSteps_{0};
    std::atomic<bool> behind_{false};
    qint64 lastBehindNs_ = 0;
};

} // namespace telar::desktop
