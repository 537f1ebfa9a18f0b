#pragma once
// The study's particle energies (seed §2, after Breen, House & Wozny 1994, "Predicting the
// drape of woven cloth using interacting particles", SIGGRAPH '94, and the Kawabata evaluation
// system): repel, stretch, bend and trellis between the particles of a grid, parameterised
// from a fabric in physical units. Forces are the exact negative gradients of the energy (plus
// an optional stiffness-proportional damping), evaluated over contiguous arrays. No Qt here
// beyond the SDK's plain structs.
#include "sdk/ForcePlugin.h"

namespace telar::energies {

/// KES-F's tensile test stops at 500 gf/cm = 490.3 N/m (Kawabata 1980); its strain there
/// is EMT, from which the presets' tensile stiffness E = 490.3 N/m / EMT was read.
inline constexpr double kKesMaxLoad = 490.3; // N/m

/// The curvature of the circle through a particle and its two neighbours w apart that meet
/// at the angle theta (π: straight), 1/m: the study's K(Θ) with the sign of its first
/// branch corrected (see StudyEnergies.cpp).
double curvature(double theta, double w);
/// dK/dΘ of curvature(), 1/(m·rad).
double curvatureSlope(double theta, double w);

/// Which terms to evaluate (all by default); for the tests.
struct Terms {
    bool stretch = true; ///< U_stretch and U_repel on the structural neighbours
    bool bend = true;    ///< U_bend along rows and columns
    bool trellis = true; ///< U_trellis at the cells' corners
};

/// The energy of the cloths of in.materials whose model is "energies", J.
double energy(const ForceInput& in, Terms terms = {});
/// f[i] += −∂U/∂x_i for those cloths, plus, when damping is on, each structural neighbour
/// pair's stiffness-proportional damping −τ k_t (v_ab · n) n (τ the fabric's damping time,
/// k_t the stretch energy's tangent stiffness at the current length).
void addForces(const ForceInput& in, Vec3* f, Terms terms = {}, bool damping = true);
/// A bound on the largest angular frequency of the model's linearised stiffness for cloth c
/// at strains up to `strain`, 1/s: explicit integrators need h ≲ 2.8 / ω (RK4).
double highestFrequency(const ForceInput& in, int cloth, double strain);

} // namespace telar::energies
