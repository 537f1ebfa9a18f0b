#include "SimulationSchema.h"

#include "physics/Integrator.h"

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
