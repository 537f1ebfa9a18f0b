#pragma once
// The simulation settings of a scene (SimulationSettings) described once: their keys and order,
// limits, what an edit needs and which integrators use them. The scene file, the runner,
// `telar-cli` (--set, schema, help) and the Simulation dock all read this description.
#include "params/ParamSchema.h"
#include "physics/SolverSettings.h"
#include "sdk/ScenePlugin.h"
#include "util/Result.h"

#include <QString>
#include <QStringList>
#include <QVariantMap>

namespace telar {

/// "integrator", "dt", "substeps", "seed", "solverSubsteps", "solverIterations", "longRange",
/// "multilevel", "strainLimit", "selfCollision", "clothCollision", "warnStrain",
/// "unhealthyStrain" (the order of the scene file and the Simulation dock).
QStringList simulationKeys();
/// The settings as a ParamSchema (labels and tooltips in the current language; the limits,
/// defaults and apply modes are those the scene file and the runner check). Built at each
/// call: keep a copy (and make it again after a language switch).
ParamSchema makeSimulationSchema();
/// What an edit of setting `key` needs (Live, Forces, Solver); Rebuild for an unknown key.
ApplyMode simulationApplyMode(const QString& key);
/// The value of one setting as the scene file writes it (QString, double, int, bool,
/// qulonglong for the seed); an invalid QVariant for an unknown key.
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

/// Limits of the settings: dt in [kMinDt, kMaxDt], substeps 1..kMaxSubsteps,
/// 0 <= seed <= kMaxSeed (2^53, so that a seed survives a JSON number).
inline constexpr double kMinDt = 1e-6;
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
Status validateSimulation(const SimulationSettings& s,
                          const QString& prefix = QStringLiteral("simulation."));
/// Validates and sets one setting from a JSON-like value (string, number, bool).
Status setSimulationValue(SimulationSettings* s, const QString& key, const QVariant& v,
                          const QString& prefix = QStringLiteral("simulation."));
/// Same from command-line text ("rk4", "0.001", "4", "on").
Status parseSimulationValue(SimulationSettings* s, const QString& key, const QString& text,
                            const QString& prefix = QStringLiteral("simulation."));

} // namespace telar
