#pragma once
#include "Cloth.h"
#include "Types.h"

#include <span>
#include <vector>

namespace telar::physics {

/// A partition of two-particle constraints into colours: no two constraints of one colour
/// share a particle, so a colour can be projected in parallel and the result does not
/// depend on the thread count (a parallel Gauss-Seidel; see Fratarcangeli et al. 2016,
/// "Vivace", for the idea on cloth).
///
/// Constraints are coloured together with their mirror images under each cloth's u and
/// v flips ((i, j) -> (W-1-i, j) and (i, H-1-j)). Because every colour is then closed
/// under the mirrors and a colour's constraints commute, a mirror-symmetric scene stays
/// symmetric under Gauss-Seidel, whose outcome otherwise depends on the sweep order.
struct ConstraintColoring {
    /// Constraint indices, colour by colour: colour c is order[start[c] .. start[c+1]).
    std::vector<Index> order;
    std::vector<Index> start;

    std::size_t colours() const { return start.empty() ? 0 : start.size() - 1; }

    /// Colours the constraints (a[k], b[k]) over particleCount particles. `cloths` (may be
    /// empty) supplies the grids whose mirror images are coloured alike.
    static ConstraintColoring build(std::span<const Index> a, std::span<const Index> b,
                                    std::size_t particleCount, std::span<const Cloth> cloths);
};

} // namespace telar::physics
