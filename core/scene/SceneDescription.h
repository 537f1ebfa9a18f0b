#pragma once
#include "physics/SolverSettings.h"
#include "plugin/SceneLook.h"
#include "plugin/ScenePlugin.h"

#include <QString>
#include <QStringList>
#include <QVariantMap>

namespace telar {

/// A force instance in a scene document.
struct ForceInstance {
    QString id;         ///< force plugin id
    QString version;    ///< plugin version that wrote it ("" if unknown)
    ParamValues values; ///< complete after validation
    bool enabled = true;
    bool operator==(const ForceInstance&) const = default;
};

/// What the user edits and saves: the scene type and its values, the force instances,
/// the simulation settings and the camera. It never holds simulation state.
struct SceneDescription {
    QString sceneId;
    QString sceneVersion;
    ParamValues values;
    QList<ForceInstance> forces;
    SimulationSettings simulation;
    bool hasCamera = false;
    CameraSpec camera;
    /// Unknown keys found when reading, kept so that saving does not lose them (JSON path → value).
    QVariantMap unknown;

    bool operator==(const SceneDescription& o) const;
};

class PluginRegistry;

/// A new description of scene `sceneId` with the plugin's defaults and default forces.
/// Returns false with *error set if the plugin (or one of its forces) is missing.
bool makeDefaultDescription(const PluginRegistry& reg, const QString& sceneId,
                            SceneDescription* out, QString* error);

/// Validates every value of d against the plugins' schemas (filling missing keys with
/// defaults); error messages name the JSON path: "forces[1].strength: ...".
bool validateDescription(const PluginRegistry& reg, SceneDescription* d, QString* error,
                         QStringList* warnings = nullptr);

// --- simulation settings (shared by the file reader, the runner and the CLI) -------------
/// "integrator", "dt", "substeps", "seed", "solverSubsteps", "solverIterations", "longRange",
/// "multilevel", "strainLimit" (the order of the scene file and the Simulation dock).
QStringList simulationKeys();
/// The value of one setting as the scene file writes it (QString, double, int, bool); an
/// invalid QVariant for an unknown key.
QVariant simulationValue(const SimulationSettings& s, const QString& key);
/// All settings, key → simulationValue().
QVariantMap simulationValues(const SimulationSettings& s);
/// The integrator ids that use a setting; empty when every integrator uses it (dt, seed...).
QStringList simulationKeyIntegrators(const QString& key);
/// Whether `key` changes anything for `integrator`.
bool simulationKeyApplies(const QString& key, const QString& integrator);
/// The knobs makeIntegrator() takes, from the settings.
physics::SolverSettings solverSettings(const SimulationSettings& s);
/// The integrator ids physics::makeIntegrator() knows.
QStringList knownIntegrators();
/// Limits of the settings: dt in (0, kMaxDt], substeps 1..kMaxSubsteps, 0 <= seed <= kMaxSeed
/// (2^53, so that a seed survives a JSON number).
inline constexpr double kMaxDt = 0.1;
inline constexpr int kMaxSubsteps = 1000;
inline constexpr double kMaxSeed = 9007199254740992.0;
/// solverSubsteps 1..kMaxSolverSubsteps, solverIterations 0..kMaxSolverIterations,
/// strainLimit 0..kMaxStrainLimit.
inline constexpr int kMaxSolverSubsteps = 1000;
inline constexpr int kMaxSolverIterations = 10000;
inline constexpr double kMaxStrainLimit = 1.0;
/// warnStrain and unhealthyStrain in [kMinHealthStrain, kMaxHealthStrain].
inline constexpr double kMinHealthStrain = 1e-6;
inline constexpr double kMaxHealthStrain = 1000.0;
/// Checks every setting; the message names "<prefix><key>" and the allowed values.
bool validateSimulation(const SimulationSettings& s, QString* error,
                        const QString& prefix = QStringLiteral("simulation."));
/// Validates and sets one setting from a JSON-like value (string, number).
bool setSimulationValue(SimulationSettings* s, const QString& key, const QVariant& v,
                        QString* error, const QString& prefix = QStringLiteral("simulation."));
/// Same from command-line text ("rk4", "0.001", "4").
bool parseSimulationValue(SimulationSettings* s, const QString& key, const QString& text,
                          QString* error, const QString& prefix = QStringLiteral("simulation."));
/// "a, b, c" of the loaded scene / force plugin ids, for "available: ..." messages.
QString availableScenes(const PluginRegistry& reg);
QString availableForces(const PluginRegistry& reg);

/// One key as a segment of the dotted JSON paths that name unknown keys
/// ("forces[1].values.foo"): '\\', '.', '[' and ']' are escaped with a backslash, so that
/// a key such as "a.b" or "x[2]" round-trips through SceneDescription::unknown.
QString jsonPathKey(const QString& key);

} // namespace telar
