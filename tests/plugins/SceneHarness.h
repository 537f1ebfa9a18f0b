#pragma once
// Runs a scene plugin headless through the real PluginRegistry and Runner: the scene's
// defaults plus overrides, its default forces and simulation settings, the controller
// called before every dt, `substeps` physics steps per dt.
#include "physics/StandardForces.h"
#include "plugin/PluginRegistry.h"
#include "runner/Runner.h"

#include <QString>

#include <memory>
#include <optional>

namespace telar::test {

/// The registry over the build tree's plugin folder, scanned once.
const PluginRegistry& plugins();

class SceneRun {
public:
    /// Throws std::invalid_argument with the runner's message when the scene does not load.
    explicit SceneRun(const QString& sceneId, const ParamValues& overrides = {},
                      std::optional<SimulationSettings> sim = std::nullopt);

    Runner& runner() { return *runner_; }
    physics::World& world() { return runner_->world(); }
    const SceneLook& look() const { return runner_->look(); }
    const SimulationSettings& simulation() const { return runner_->description().simulation; }
    const physics::Cloth& cloth(int c = 0) const { return runner_->world().cloths()[c]; }

    /// One dt. Returns false once the world is unhealthy.
    bool step();
    /// Steps until time() >= t; false if the world became unhealthy.
    bool advanceTo(double t);
    double time() const { return runner_->time(); }
    const std::optional<physics::HealthIssue>& issue() const { return runner_->issue(); }
    std::uint64_t physicsSteps() const { return physicsSteps_; }
    /// Queued; the controller gets it before the next step (as from a key press).
    void action(const QString& id, bool on);

    /// The first force of the world of that kind (nullptr if none).
    template <class T> T* findForce() {
        for (auto& f : world().forces())
            if (auto* p = dynamic_cast<T*>(f.get()))
                return p;
        return nullptr;
    }

    // Measurements on cloth c: particle (i, j), mean position of column i.
    physics::Vec3 at(int c, int i, int j) const;
    physics::Vec3 columnMean(int c, int i) const;

private:
    std::unique_ptr<Runner> runner_;
    std::uint64_t physicsSteps_ = 0;
};

} // namespace telar::test

namespace telar::test {
/// Mean position of the particles of cloth c.
inline physics::Vec3 clothCentroid(const physics::World& w, int c) {
    const physics::Cloth& cl = w.cloths()[static_cast<std::size_t>(c)];
    physics::Vec3 sum = physics::Vec3::Zero();
    for (physics::Index k = 0; k < cl.count(); ++k)
        sum += w.state().x[cl.first + k];
    return sum / cl.count();
}
} // namespace telar::test
