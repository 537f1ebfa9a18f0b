#pragma once
#include "Types.h"

#include <string>

namespace telar::physics {

/// A woven or knitted fabric in physical units, as textile testing measures it (the
/// Kawabata evaluation system, KES-F, and FAST). Warp runs along the cloth grid's u axis
/// (its columns), weft along v. "Bending along warp" is the bending of a strip cut along
/// the warp: curvature along u, folds parallel to v.
///
/// The values mean the same at every grid resolution: the discretisation
/// (fabricSprings(), BendingSet::addCloth()) turns them into per-spring and per-edge
/// constants for the actual rest geometry, square cells or not.
struct Fabric {
    double arealDensity = 0.2; ///< kg/m² (200 g/m²)
    double tensileWarp = 2000; ///< N/m: tension per unit width per unit strain along u
    double tensileWeft = 2000; ///< N/m, along v
    double shearRigidity = 20; ///< N/m: in-plane shear force per unit width per radian
    double bendingWarp = 5e-6; ///< N·m (= N·m²/m): moment per unit width per unit curvature along u
    double bendingWeft = 5e-6;  ///< N·m, along v
    double dampingTime = 0.002; ///< s: stiffness-proportional (Rayleigh) damping, c = τ k
    double thickness = 0.0005;  ///< m

    /// Empty if every value is finite and in range; otherwise what is wrong, naming the field.
    std::string check() const;
};

/// Per-spring constants of a grid of cells hu × hv (m) that make its structural and shear
/// springs a membrane with the fabric's tensile and shear stiffness (derivation in
/// Fabric.cpp). Bending is not springs: see BendingSet.
struct FabricSprings {
    double structuralU = 0, structuralV = 0;             ///< N/m, springs along u / along v
    double shear = 0;                                    ///< N/m, each diagonal spring
    double dampingU = 0, dampingV = 0, dampingShear = 0; ///< N·s/m
};
FabricSprings fabricSprings(const Fabric& f, double hu, double hv);

/// A step the explicit integrators (RK4) take stably on a cloth of f at neighbour spacing h,
/// s: 1.5 / ω_max, ω_max from the zigzag modes of its stretch, shear and bending (edge
/// particles carry a quarter of a cell). studyEnergies: the study's stretch energy, whose
/// stiffness grows from 0 with the strain, taken at 30 % of the KES end strain (490.3 N/m
/// / E); otherwise the springs' full tensile stiffness.
double explicitStepBound(const Fabric& f, double h, bool studyEnergies);

} // namespace telar::physics
