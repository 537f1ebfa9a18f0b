#pragma once
#include "Fabric.h"
#include "Force.h"
#include "Types.h"

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace telar::physics {

/// The drape test of Cusick (1968), as ISO 9073-9 and BS 5058 use it: a circular specimen
/// held between two discs drapes round them; its shadow's area A_s on the plane below gives
/// the drape coefficient DC = (A_s − A_d) / (A_0 − A_d), A_d the disc's area and A_0 the
/// specimen's, 1 for a fabric that stays flat and 0 for one that hangs straight down; the
/// shadow's lobes are the folds (nodes).
///
/// Simulated: a square grid of the fabric cut to the specimen's circle (the cells whose
/// centre lies inside, so A_0 is the area the cut really has), the particles whose cells
/// make up the disc's area pinned (the clamping discs; see drapeClamp), settled under
/// gravity from flat with a damping that stops its slowest mode within the run; the shadow
/// is the union of the cloth's triangles projected on the horizontal plane, rasterised at a
/// quarter of the spacing or finer.
struct DrapeSetup {
    Fabric fabric;
    double spacing = 0.005;         ///< m
    double specimenDiameter = 0.30; ///< m (ISO 9073-9: 300 mm)
    double discDiameter = 0.18;     ///< m (180 mm)
    double gravity = 9.81;          ///< m/s²
    std::string solver = "xpbd";
    double duration = 0.0; ///< simulated s; 0: long enough for the fabric (see .cpp)
    int substeps = 0;      ///< XPBD substeps per 1/120 s step; 0: drapeSubsteps(spacing)
    /// The strip's internal-force model: empty for springs and bending elements, or the id
    /// of the force modelForce makes (Cloth::model, e.g. "energies"), which then needs an
    /// explicit solver ("rk4"); the step is bounded by explicitStepBound().
    std::string model;
    std::function<std::unique_ptr<Force>()> modelForce;
};

struct DrapeResult {
    double drapeCoefficient = 0.0; ///< DC, 0..1
    int nodes = 0;                 ///< folds: lobes of the shadow's outline
    double shadowArea = 0.0;       ///< A_s, m²
    double specimenArea = 0.0;     ///< A_0, m² (of the cut grid)
    double discArea = 0.0;         ///< A_d, m²
    double simulated = 0.0;        ///< s
    long steps = 0;                ///< physics steps taken
    bool healthy = true;
    std::string issue;           ///< why the run became unhealthy (HealthIssue::message), if it did
    std::vector<double> profile; ///< the shadow's radius every degree, m
    double spacing = 0.0;        ///< the grid's spacing, m (drapeClamp: near the setup's)
    int substeps = 0;            ///< XPBD substeps per 1/120 s step (drapeSubsteps)
};

/// Where the clamp of the drape test holds a grid of about `nominal` spacing centred on a
/// particle: the particles nearest the centre, in whole rings of equal radius (so that the
/// grid's symmetry is kept), whose cells of h² each make up the disc's area π R_d², and the
/// spacing h that makes their area equal to it: the ring whose h is nearest the nominal one
/// (within 0.6 % at 5, 7.5 and 10 mm; up to 6 % at the coarsest spacings, near 30 mm). A particle
/// then stands for the cloth within half a spacing of it, as at the platform's edge of the
/// cantilever (Cantilever.cpp), and the clamped edge lies on average on the disc's rim at
/// every spacing; the particles within the rim alone leave it 0.3, 1.1 and 0.4 mm inside at
/// 10, 7.5 and 5 mm, and the drape coefficient moves by about 3 points per mm of clamp.
struct DrapeClamp {
    double spacing = 0.0; ///< h, m
    int ring = 0;         ///< the particles with (i² + j²) ≤ ring (grid steps from the centre)
    int count = 0;        ///< how many they are
};
DrapeClamp drapeClamp(double nominalSpacing, double discDiameter);

/// XPBD substeps for a 1/120 s step of the drape test at spacing h: round(v · (1/120 s) /
/// h), at least 1, v = 9.6 m/s (10 mm × 8 substeps × 120 Hz, the setting the test was first
/// tuned at; a choice, not a measured value). One Gauss–Seidel sweep per substep moves a
/// correction about one particle, so the membrane's stiffness that XPBD reaches is of order
/// m / Δt² ∝ ρ h² / Δt² (far below a fabric's tensile stiffness, docs/fabrics.md), and the
/// disturbances it carries travel at about h / Δt: a substep proportional to the spacing
/// keeps both the same at every spacing. At a fixed 8 substeps the finest grid was the
/// softest (silk 0.579 / 0.558 / 0.554 at 10 / 7.5 / 5 mm).
int drapeSubsteps(double spacing);

/// Area of the union of the triangles (indices into x) projected on the plane y = const,
/// rasterised in square pixels of side `pixel` (m).
double shadowArea(std::span<const Vec3> x, std::span<const std::array<Index, 3>> triangles,
                  double pixel);
/// The outermost covered radius of that projection every degree (360 values), m, about
/// the vertical axis through the origin.
std::vector<double> shadowProfile(std::span<const Vec3> x,
                                  std::span<const std::array<Index, 3>> triangles, double pixel);
/// Lobes of a closed radial profile: local maxima (after a ±7° running mean) that stand
/// at least `prominence` (m) above the lower of the minima on either side.
int countNodes(std::span<const double> profile, double prominence);

/// Runs the test. Throws std::invalid_argument naming a bad fabric or setup value.
DrapeResult measureDrape(const DrapeSetup& s);

} // namespace telar::physics
