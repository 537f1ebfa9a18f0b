#pragma once
// What the textile-test scenes (cantilever, drape) share: a fabric in physical units is
// required (the `fabric` choice without "springs"), and the damping the measurements of
// core/physics (Cantilever.cpp, Drape.cpp) settle with.
#include "sdk/ClothParams.h"
#include "sdk/FabricLibrary.h"

#include "sdk/ScenePlugin.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace telar::scenes {

/// clothparams::addFabric's keys with `fabric` offering the presets and "custom" only: a
/// textile test measures a fabric, so the per-spring constants ("springs") are no choice.
inline void addRequiredFabric(ParamSchema& s, const QString& defaultFabric,
                              const QString& tooltip) {
    ParamSchema all;
    clothparams::addFabric(all, defaultFabric);
    for (ParamSpec spec : all.specs()) {
        if (spec.key == QLatin1String("fabric")) {
            spec.enumItems.removeIf(
                [](const EnumItem& e) { return e.id == QLatin1String("springs"); });
            spec.tooltip = tooltip;
        }
        s.add(spec);
    }
}

/// The angular frequency of a uniform cantilever's first bending mode (small deflection),
/// ω = 3.516 √(B / (ρ L⁴)), 1/s: B the bending rigidity (N·m), ρ the areal density (kg/m²), L
/// the free length (m). The measurements damp with a mass-proportional drag of 2ω (near
/// critical), so that a strip or a specimen settles within a few periods.
inline double cantileverOmega(double bending, double arealDensity, double length) {
    return 3.516 * std::sqrt(bending / (arealDensity * std::pow(length, 4)));
}

/// A preset's values (SI), or the default FabricDesc for an unknown id.
inline FabricDesc presetFabric(const QString& id) {
    const FabricPreset* p = FabricLibrary::builtIn().find(id);
    return p ? p->values : FabricDesc{};
}

/// The fabric with its warp and weft swapped: a strip cut along the weft.
inline FabricDesc alongWeft(FabricDesc f) {
    std::swap(f.tensileWarp, f.tensileWeft);
    std::swap(f.bendingWarp, f.bendingWeft);
    return f;
}

/// The tests' default forces: gravity and a mass-proportional drag of 2ω (near-critical for
/// the first bending mode ω, as the measurements damp), at least `minimum` 1/s.
inline QList<ForceRef> settlingForces(double omega, double minimum = 0.0) {
    ForceRef gravity{QStringLiteral("gravity"), {}, true};
    ForceRef drag{
        QStringLiteral("drag"),
        {{QStringLiteral("coefficient"), std::max(minimum, std::round(20.0 * omega) / 10.0)},
         {QStringLiteral("massProportional"), true}},
        true};
    return {gravity, drag};
}

} // namespace telar::scenes
