#include "GravityForcePlugin.h"

namespace telar {

ParamSchema GravityForcePlugin::schema() const {
    ParamSchema s;
    s.addVec3(QStringLiteral("acceleration"), tr("Acceleration"), tr("Gravity"), Vec3(0, -9.81, 0),
              -100.0, 100.0, QStringLiteral("m/s²"),
              tr("Gravitational acceleration; y is up (Earth: 0, -9.81, 0)."), ApplyMode::Live)
        .decimals = 3;
    return s;
}

bool GravityForcePlugin::create(const ParamValues& values, quint64 /*seed*/, ForceSink& out) const {
    GravitySpec s;
    s.acceleration = paramVec3(values, QStringLiteral("acceleration"));
    out.gravity(s);
    return true;
}

} // namespace telar
