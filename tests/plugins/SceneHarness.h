#pragma once
// Runs a scene plugin headless the way the runner does: defaults + overrides validated by
// the schema, the scene's default forces created through the force plugins, the
// controller called before every dt, `substeps` physics steps per dt.
#include "physics/StandardForces.h"
#include "plugin/ForcePlugin.h"
#include "plugin/ScenePlugin.h"

#include <QString>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class QPluginLoader;

namespace telar::test {

/// Every plugin in the build tree's plugin folder, loaded with QPluginLoader.
class PluginSet {
public:
    static const PluginSet& instance();
    const ScenePlugin* scene(const QString& id) const;
    const ForcePlugin* force(const QString& id) const;
    QStringList failures() const { return failures_; }

private:
    PluginSet();
    std::map<QString, const ScenePlugin*> scenes_;
    std::map<QString, const ForcePlugin*> forces_;
    std::vector<std::unique_ptr<QPluginLoader>> loaders_;
    QStringList failures_;
};

class SceneRun {
public:
    /// Throws std::runtime_error (with the message) when anything does not validate.
    explicit SceneRun(const QString& sceneId, const ParamValues& overrides = {},
                      std::optional<SimulationSettings> sim = std::nullopt);

    physics::World& world() { return *inst_.world; }
    const SceneLook& look() const { return inst_.look; }
    SceneController* controller() { return inst_.controller.get(); }
    const SimulationSettings& simulation() const { return sim_; }
    const ParamValues& values() const { return values_; }
    const physics::Cloth& cloth(int c = 0) const { return inst_.world->cloths()[c]; }

    /// One dt. Returns false (and keeps the issue) once the world is unhealthy.
    bool step();
    /// Steps until time() >= t; false if the world became unhealthy.
    bool advanceTo(double t);
    double time() const { return inst_.world->time(); }
    const std::optional<physics::HealthIssue>& issue() const { return issue_; }
    std::uint64_t physicsSteps() const { return physicsSteps_; }
    void action(const QString& id, bool on);

    /// The first force of the world of that kind (nullptr if none).
    template <class T> T* findForce() {
        for (auto& f : inst_.world->forces())
            if (auto* p = dynamic_cast<T*>(f.get()))
                return p;
        return nullptr;
    }

    // Measurements on cloth c: particle (i, j), mean position of column i.
    physics::Vec3 at(int c, int i, int j) const;
    physics::Vec3 columnMean(int c, int i) const;

private:
    SceneInstance inst_;
    SimulationSettings sim_;
    ParamValues values_;
    std::optional<physics::HealthIssue> issue_;
    std::uint64_t physicsSteps_ = 0;
};

} // namespace telar::test
