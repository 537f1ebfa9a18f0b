#include "TestWindPlugin.h"

#include "physics/StandardForces.h"

using namespace telar;

ParamSchema TestWindPlugin::schema() const {
    ParamSchema s;
    s.addVec3(QStringLiteral("velocity"), QStringLiteral("Velocity"), QStringLiteral("Wind"),
              physics::Vec3(1, 0, 0), -100.0, 100.0, QStringLiteral("m/s"), {}, ApplyMode::Live);
    s.addBool(QStringLiteral("gusts"), QStringLiteral("Gusts"), QStringLiteral("Wind"), true);
    return s;
}

std::unique_ptr<physics::Force> TestWindPlugin::create(const ParamValues& v, quint64 seed) const {
    physics::WindForce::Params p;
    p.velocity = paramVec3(v, QStringLiteral("velocity"));
    p.gusts = paramBool(v, QStringLiteral("gusts"));
    p.seed = seed;
    return std::make_unique<physics::WindForce>(p);
}
