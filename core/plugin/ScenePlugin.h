#pragma once
#include "PluginIds.h"
#include "SceneAction.h"
#include "SceneLook.h"
#include "params/ParamSchema.h"
#include "physics/World.h"

#include <QObject>
#include <QtPlugin>

#include <memory>

namespace telar {

/// Simulation settings a scene starts with (also stored in the scene file).
struct SimulationSettings {
    QString integrator = QStringLiteral("rk4"); ///< physics::makeIntegrator id
    double dt = 1.0 / 600.0;                    ///< s, one controller/recording step
    int substeps = 1;                           ///< physics steps per dt (h = dt / substeps)
    quint64 seed = 1;                           ///< random seed for forces (gusts)
    // Solver knobs (physics::SolverSettings, World::setStrainLimit). The defaults are the
    // solvers' own defaults, so a scene file without them runs as before.
    int solverSubsteps = 8;   ///< xpbd: substeps per physics step (Macklin et al. 2019)
    int solverIterations = 0; ///< xpbd: sweeps per substep; implicit: CG cap (0 = default)
    bool longRange = true;    ///< xpbd: long-range attachments to pins (Kim et al. 2012)
    bool multilevel = true;   ///< xpbd: coarse-grid stretch limits for unpinned cloth
    double strainLimit = 0.0; ///< every integrator: Provot 1995 limit (0 = off, 0.1 = 110 %)
    // Health levels of the largest structural strain (|d| - L0) / L0. Cloth tears long before
    // the unhealthy level: above warnStrain a run is reported as over-stretched (summary,
    // JSON, status bar, `info`) but goes on; at unhealthyStrain it stops as unhealthy.
    double warnStrain = 0.5;      ///< a warning above 50 % stretch
    double unhealthyStrain = 9.0; ///< stops the run (10x the rest length)
    bool operator==(const SimulationSettings&) const = default;
};

/// A force instance as it appears in a scene: plugin id + values.
struct ForceRef {
    QString id;
    ParamValues values; ///< may be partial: missing keys take the plugin's defaults
    bool enabled = true;
};

/// Per-scene logic called by the runner between physics steps: moves pins, switches
/// wind, releases strips, steers the sphere. It should (re)apply its state in update()
/// every step, so that a rebuilt force list picks it up again. Never keep pointers to the
/// World's forces between calls: the runner replaces a force object when it is edited,
/// enabled or disabled (look them up by kind() each time; the active flag is carried over).
class SceneController {
public:
    virtual ~SceneController() = default;
    /// Before each step of length dt starting at time t.
    virtual void update(physics::World& /*w*/, double /*t*/, double /*dt*/) {}
    /// A scene action: Press → on = true once; Hold → on/off at press/release; Toggle → the new
    /// state.
    virtual void action(physics::World& /*w*/, const QString& /*id*/, bool /*on*/) {}
    /// A live scene-parameter edit; return false when it needs a rebuild instead.
    virtual bool applyLive(physics::World& /*w*/, const QString& /*key*/, const QVariant& /*v*/) {
        return false;
    }
    /// Controller state for branching from a recorded frame (plain values only).
    virtual QVariantMap saveState() const { return {}; }
    virtual void restoreState(physics::World& /*w*/, const QVariantMap& /*s*/) {}
};

/// What a scene plugin builds: the world (cloths, bodies, colliders; no forces — the
/// runner adds the scene's force instances), its look and its controller.
struct SceneInstance {
    std::unique_ptr<physics::World> world;
    SceneLook look;
    std::unique_ptr<SceneController> controller; ///< may be null
};

/// A scene type. Identity (id, version, name, description) lives in the plugin's metadata
/// JSON; id() must equal the metadata's "id".
class ScenePlugin {
public:
    virtual ~ScenePlugin() = default;
    virtual QString id() const = 0;
    virtual QString name() const = 0;
    virtual QString description() const { return {}; }
    virtual ParamSchema schema() const = 0;
    virtual QList<SceneAction> actions() const { return {}; }
    /// The forces a new scene of this type starts with (gravity, drag, wind...).
    virtual QList<ForceRef> defaultForces() const { return {}; }
    virtual SimulationSettings defaultSimulation() const { return {}; }
    /// values are validated and complete. Throws std::invalid_argument with a readable
    /// message if the combination is impossible.
    virtual SceneInstance build(const ParamValues& values) const = 0;
};

} // namespace telar

Q_DECLARE_INTERFACE(telar::ScenePlugin, TELAR_SCENE_PLUGIN_IID)
