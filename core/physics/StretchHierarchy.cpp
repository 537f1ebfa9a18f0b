#include "StretchHierarchy.h"

#include "ConstraintColoring.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

namespace {
/// Node spacing grows by this factor from one level to the next (4, 16, 64, ...): each
/// level then needs only the couple of sweeps that cover four of its nodes.
constexpr int kLevelRatio = 4;
/// Coarse constraints allow this relative stretch beyond slack: a cloth at rest length
/// (free fall) must not be corrected by round-off, which differs between a constraint
/// and its mirror image. The correction stays continuous (it starts at zero here).
constexpr double kRoundOff = 1e-9;

/// Node positions along one grid side of `n` particles cut into `cells` cells: ends
/// included, rounded to the nearest particle, and mirror-symmetric (the upper half is the
/// mirror image of the lower half), so the coarse grid keeps a symmetric scene symmetric.
std::vector<int> nodePositions(int n, int cells) {
    std::vector<int> pos(static_cast<std::size_t>(cells) + 1);
    for (int k = 0; 2 * k <= cells; ++k) {
        pos[k] = cells == 0 ? 0 : (2 * k * (n - 1) + cells) / (2 * cells);
        pos[cells - k] = (n - 1) - pos[k];
    }
    return pos;
}

/// For each particle index along a side: the cell it lies in and the bilinear weights of
/// the cell's two nodes. Both weights come from integer numerators, so that the weights
/// of mirrored particles are bit-for-bit swapped (1 - f would not be).
void cellsOf(const std::vector<int>& nodes, int n, std::vector<int>& cell, std::vector<double>& wLo,
             std::vector<double>& wHi) {
    cell.assign(n, 0);
    wLo.assign(n, 1.0);
    wHi.assign(n, 0.0);
    if (nodes.size() < 2)
        return;
    int c = 0;
    for (int i = 0; i < n; ++i) {
        while (c + 2 < static_cast<int>(nodes.size()) && i >= nodes[c + 1])
            ++c;
        const double len = nodes[c + 1] - nodes[c];
        cell[i] = c;
        wLo[i] = (nodes[c + 1] - i) / len;
        wHi[i] = (i - nodes[c]) / len;
    }
}
} // namespace

void StretchHierarchy::build(std::span<const Cloth> cloths, std::span<const double> invMass,
                             double slack) {
    levels_.clear();
    for (int stride = kLevelRatio;; stride *= kLevelRatio) {
        Level lv;
        std::vector<Index> la, lb;
        std::vector<double> rest;
        for (const Cloth& c : cloths) {
            // A level is worth having for a cloth of at least two cells along a side.
            if (std::max(c.width, c.height) - 1 < 2 * stride)
                continue;
            auto cellsAlong = [stride](int n) {
                if (n < 2)
                    return 0;
                int cells = std::max(1, (n - 1 + stride / 2) / stride);
                // An even side has no middle particle: an even cell count would need a
                // middle node there, so take an odd one and keep the nodes in mirror pairs.
                if (n % 2 == 0 && cells % 2 == 0)
                    cells = std::min(n - 1, cells + 1);
                return cells;
            };
            const std::vector<int> px = nodePositions(c.width, cellsAlong(c.width));
            const std::vector<int> py = nodePositions(c.height, cellsAlong(c.height));
            ClothCells cc;
            cc.first = c.first;
            cc.width = c.width;
            cc.height = c.height;
            cc.base = static_cast<Index>(lv.node.size());
            cc.nx = static_cast<int>(px.size());
            cc.ny = static_cast<int>(py.size());
            cellsOf(px, c.width, cc.cellX, cc.loX, cc.hiX);
            cellsOf(py, c.height, cc.cellY, cc.loY, cc.hiY);
            for (int ky = 0; ky < static_cast<int>(py.size()); ++ky)
                for (int kx = 0; kx < cc.nx; ++kx)
                    lv.node.push_back(c.global(px[kx], py[ky]));
            auto link = [&](int ax, int ay, int bx, int by) {
                const int ny = static_cast<int>(py.size());
                if (std::max(ax, bx) >= cc.nx || std::max(ay, by) >= ny)
                    return;
                la.push_back(lv.node[cc.base + ay * cc.nx + ax]);
                lb.push_back(lv.node[cc.base + by * cc.nx + bx]);
                // The nodes' distance in the rest shape (Cloth::rest), not grid distance
                // × spacing, which is wrong for cells that are not square.
                const double d =
                    (c.restPosition(px[bx], py[by]) - c.restPosition(px[ax], py[ay])).norm();
                rest.push_back((1.0 + slack) * (1.0 + kRoundOff) * d);
            };
            for (int ky = 0; ky < static_cast<int>(py.size()); ++ky)
                for (int kx = 0; kx < cc.nx; ++kx) {
                    link(kx, ky, kx + 1, ky);
                    link(kx, ky, kx, ky + 1);
                    link(kx, ky, kx + 1, ky + 1);
                    link(kx + 1, ky, kx, ky + 1);
                }
            lv.cloths.push_back(std::move(cc));
        }
        if (lv.cloths.empty())
            break;
        // Links are coloured by particle, then stored by node slot.
        std::vector<Index> slotOf(invMass.size(), 0);
        for (std::size_t k = 0; k < lv.node.size(); ++k)
            slotOf[lv.node[k]] = static_cast<Index>(k);
        const ConstraintColoring col = ConstraintColoring::build(la, lb, invMass.size(), cloths);
        lv.start.assign(1, 0);
        for (std::size_t cidx = 0; cidx < col.colours(); ++cidx) {
            for (Index q = col.start[cidx]; q < col.start[cidx + 1]; ++q) {
                const Index k = col.order[q];
                lv.links.push_back(Link{slotOf[la[k]], slotOf[lb[k]], rest[k]});
            }
            lv.start.push_back(static_cast<Index>(lv.links.size()));
        }
        levels_.push_back(std::move(lv));
    }
}

