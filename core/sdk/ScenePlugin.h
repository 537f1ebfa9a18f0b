#pragma once
// The scene plugin interface. A scene plugin includes only core/sdk headers (and the value
// types they name: params/ParamSchema.h, util/Result.h) and links only telar_sdk: it builds
// through a SceneBuilder and steers through a SceneContext, never through the physics world.
// No std:: ownership and no exception crosses the boundary: the host takes the controller
// over by pointer, and failures are messages (SceneBuilder::fail).
#include "params/ParamSchema.h"
#include "sdk/PluginIds.h"
#include "sdk/SceneAction.h"
#include "sdk/SceneBuilder.h"

#include <QObject>
#include <QVariantMap>
#include <QtPlugin>

#include <optional>

namespace telar {

/// Simulation settings a scene starts with (also stored in the scene file). The table of
/// their keys, limits and units is core's SimulationSchema.
struct SimulationSettings {
    QString integrator = QStringLiteral("rk4"); ///< "euler", "midpoint", "rk4", "implicit", "xpbd"
    double dt = 1.0 / 600.0;                    ///< s, one controller/recording step
    int substeps = 1;                           ///< physics steps per dt (h = dt / substeps)
    quint64 seed = 1;                           ///< random seed for forces (gusts)
    int solverSubsteps = 8;   ///< xpbd: substeps per physics step (Macklin et al. 2019)
    int solverIterations = 0; ///< xpbd: sweeps per substep; implicit: CG cap (0 = default)
    bool longRange = true;    ///< xpbd: long-range attachments to pins (Kim et al. 2012)
    bool multilevel = true;   ///< xpbd: coarse-grid stretch limits for unpinned cloth
    double strainLimit = 0.0; ///< every integrator: Provot 1995 limit (0 = off, 0.1 = 110 %)
    // Health levels of the largest structural strain (|d| - L0) / L0: above warnStrain a run
    // is reported as over-stretched but goes on; at unhealthyStrain it stops as unhealthy.
    double warnStrain = 0.5;      ///< a warning above 50 % stretch
    double unhealthyStrain = 9.0; ///< stops the run (10x the rest length)
    // Contact between cloth surfaces (issue 15), every integrator; off unless a scene or its
    // file turns it on. Appended after every member above, so that their offsets stay those
    // of earlier SDKs.
    bool selfCollision = false;  ///< each cloth against itself
    bool clothCollision = false; ///< cloths against each other
    bool operator==(const SimulationSettings&) const = default;
};

/// A force instance as it appears in a scene: plugin id + values.
struct ForceRef {
    QString id;
    ParamValues values; ///< may be partial: missing keys take the plugin's defaults
    bool enabled = true;
};

/// Per-scene logic called by the runner between physics steps: moves pins, switches wind,
/// releases strips, steers the sphere. It should re-apply its state in update() every step,
/// so that a rebuilt force list picks it up again. Keep handles, never pointers.
class SceneController {
public:
    virtual ~SceneController() = default;
    /// Before each step of length dt starting at time t.
    virtual void update(SceneContext& /*s*/, double /*t*/, double /*dt*/) {}
    /// A scene action: Press → on = true once; Hold → on/off at press/release; Toggle → the
    /// new state.
    virtual void action(SceneContext& /*s*/, const QString& /*id*/, bool /*on*/) {}
    /// A live scene-parameter edit; return false when it needs a rebuild instead.
    virtual bool applyLive(SceneContext& /*s*/, const QString& /*key*/, const QVariant& /*v*/) {
        return false;
    }
    /// The current state of Toggle action `id`, so that a check mark starts from what the
    /// scene does; nullopt when the controller does not know the action.
    virtual std::optional<bool> toggleState(const QString& /*id*/) const { return std::nullopt; }
    /// Controller state for branching from a recorded frame (plain values only).
    virtual QVariantMap saveState() const { return {}; }
    virtual void restoreState(SceneContext& /*s*/, const QVariantMap& /*state*/) {}
};

/// A scene type. Its identity (id, name, description, version, API version) is the plugin's
/// metadata JSON and nothing else; "name[es]" and "description[es]" there translate it.
class ScenePlugin {
public:
    virtual ~ScenePlugin() = default;
    virtual ParamSchema schema() const = 0;
    virtual QList<SceneAction> actions() const { return {}; }
    /// The forces a new scene of this type starts with (gravity, drag, wind...).
    virtual QList<ForceRef> defaultForces() const { return {}; }
    virtual SimulationSettings defaultSimulation() const { return {}; }
    /// Builds the scene for validated, complete values. Returns false after b.fail(message)
    /// when the combination is impossible. Must not throw.
    virtual bool build(const ParamValues& values, SceneBuilder& b) const = 0;
};

} // namespace telar

Q_DECLARE_INTERFACE(telar::ScenePlugin, TELAR_SCENE_PLUGIN_IID)
