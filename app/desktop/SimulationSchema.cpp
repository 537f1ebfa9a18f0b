#include "SimulationSchema.h"

#include "physics/Integrator.h"
#include "scene/SceneDescription.h"

#include <QCoreApplication>

namespace telar::desktop {

namespace {
QString integratorLabel(const QString& id) {
    if (id == QLatin1String("euler"))
        return QCoreApplication::translate("SimulationSchema", "Explicit Euler");
    if (id == QLatin1String("symplectic"))
        return QCoreApplication::translate("SimulationSchema", "Semi-implicit Euler");
    if (id == QLatin1String("verlet"))
        return QCoreApplication::translate("SimulationSchema", "Velocity Verlet");
    if (id == QLatin1String("rk4"))
        return QCoreApplication::translate("SimulationSchema", "Runge–Kutta 4");
    if (id == QLatin1String("implicit"))
        return QCoreApplication::translate("SimulationSchema", "Implicit Euler (Baraff–Witkin)");
    if (id == QLatin1String("xpbd"))
        return QCoreApplication::translate("SimulationSchema", "XPBD (position based)");
    return id;
}

ParamSchema build() {
    auto tr = [](const char* s) { return QCoreApplication::translate("SimulationSchema", s); };
    ParamSchema s;
    QList<EnumItem> items;
    for (const char* id : physics::integratorIds())
        items.append({QString::fromLatin1(id), integratorLabel(QString::fromLatin1(id))});
    s.addEnum(QStringLiteral("integrator"), tr("Integrator"), tr("Solver"), items,
              QStringLiteral("rk4"),
              tr("How each step advances positions and velocities (seed §3.7.1)"), ApplyMode::Live);
    ParamSpec& dt = s.addDouble(
        QStringLiteral("dt"), tr("Time step"), tr("Solver"), 1.0 / 600.0, 1e-5, 0.05, tr("s"),
        tr("Simulated time per step; scene logic runs once per step"), ApplyMode::Live);
    dt.decimals = 6;
    dt.step = 1e-4;
    s.addInt(QStringLiteral("substeps"), tr("Substeps"), tr("Solver"), 1, 1, 64, {},
             tr("Physics steps per time step (h = dt / substeps)"), ApplyMode::Live);
    s.addInt(QStringLiteral("seed"), tr("Random seed"), tr("Solver"), 1, 0, 2147483647, {},
             tr("Seeds the random parts of forces (gusts); the same seed gives the same run"),
             ApplyMode::Rebuild);
    // The solver knobs (docs/solvers.md); the dock disables the ones the chosen integrator
    // does not use, and the tooltips name the integrators that do.
    s.addInt(QStringLiteral("solverSubsteps"), tr("Solver substeps"), tr("Solver"), 8, 1,
             kMaxSolverSubsteps, {},
             tr("XPBD only: substeps per physics step (Macklin et al. 2019); more substeps make "
                "the cloth stiffer and the step slower"),
             ApplyMode::Live);
    s.addInt(QStringLiteral("solverIterations"), tr("Solver iterations"), tr("Solver"), 0, 0,
             kMaxSolverIterations, {},
             tr("XPBD: constraint sweeps per substep (0 = 1); implicit Euler: the most "
                "conjugate-gradient iterations per step (0 = 200)"),
             ApplyMode::Live);
    s.addBool(QStringLiteral("longRange"), tr("Long-range attachments"), tr("Solver"), true,
              tr("XPBD only: each particle stays within reach of the pins, so a hanging cloth "
                 "does not stretch under its weight (Kim et al. 2012)"),
              ApplyMode::Live);
    s.addBool(QStringLiteral("multilevel"), tr("Coarse stretch limits"), tr("Solver"), true,
              tr("XPBD only: a cloth without pins may not stretch over long distances either, "
                 "so it does not tear where it lands on an obstacle (docs/solvers.md)"),
              ApplyMode::Live);
    ParamSpec& limit = s.addDouble(
        QStringLiteral("strainLimit"), tr("Strain limit"), tr("Solver"), 0.0, 0.0, kMaxStrainLimit,
        {},
        tr("Every integrator: after each step, structural springs are shortened to at most "
           "(1 + limit) × their rest length (Provot 1995); 0 = off"),
        ApplyMode::Live);
    limit.step = 0.01;
    ParamSpec& warn = s.addDouble(
        QStringLiteral("warnStrain"), tr("Strain warning"), tr("Health"), 0.5, kMinHealthStrain,
        kMaxHealthStrain, {},
        tr("Above this largest spring strain (0.5 = stretched to 150 %) the status bar, the run "
           "summary and the recording's info warn that the cloth is over-stretched; the "
           "simulation goes on"),
        ApplyMode::Live);
    warn.step = 0.05;
    ParamSpec& bad = s.addDouble(
        QStringLiteral("unhealthyStrain"), tr("Unhealthy strain"), tr("Health"), 9.0,
        kMinHealthStrain, kMaxHealthStrain, {},
        tr("At this largest spring strain (9 = ten times the rest length) the simulation stops "
           "as unhealthy"),
        ApplyMode::Live);
    bad.step = 0.5;
    return s;
}
} // namespace

namespace {
ParamSchema& schemaStorage() {
    static ParamSchema schema = build();
    return schema;
}
} // namespace

const ParamSchema& simulationSchema() {
    return schemaStorage();
}

void retranslateSimulationSchema() {
    schemaStorage() = build();
}

} // namespace telar::desktop
