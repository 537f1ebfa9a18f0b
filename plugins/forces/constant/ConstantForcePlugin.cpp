#include "ConstantForcePlugin.h"

namespace telar {

ParamSchema ConstantForcePlugin::schema() const {
    ParamSchema s;
    // The seed's example: new FuerzaExterna(new Vector3D(0.0f, 0.5f, 1.0f)).
    s.addVec3(QStringLiteral("force"), tr("Force"), tr("Force"), Vec3(0.0, 0.5, 1.0), -1.0e4, 1.0e4,
              QStringLiteral("N/kg"),
              tr("The force on every particle: N per kg of its mass when per unit mass, else "
                 "N per particle."),
              ApplyMode::Live);
    s.addBool(QStringLiteral("perUnitMass"), tr("Per unit mass"), tr("Force"), true,
              tr("Scale the force by each particle's mass (an acceleration field), so that the "
                 "effect does not depend on the grid resolution."),
              ApplyMode::Live);
    return s;
}

bool ConstantForcePlugin::create(const ParamValues& values, quint64 /*seed*/,
                                 ForceSink& out) const {
    ConstantSpec s;
    s.force = paramVec3(values, QStringLiteral("force"));
    s.perUnitMass = paramBool(values, QStringLiteral("perUnitMass"));
    out.constant(s);
    return true;
}

} // namespace telar
