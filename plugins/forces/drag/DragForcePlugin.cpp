#include "DragForcePlugin.h"

namespace telar {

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

bool DragForcePlugin::create(const ParamValues& values, quint64 /*seed*/, ForceSink& out) const {
    DragSpec s;
    s.coefficient = paramDouble(values, QStringLiteral("coefficient"));
    s.massProportional = paramBool(values, QStringLiteral("massProportional"));
    out.drag(s);
    return true;
}

} // namespace telar
