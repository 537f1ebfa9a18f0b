#include "TestPushPlugin.h"

#include "physics/StandardForces.h"

using namespace telar;

ParamSchema TestPushPlugin::schema() const {
    ParamSchema s;
    s.addVec3(QStringLiteral("acceleration"), QStringLiteral("Acceleration"),
              QStringLiteral("Push"), physics::Vec3(0, -9.81, 0), -1e9, 1e9, QStringLiteral("m/s²"),
              {}, ApplyMode::Live);
    s.addDouble(QStringLiteral("strength"), QStringLiteral("Strength"), QStringLiteral("Push"), 1.0,
                0.0, 100.0, {}, {}, ApplyMode::Rebuild);
    return s;
}

std::unique_ptr<physics::Force> TestPushPlugin::create(const ParamValues& v, quint64) const {
    return std::make_unique<physics::ConstantForce>(paramVec3(v, QStringLiteral("acceleration")) *
                                                        paramDouble(v, QStringLiteral("strength")),
                                                    true);
}
