#pragma once
#include "Cloth.h"
#include "Types.h"

#include <span>
#include <vector>

namespace telar::physics {

/// Long-range stretch limits on coarse grids of every cloth: a multilevel companion of
/// the local Gauss-Seidel sweep of XPBD.
///
/// Why: one sweep moves a correction about one particle per colour, so a stretch that
/// spans many particles (a cloth dropped on a frictionless sphere: the contact patch is
/// pushed outwards along the sphere and expands as a whole) needs about as many sweeps as
/// the patch is wide. Unconverged, the patch stays stretched at every second spring (the
/// colour projected first), and at a few substeps the cloth tears apart. Long-range
/// attachments (Kim et al. 2012) cure this only for pinned cloth.
///
/// What: level ℓ picks nodes every s_ℓ = 4^ℓ particles along u and v (placed mirror-
/// symmetrically, ends included), and links neighbouring nodes along rows, columns and
/// both diagonals by unilateral distance constraints |x_a - x_b| <= (1 + slack)·D_ab,
/// D_ab their distance in the rest shape (Cloth::rest). A chord is never longer than the cloth
/// between its ends, so a violated coarse constraint always means real stretch; a cloth
/// that folds, drapes or compresses is never touched. The coarse node positions are
/// projected by a few Gauss-Seidel sweeps, and each node's correction is spread to the
/// particles of its cells by bilinear interpolation (prolongation, as in Müller 2008,
/// "Hierarchical Position Based Dynamics"), so a whole patch contracts smoothly instead
/// of moving its nodes alone. Levels run coarsest first; the fine springs follow.
///
/// Deterministic and mirror symmetric: coarse sweeps are serial over colours closed under
/// the cloth's mirrors, and the prolongation writes each particle once.
class StretchHierarchy {
public:
    /// Builds the levels for the cloths of a state of invMass.size() particles.
    void build(std::span<const Cloth> cloths, std::span<const double> invMass, double slack);
    /// Projects every level onto x (coarsest first). Pinned particles never move.
    void apply(std::span<Vec3> x, std::span<const double> invMass) const;

    std::size_t levels() const { return levels_.size(); }
    /// Coarse constraints over all levels.
    std::size_t constraintCount() const;

private:
    struct Link {
        Index a, b;  ///< slots in Level::node
        double rest; ///< (1 + slack) × rest distance, m
    };
    /// Where one cloth's particles sit in a level: node slots base + ky·nx + kx.
    struct ClothCells {
        Index first = 0;               ///< first particle of the cloth
        int width = 0;                 ///< particles along u
        int height = 0;                ///< particles along v
        Index base = 0;                ///< first node slot
        int nx = 0;                    ///< nodes along u
        int ny = 0;                    ///< nodes along v
        std::vector<int> cellX, cellY; ///< per column / row: the cell (node index below)
        std::vector<double> loX, hiX;  ///< per column: weights of the cell's two nodes
        std::vector<double> loY, hiY;  ///< per row: weights of the cell's two nodes
    };
    struct Level {
        std::vector<Index> node;  ///< particle of each node slot
        std::vector<Link> links;  ///< colour by colour
        std::vector<Index> start; ///< colour c is links[start[c] .. start[c+1])
        std::vector<ClothCells> cloths;
    };

    /// Sweeps of each level's coarse constraints per apply().
    static constexpr int kSweeps = 4;

    std::vector<Level> levels_;
    mutable std::vector<Vec3> nodeX_, nodeDelta_;
};

} // namespace telar::physics
