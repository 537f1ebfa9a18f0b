#include "DragForcePlugin.h"

#include "physics/StandardForces.h"

namespace telar {

QString DragForcePlugin::name() const {
    return tr("Air drag");
}

QString DragForcePlugin::description() const {
    return tr("Linear drag against the motion of every particle, the seed's rozamiento (§3.4).");
}

ParamSchema DragForcePlugin::schema() const {
    ParamSchema s;
    // Mass-proportional by default: dv/dt = -c v is the same for every grid resolution,
    // while a per-particle c (the seed's Malla(g, 0.02)) grows with the particle count.
    auto& c = s.addDouble(QStringLiteral("coefficient"), tr("Coefficient"), tr("Drag"), 0.02, 0.0,
                          1000.0, QStringLiteral("1/s"),
                          tr("How strongly the medium brakes the cloth: 1/s when mass "
                             "proportional (dv/dt = -c v), else N·s/m per particle (f = -c v). "
                             "Near 0: no friction; large: the cloth seems to move in a "
                             "viscous liquid (seed §3.4)."),
                          ApplyMode::Live);
    c.step = 0.01;
    c.decimals = 4;
    s.addBool(QStringLiteral("massProportional"), tr("Proportional to mass"), tr("Drag"), true,
              tr("Scale the drag by each particle's mass, so that the braking does not depend "
                 "on the grid resolution."),
              ApplyMode::Live);
    return s;
}

std::unique_ptr<physics::Force> DragForcePlugin::create(const ParamValues& values,
                                                        quint64 /*seed*/) const {
    return std::make_unique<physics::DragForce>(
        paramDouble(values, QStringLiteral("coefficient")),
        paramBool(values, QStringLiteral("massProportional")));
}

} // namespace telar
