#pragma once
// What the flag, five-flags and drop scenes share beyond the SDK's cloth parameters
// (sdk/ClothParams.h, which names, ranges and applies the spring keys for every scene).
// Header-only: each scene plugin compiles its own copy.
#include "sdk/ClothParams.h"

namespace telar::scenes {

/// Defaults tuned for flag fabric on a ~0.08 m grid: taut in the wind (strain < 5 %) and
/// soft in bending so that ripples run down the flag. Values found by trial (made up), not
/// measured.
inline clothparams::SpringDefaults flagSprings() {
    return {{400.0, 0.04}, {4.0, 0.002}, {150.0, 0.03}};
}

/// Switches every wind force of the scene on or off.
inline void setWindActive(SceneContext& s, bool on) {
    s.setForcesActive(QStringLiteral("wind"), on);
}

} // namespace telar::scenes