std::size_t StretchHierarchy::constraintCount() const {
    std::size_t n = 0;
    for (const Level& lv : levels_)
        n += lv.links.size();
    return n;
}

void StretchHierarchy::apply(std::span<Vec3> x, std::span<const double> invMass) const {
    const double* w = invMass.data();
    Vec3* px = x.data();
    for (auto lv = levels_.rbegin(); lv != levels_.rend(); ++lv) {
        const std::size_t nodes = lv->node.size();
        nodeX_.resize(nodes);
        nodeDelta_.resize(nodes);
        for (std::size_t k = 0; k < nodes; ++k)
            nodeX_[k] = px[lv->node[k]];
        bool moved = false;
        for (int sweep = 0; sweep < kSweeps; ++sweep)
            for (const Link& l : lv->links) {
                const double wa = w[lv->node[l.a]], wb = w[lv->node[l.b]];
                const Vec3 d = nodeX_[l.b] - nodeX_[l.a];
                const double len2 = d.squaredNorm();
                if (len2 <= l.rest * l.rest || wa + wb <= 0.0)
                    continue;
                const double len = std::sqrt(len2);
                const double s = (len - l.rest) / ((wa + wb) * len);
                nodeX_[l.a] += (wa * s) * d;
                nodeX_[l.b] -= (wb * s) * d;
                moved = true;
            }
        if (!moved)
            continue;
        for (std::size_t k = 0; k < nodes; ++k)
            nodeDelta_[k] = nodeX_[k] - px[lv->node[k]];
        const Vec3* delta = nodeDelta_.data();
        for (const ClothCells& cc : lv->cloths) {
            const int rows = cc.height, cols = cc.width;
            const Index stepX = cc.nx > 1 ? 1 : 0;
            const Index stepY = cc.ny > 1 ? static_cast<Index>(cc.nx) : 0;
            [[maybe_unused]] const bool parallel =
                threadCount() > 1 && static_cast<std::size_t>(rows) * cols >= kParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) if (parallel) num_threads(threadCount())
#endif
            for (int j = 0; j < rows; ++j) {
                const double loY = cc.loY[j], hiY = cc.hiY[j];
                const Index rowBase = cc.base + static_cast<Index>(cc.cellY[j]) * cc.nx;
                Vec3* xr = px + cc.first + static_cast<Index>(j) * cols;
                const double* wr = w + cc.first + static_cast<Index>(j) * cols;
                for (int i = 0; i < cols; ++i) {
                    if (wr[i] == 0.0)
                        continue;
                    const double loX = cc.loX[i], hiX = cc.hiX[i];
                    const Index s00 = rowBase + static_cast<Index>(cc.cellX[i]);
                    const Vec3 lo = loX * delta[s00] + hiX * delta[s00 + stepX];
                    const Vec3 hi = loX * delta[s00 + stepY] + hiX * delta[s00 + stepY + stepX];
                    xr[i] += loY * lo + hiY * hi;
                }
            }
        }
    }
}

} // namespace telar::physics
