#include "AttractorForcePlugin.h"

namespace telar {

ParamSchema AttractorForcePlugin::schema() const {
    ParamSchema s;
    const QString g = tr("Attractor");
    s.addVec3(QStringLiteral("center"), tr("Centre"), g, Vec3(0, 1, 0), -1000.0, 1000.0,
              QStringLiteral("m"), tr("The point that attracts the particles."), ApplyMode::Live);
    s.addDouble(QStringLiteral("strength"), tr("Strength"), g, 2.0, -1000.0, 1000.0,
                QStringLiteral("N/kg"),
                tr("Pull per kg of particle mass at 1 m from the centre; negative repels."),
                ApplyMode::Live)
        .step = 0.1;
    s.addDouble(QStringLiteral("falloff"), tr("Falloff exponent"), g, 2.0, 0.0, 4.0, {},
                tr("How the pull weakens with distance r: 1/r^n (2 = inverse square, 0 = the "
                   "same pull everywhere)."),
                ApplyMode::Live)
        .step = 0.5;
    s.addDouble(
         QStringLiteral("softening"), tr("Softening"), g, 0.05, 0.0, 10.0, QStringLiteral("m"),
         tr("ε in 1/(r² + ε²)^(n/2): keeps the pull finite near the centre."), ApplyMode::Live)
        .step = 0.01;
    s.addDouble(QStringLiteral("maxRadius"), tr("Maximum radius"), g, 100.0, 0.0, 1.0e6,
                QStringLiteral("m"), tr("Particles farther than this feel no pull."),
                ApplyMode::Live)
        .step = 0.1;
    return s;
}

bool AttractorForcePlugin::create(const ParamValues& values, quint64 /*seed*/,
                                  ForceSink& out) const {
    AttractorSpec p;
    p.center = paramVec3(values, QStringLiteral("center"));
    p.strength = paramDouble(values, QStringLiteral("strength"));
    p.falloff = paramDouble(values, QStringLiteral("falloff"));
    p.softening = paramDouble(values, QStringLiteral("softening"));
    p.maxRadius = paramDouble(values, QStringLiteral("maxRadius"));
    out.attractor(p);
    return true;
}

} // namespace telar
