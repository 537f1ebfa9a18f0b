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
#include <vector>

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

/// Where the drape test's clamp holds a square grid of about `nominal` spacing centred on a
/// particle (m): the particles with i² + j² ≤ ring (grid steps from the centre), whose cells
/// of h² make up the disc's area, at the spacing h that makes it exact. The same rule as
/// core/physics/Drape's drapeClamp, which documents why (TextileScenes.* checks that the
/// scene and the measurement agree).
struct DrapeClamp {
    double spacing = 0.0; ///< m
    int ring = 0;
};
inline DrapeClamp drapeClamp(double nominal, double discDiameter) {
    const double rd = 0.5 * discDiameter;
    DrapeClamp best;
    if (!(nominal > 0.0) || !(rd > 0.0))
        return best;
    const int m = static_cast<int>(std::ceil(rd / nominal)) + 3;
    std::vector<int> r2;
    for (int j = -m; j <= m; ++j)
        for (int i = -m; i <= m; ++i)
            r2.push_back(i * i + j * j);
    std::sort(r2.begin(), r2.end());
    double bestMiss = -1.0;
    for (std::size_t k = 0; k < r2.size() && r2[k] <= m * m; ++k) {
        if (k + 1 < r2.size() && r2[k + 1] == r2[k])
            continue;
        const double h = std::sqrt(3.14159265358979323846 * rd * rd / static_cast<double>(k + 1));
        if (bestMiss < 0.0 || std::abs(h - nominal) < bestMiss) {
            bestMiss = std::abs(h - nominal);
            best = {h, r2[k]};
        }
    }
    return best;
}

} // namespace telar::scenes
