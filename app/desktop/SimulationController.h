#pragma once
#include "SceneInfo.h"

#include "scene/SceneDescription.h"

#include <QObject>
#include <QThread>

#include <functional>

namespace telar {
class PluginRegistry;
class Runner;
} // namespace telar

namespace telar::desktop {

class SimulationWorker;

/// The GUI thread's handle on the simulation thread. Every request is posted to the
/// worker's queue (applied between steps); the GUI reads only latestFrame().
class SimulationController : public QObject {
    Q_OBJECT
public:
    explicit SimulationController(const PluginRegistry& registry, QObject* parent = nullptr);
    ~SimulationController() override;

    /// Builds the scene on the simulation thread and waits for the result (a build takes
    /// milliseconds; failing loudly here beats a half-loaded window).
    bool load(const SceneDescription& d, QString* error);
    void setValue(const QString& path, const QVariant& value);
    void applyDescription(const SceneDescription& d);
    void action(const QString& id, bool on);
    /// Drags: the particle follows the target from the next step on (scene/Authoring.h).
    void grab(int cloth, int column, int row, const physics::Vec3& target);
    void moveGrab(const physics::Vec3& target);
    void release();
    void setPlaying(bool playing);
    void step();
    void reset();
    /// Blocks until the simulation has stepped to simulated time t (paused first).
    void advanceToBlocking(double t);
    // --- timeline (recording, branching) -----------------------------------------------
    /// Runs fn(runner) on the simulation thread between two steps and waits for it.
    /// `rebuilt`: the scene was replaced (the viewport gets a new SceneInfo).
    void withRunner(const std::function<void(Runner&)>& fn, bool rebuilt = false);
    /// The same without waiting: fn runs on the simulation thread, then done() on this
    /// (the GUI) thread. For long work (branching re-simulates a recording) during which
    /// the window must keep answering and show progress.
    void withRunnerAsync(std::function<void(Runner&)> fn, bool rebuilt, std::function<void()> done);
    /// Runs on the simulation thread after every step (recording); empty clears it.
    void setStepHook(std::function<void(const Runner&)> hook);

    bool isPlaying() const { return playing_; }
    bool isHealthy() const { return healthy_; }
    QString healthMessage() const { return healthMessage_; }
    FramePtr latestFrame() const;
    double stepsPerSecond() const;
    std::uint64_t totalSteps() const;
    bool behindRealTime() const;
    SceneInfoPtr scene() const { return scene_; }

Q_SIGNALS:
    void sceneChanged(telar::desktop::SceneInfoPtr info, bool fresh);
    void playingChanged(bool playing);
    void healthChanged(bool healthy, const QString& message);
    void errorOccurred(const QString& message);

private:
    QThread thread_;
    SimulationWorker* worker_ = nullptr;
    bool playing_ = false;
    bool healthy_ = true;
    QString healthMessage_;
    SceneInfoPtr scene_;
};

} // namespace telar::desktop
