#pragma once
// Runs a scene plugin headless the way the app does: defaults → build → the scene's
// default forces through the force plugins → controller update before every dt →
// `substeps` physics steps. Loads the real plugin files from the build tree.
#include "plugin/ForcePlugin.h"
#include "plugin/ScenePlugin.h"

#include <QString>

#include <memory>
#include <optional>

namespace telar::test {

class SceneHarness {
public:
    /// Loads the scene plugin `sceneId` and every force plugin; on failure ok() is false and
    /// error() says why.
    explicit SceneHarness(const QString& sceneId);
    ~SceneHarness();

    bool ok() const { return scene_ != nullptr; }
    const QString& error() const { return error_; }
    const ScenePlugin& scene() const { return *scene_; }

    /// Builds with the schema defaults overridden by `values`; false + error() on failure.
    bool build(const ParamValues& values = {});
    physics::World& world() { return *inst_.world; }
    const SceneLook& look() const { return inst_.look; }
    SimulationSettings& simulation() { return sim_; }

    void action(const QString& id, bool on);
    /// One dt; returns the health issue if the world became unhealthy.
    std::optional<physics::HealthIssue> step();
    /// Steps until time() >= t; stops at the first issue.
    std::optional<physics::HealthIssue> runUntil(double t);
    double time() const { return inst_.world->time(); }

private:
    struct Loaded;
    std::vector<std::unique_ptr<Loaded>> loaded_;
    const ScenePlugin* scene_ = nullptr;
    QString error_;
    SceneInstance inst_;
    SimulationSettings sim_;
};

/// Mean position of the particles of cloth c.
physics::Vec3 clothCentroid(const physics::World& w, int c);

} // namespace telar::test
