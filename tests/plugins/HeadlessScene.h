#pragma once
// Runs a scene headless exactly as the app and telar-cli do: the real plugin files from
// the build tree through PluginRegistry, the scene's default description (its values,
// default forces and simulation settings) through Runner.
#include "plugin/PluginRegistry.h"
#include "runner/Runner.h"

#include <QString>

#include <memory>
#include <optional>

namespace telar::test {

/// The registry of the build tree's plugins, scanned once per test program.
const PluginRegistry& registry();

class SceneHarness {
public:
    explicit SceneHarness(const QString& sceneId);

    bool ok() const { return registry().scene(sceneId_) != nullptr; }
    const QString& error() const { return error_; }

    /// Loads the default description with `values` overriding scene values; false +
    /// error() on failure.
    bool build(const ParamValues& values = {});
    Runner& runner() { return runner_; }
    physics::World& world() { return runner_.world(); }
    const SceneLook& look() const { return runner_.look(); }
    const SceneDescription& description() const { return runner_.description(); }

    /// Queued, applied before the next step (as a key press in the app).
    void action(const QString& id, bool on);
    std::optional<physics::HealthIssue> step() { return runner_.step(); }
    std::optional<physics::HealthIssue> runUntil(double t) { return runner_.advanceTo(t); }
    double time() const { return runner_.time(); }

private:
    QString sceneId_;
    QString error_;
    Runner runner_;
};

/// Mean position of the particles of cloth c.
physics::Vec3 clothCentroid(const physics::World& w, int c);

} // namespace telar::test
