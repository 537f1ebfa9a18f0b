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
/// centre lies inside, so A_0 is the area the cut really has), the particles within the
/// disc pinned (the clamping discs), settled under gravity from flat with a damping that
/// stops its slowest mode within the run; the shadow is the union of the cloth's triangles
/// projected on the horizontal plane, rasterised at a quarter of the spacing or finer.
struct DrapeSetup {
    Fabric fabric;
    double spacing = 0.005;         ///< m
    double specimenDiameter = 0.30; ///< m (ISO 9073-9: 300 mm)
    double discDiameter = 0.18;     ///< m (180 mm)
    double gravity = 9.81;          ///< m/s²
    std::string solver = "xpbd";
    double duration = 0.0; ///< simulated s; 0: long enough for the fabric (see .cpp)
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
    std::string issue; ///< why the run became unhealthy (HealthIssue::message), if it did
    std::vector<double> profile; ///< the shadow's radius every degree, m
};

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
