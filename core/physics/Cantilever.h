#pragma once
#include "Fabric.h"
#include "Force.h"

#include <functional>
#include <memory>
#include <string>

namespace telar::physics {

/// The cantilever bending test of Peirce (1930), as ASTM D1388 and ISO 9073-7 use it: a strip
/// pushed over the edge of a platform until its tip, seen from the edge, lies 41.5° below it.
/// The overhang l then gives the bending length c = l / 2 and the flexural rigidity
/// G = w c³ (w the fabric's weight per area, N/m²); for an ideal fabric G is its bending
/// rigidity B, so c = (B / w)^(1/3).
///
/// Simulated: the strip's part on the platform is held flat (its last two particles before
/// the edge are pinned, the edge midway between them, where the discrete slope is held 0),
/// the overhang settles under gravity with a damping that stops it within the run, and the
/// overhang is searched (bisection on the tip's angle) to within `tolerance`.
struct CantileverSetup {
    Fabric fabric;
    double spacing = 0.005;    ///< m, nominal particle spacing (adjusted slightly so that
                               ///< the overhang is a whole number of cells and a half)
    double stripWidth = 0.025; ///< m (ASTM D1388: 25 mm)
    bool alongWeft = false;    ///< false: the strip is cut along the warp (B_warp)
    double angleDegrees = 41.5;
    double gravity = 9.81;       ///< m/s²
    std::string solver = "xpbd"; ///< any makeIntegrator() id that handles stiff cloth
    double tolerance = 1e-4;     ///< m, on the overhang
    /// The strip's internal-force model: empty for springs and bending elements, or the id
    /// of the force modelForce makes (Cloth::model, e.g. "energies"), which then needs an
    /// explicit solver ("rk4"); the step is bounded by explicitStepBound().
    std::string model;
    std::function<std::unique_ptr<Force>()> modelForce;
};

struct CantileverResult {
    double overhang = 0.0;         ///< l, m
    double bendingLength = 0.0;    ///< c = l / 2, m
    double flexuralRigidity = 0.0; ///< G = w c³, N·m
    double expectedLength = 0.0;   ///< (B / w)^(1/3) from the fabric's own B, m
    double tipAngleDegrees = 0.0;  ///< at the overhang found
    int simulations = 0;           ///< strips settled during the search
    long steps = 0;                ///< physics steps taken in all of them
    bool healthy = true;           ///< false: a settle run became unhealthy
};

/// Settles one strip with the given overhang and returns the tip's angle below the edge,
/// degrees (NaN if the run became unhealthy).
double cantileverTipAngle(const CantileverSetup& s, double overhang, long* steps = nullptr);

/// Searches the overhang whose tip angle is s.angleDegrees. Throws std::invalid_argument
/// naming a bad fabric or setup value.
CantileverResult measureCantilever(const CantileverSetup& s);

} // namespace telar::physics
