#include "GravityForcePlugin.h"

#include "physics/StandardForces.h"

namespace telar {

QString GravityForcePlugin::name() const {
    return tr("Gravity");
}

QString GravityForcePlugin::description() const {
    return tr("Uniform gravitational acceleration, f = m g (seed §2.5).");
}

ParamSchema GravityForcePlugin::schema() const {
    ParamSchema s;
    s.addVec3(QStringLiteral("acceleration"), tr("Acceleration"), tr("Gravity"),
              physics::Vec3(0, -9.81, 0), -100.0, 100.0, QStringLiteral("m/s²"),
              tr("Gravitational acceleration; y is up (Earth: 0, -9.81, 0)."), ApplyMode::Live)
        .decimals = 3;
    return s;
}

std::unique_ptr<physics::Force> GravityForcePlugin::create(const ParamValues& values,
                                                           quint64 /*seed*/) const {
    return std::make_unique<physics::GravityForce>(
        paramVec3(values, QStringLiteral("acceleration")));
}

} // namespace telar
