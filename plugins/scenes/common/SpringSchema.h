#pragma once
// Parameters shared by the cloth scenes: the three spring families of the seed (§3.2,
// §3.7.2) and the cloth mass. Header-only: each scene plugin compiles its own copy.
#include "params/ParamSchema.h"
#include "physics/SpringSet.h"
#include "physics/World.h"

#include <QCoreApplication>

namespace telar::scenes {

/// Defaults tuned for flag fabric on a ~0.08 m grid: taut in the wind (strain < 5 %) and
/// soft in bending so that ripples run down the flag.
struct SpringDefaults {
    physics::SpringParams structural{400.0, 0.04};
    physics::SpringParams bend{4.0, 0.002};
    physics::SpringParams shear{150.0, 0.03};
};

inline QString springKey(physics::SpringKind k, bool damping) {
    static const char* const names[] = {"structural", "bend", "shear"};
    return QString::fromLatin1(names[static_cast<int>(k)]) +
           (damping ? QStringLiteral("Damping") : QStringLiteral("Stiffness"));
}

/// Adds "<kind>Stiffness" and "<kind>Damping" for the three kinds, all Live.
inline void addSpringParams(ParamSchema& s, const SpringDefaults& d) {
    auto tr = [](const char* text) { return QCoreApplication::translate("telar::scenes", text); };
    const QString group = tr("Springs");
    struct Row {
        physics::SpringKind kind;
        const physics::SpringParams* p;
        const char* label;
        const char* what;
    };
    const Row rows[] = {
        {physics::SpringKind::Structural, &d.structural,
         QT_TRANSLATE_NOOP("telar::scenes", "Structural"),
         QT_TRANSLATE_NOOP(
             "telar::scenes",
             "Springs to the four neighbours: resist stretching and compression (seed "
             "§2.1, §2.2, §3.2.1).")},
        {physics::SpringKind::Bend, &d.bend, QT_TRANSLATE_NOOP("telar::scenes", "Bend"),
         QT_TRANSLATE_NOOP("telar::scenes",
                           "Springs two particles apart: resist folding; stiffer = stiffer fabric "
                           "(seed §2.3, §3.2.2).")},
        {physics::SpringKind::Shear, &d.shear, QT_TRANSLATE_NOOP("telar::scenes", "Shear"),
         QT_TRANSLATE_NOOP(
             "telar::scenes",
             "Diagonal springs: resist trellising, the cells turning into rhombi (seed "
             "§2.4, §3.2.3).")},
    };
    for (const Row& r : rows) {
        const QString label = tr(r.label);
        auto& k = s.addDouble(springKey(r.kind, false), label + tr(" stiffness"), group,
                              r.p->stiffness, 0.0, 1.0e6, QStringLiteral("N/m"),
                              tr(r.what) + QLatin1Char(' ') +
                                  tr("Per spring: a finer grid needs stiffer springs for the "
                                     "same fabric, and a smaller time step."),
                              ApplyMode::Live);
        k.step = 10.0;
        k.decimals = 1;
        auto& c =
            s.addDouble(springKey(r.kind, true), label + tr(" damping"), group, r.p->damping, 0.0,
                        1.0e3, QStringLiteral("N·s/m"),
                        tr("Damping along the spring axis: takes out vibration."), ApplyMode::Live);
        c.step = 0.005;
        c.decimals = 4;
    }
}

inline physics::SpringParams springParams(const ParamValues& v, physics::SpringKind k) {
    return {paramDouble(v, springKey(k, false)), paramDouble(v, springKey(k, true))};
}

/// The spring kind a key belongs to, or false when it is not a spring key.
inline bool springKindOfKey(const QString& key, physics::SpringKind* out) {
    for (physics::SpringKind k :
         {physics::SpringKind::Structural, physics::SpringKind::Bend, physics::SpringKind::Shear})
        if (key == springKey(k, false) || key == springKey(k, true)) {
            *out = k;
            return true;
        }
    return false;
}

/// Spreads `mass` kg evenly over the free particles' masses of cloth c (pins stay pinned).
inline void setClothMass(physics::World& w, int c, double mass) {
    const physics::Cloth& cl = w.cloths()[static_cast<std::size_t>(c)];
    const double invM = static_cast<double>(cl.count()) / mass;
    auto& s = w.state();
    for (physics::Index k = 0; k < cl.count(); ++k)
        if (s.invMass[cl.first + k] != 0.0)
            s.invMass[cl.first + k] = invM;
}

/// Switches every wind force of the world on or off.
inline void setWindActive(physics::World& w, bool on) {
    for (const auto& f : w.forces())
        if (f->kind() == "wind")
            f->setActive(on);
}

} // namespace telar::scenes
