#include "TestWindPlugin.h"

using namespace telar;

ParamSchema TestWindPlugin::schema() const {
    ParamSchema s;
    s.addVec3(QStringLiteral("velocity"), QStringLiteral("Velocity"), QStringLiteral("Wind"),
              Vec3(1, 0, 0), -100.0, 100.0, QStringLiteral("m/s"), {}, ApplyMode::Live);
    s.addBool(QStringLiteral("gusts"), QStringLiteral("Gusts"), QStringLiteral("Wind"), true);
    return s;
}

bool TestWindPlugin::create(const ParamValues& v, quint64 seed, ForceSink& out) const {
    WindSpec p;
    p.velocity = paramVec3(v, QStringLiteral("velocity"));
    p.gusts = paramBool(v, QStringLiteral("gusts"));
    p.seed = seed;
    out.wind(p);
    return true;
}
