#include "WindForcePlugin.h"

namespace telar {

ParamSchema WindForcePlugin::schema() const {
    // Defaults from WindSpec (the physics core takes the same struct), tuned for a 1.5 m flag.
    const WindSpec d;
    ParamSchema s;
    const QString wind = tr("Wind");
    const QString air = tr("Air");
    const QString gusts = tr("Gusts");
    s.addVec3(QStringLiteral("velocity"), tr("Velocity"), wind, d.velocity, -100.0, 100.0,
              QStringLiteral("m/s"),
              tr("Full wind velocity once ramped up (6 m/s is a moderate breeze)."),
              ApplyMode::Live);
    s.addDouble(QStringLiteral("rampTime"), tr("Ramp-up time"), wind, d.rampTime, 0.0, 60.0,
                QStringLiteral("s"),
                tr("Time for the wind to grow smoothly from calm to full speed (seed §5.1: "
                   "\"un viento gradual\"); 0 = at once."),
                ApplyMode::Live)
        .step = 0.5;
    s.addDouble(QStringLiteral("turbulence"), tr("Turbulence"), wind, d.turbulence, 0.0, 1.0, {},
                tr("Relative amplitude of the slow, smooth wobble of wind speed and direction."),
                ApplyMode::Live)
        .step = 0.05;
    s.addDouble(QStringLiteral("normalCoeff"), tr("Pressure coefficient"), air, d.normalCoeff, 0.0,
                100.0, QStringLiteral("kg/m³"),
                tr("c_n in f = A c_n |w·n| (w·n) n: about ½ ρ_air C_d (0.6 for air)."),
                ApplyMode::Live)
        .step = 0.05;
    s.addDouble(QStringLiteral("tangentCoeff"), tr("Skin friction coefficient"), air,
                d.tangentCoeff, 0.0, 100.0, QStringLiteral("kg/m³"),
                tr("c_t of the friction of the wind sliding along the cloth: pulls a flag "
                   "taut downwind."),
                ApplyMode::Live)
        .step = 0.005;
    s.addBool(QStringLiteral("gusts"), tr("Gusts"), gusts, d.gusts,
              tr("Random lulls now and then, different for every cloth (seed §5.1, §5.1.2: "
                 "\"viento racheado\")."),
              ApplyMode::Live);
    s.addDouble(QStringLiteral("gustMeanInterval"), tr("Mean interval"), gusts, d.gustMeanInterval,
                0.1, 120.0, QStringLiteral("s"), tr("Average time between two lulls."),
                ApplyMode::Live)
        .step = 0.5;
    s.addDouble(QStringLiteral("gustDuration"), tr("Lull duration"), gusts, d.gustDuration, 0.05,
                30.0, QStringLiteral("s"), tr("Average length of a lull."), ApplyMode::Live)
        .step = 0.1;
    s.addDouble(QStringLiteral("gustFloor"), tr("Lull strength"), gusts, d.gustFloor, 0.0, 1.0, {},
                tr("Fraction of the wind left at the bottom of a lull (0 = calm)."),
                ApplyMode::Live)
        .step = 0.05;
    return s;
}

bool WindForcePlugin::create(const ParamValues& values, quint64 seed, ForceSink& out) const {
    WindSpec p;
    p.velocity = paramVec3(values, QStringLiteral("velocity"));
    p.normalCoeff = paramDouble(values, QStringLiteral("normalCoeff"));
    p.tangentCoeff = paramDouble(values, QStringLiteral("tangentCoeff"));
    p.rampTime = paramDouble(values, QStringLiteral("rampTime"));
    p.gusts = paramBool(values, QStringLiteral("gusts"));
    p.gustMeanInterval = paramDouble(values, QStringLiteral("gustMeanInterval"));
    p.gustDuration = paramDouble(values, QStringLiteral("gustDuration"));
    p.gustFloor = paramDouble(values, QStringLiteral("gustFloor"));
    p.turbulence = paramDouble(values, QStringLiteral("turbulence"));
    p.seed = seed;
    out.wind(p);
    return true;
}

} // namespace telar
