#pragma once
// A fabric in physical units, as the SDK hands it to the host (SceneBuilder::addFabricCloth):
// SI units throughout. Qt-free.

namespace telar {

/// Warp runs along the cloth's u axis (its columns), weft along v. The host discretises
/// the values for the cloth's actual cells, so the same fabric behaves the same at any
/// resolution (docs/fabrics.md).
struct FabricDesc {
    double arealDensity = 0.15;  ///< kg/m²
    double tensileWarp = 5000.0; ///< N/m: tension per unit width per unit strain along u
    double tensileWeft = 5000.0; ///< N/m, along v
    double shearRigidity = 40.0; ///< N/m, per radian of in-plane shear
    double bendingWarp = 5e-6;   ///< N·m: moment per unit width per unit curvature along u
    double bendingWeft = 5e-6;   ///< N·m, along v
    double dampingTime = 0.001;  ///< s: stiffness-proportional damping, c = τ k
    double thickness = 0.0005;   ///< m; the cloth contact keeps the cloth >= 1 mm apart
};

} // namespace telar
