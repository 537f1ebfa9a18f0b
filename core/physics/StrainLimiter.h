#pragma once
#include "Cloth.h"
#include "ParticleState.h"

#include <span>
#include <vector>

namespace telar::physics {

class SpringSet;

/// Strain limiting after Provot 1995, "Deformation Constraints in a Mass-Spring Model to
/// Describe Rigid Cloth Behavior" (§5): after a step, every structural spring stretched
/// beyond (1 + limit) L0 is shortened back to that length by moving its ends towards
/// each other (in inverse-mass proportion, so a pinned end stays), for a few sweeps, and
/// each moved particle's velocity changes by Δx / h so that the next step starts from a
/// consistent state. The stiff response then comes from geometry, not from stiff springs.
///
/// Sweeps are Gauss-Seidel over a ConstraintColoring of the structural springs, a colour
/// at a time in parallel: the result does not depend on the thread count.
class StrainLimiter {
public:
    /// Shortens over-stretched structural springs of s; h is the step just taken (s).
    /// Returns the number of corrections made.
    std::size_t apply(ParticleState& s, const SpringSet& springs, std::span<const Cloth> cloths,
                      double limit, double h, int maxSweeps);

private:
    void rebuild(const SpringSet& springs, std::size_t particleCount,
                 std::span<const Cloth> cloths);

    /// One structural spring in colour order; 16 bytes.
    struct Link {
        Index a, b;
        double rest; ///< L0, m
    };
    std::vector<Link> links_;
    std::vector<Index> colourStart_;
    std::size_t springCount_ = 0, particleCount_ = 0;
    std::vector<Vec3> x0_;
};

} // namespace telar::physics
