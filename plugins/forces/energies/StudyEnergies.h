#pragma once
// The study's particle energies (seed §2, after Breen, House & Wozny 1994, "Predicting the
// drape of woven cloth using interacting particles", SIGGRAPH '94, and the Kawabata evaluation
// system): repel, stretch, bend and trellis between the particles of a grid, parameterised
// from a fabric in physical units. Forces are the exact negative gradients of the energy (plus
// an optional stiffness-proportional damping), evaluated over contiguous arrays. No Qt here
// beyond the SDK's plain structs.
#include "sdk/ForcePlugin.h"

#include <vector>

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

/// The model's elements for the cloths of one ForceInput whose model is "energies": every
/// neighbour pair, angle triplet and cell corner with its constants, from the rest geometry
/// and the fabric. Built once and evaluated at every state (the field keeps one while its
/// cloths stay the same); the evaluations run over these contiguous arrays.
class Elements {
public:
    explicit Elements(const ForceInput& in);
    /// Whether in has the same cloths, rest geometry and materials as the input built from.
    bool matches(const ForceInput& in) const;
    double energy(const Vec3* x, Terms terms = {}) const;
    void addForces(const Vec3* x, const Vec3* v, Vec3* f, Terms terms = {},
                   bool damping = true) const;

    struct Pair {
        int a, b;
        double cs;  ///< C_s, J
        double w;   ///< rest length, m
        double tau; ///< damping time, s
    };
    struct Triplet {
        int a, mid, b;
        double w;      ///< rest length of the arms, m
        double weight; ///< B_rig × the strip's width, N·m²
    };
    struct Corner {
        int p, q, r;   ///< the corner and its two arms' ends
        double rest;   ///< Φ₀, rad
        double weight; ///< G × A_cell / 4, J/rad²
    };

private:
    struct Signature {
        int first, columns, rows;
        double spacingU, spacingV;
        const Vec3* rest;
        const unsigned char* cells;
        double fabric[8];
        bool energies;
    };
    static std::vector<Signature> signatureOf(const ForceInput& in);

    std::vector<Signature> signature_;
    std::vector<Pair> pairs_;
    std::vector<Triplet> triplets_;
    std::vector<Corner> corners_;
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
