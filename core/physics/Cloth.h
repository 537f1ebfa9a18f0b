#pragma once
#include "Fabric.h"
#include "Types.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace telar::physics {

/// Topology of one cloth grid inside a World: its particles are the contiguous range
/// [first, first + width*height) of the world's ParticleState, row-major: local index
/// j*width + i, i along the grid's u axis (columns), j along v (rows).
struct Cloth {
    std::string name;
    Index first = 0;
    int width = 0;        ///< particles along u
    int height = 0;       ///< particles along v
    double spacing = 0.0; ///< rest distance of neighbours along u, m
    /// How far other cloth surfaces are kept from this one's (ClothContact), m. 4 mm:
    /// illustrative, a few layers of a light fabric, not a measured value.
    double thickness = 0.004;
    /// Rest (material) shape, per particle by local index, m, in the cloth's own frame:
    /// a rigid motion of the rest shape changes no distance, so only differences matter.
    /// Every rest length and long-range distance a solver needs is taken from it (as
    /// Jolt's SoftBodySharedSettings does), never from grid indices × spacing, which is
    /// wrong for cells that are not square. Empty: the flat grid of square cells of side
    /// `spacing` (restPosition() falls back to it).
    std::vector<Vec3> rest;
    std::vector<std::array<Index, 3>> triangles; ///< local indices, two per grid cell
    std::vector<std::array<float, 2>> uvs;       ///< per particle, u in [0,1] along i, v along j
    /// The fabric its springs and bending elements were made from; empty for a cloth of
    /// per-spring constants (the seed's model), which bends by springs two apart.
    std::optional<Fabric> fabric;
    /// Its internal-force model: empty for springs (and the fabric's bending elements), or
    /// the id of the force that supplies all its internal forces from `fabric` ("energies",
    /// the study's §2). Such a cloth has structural springs of zero stiffness, kept only
    /// so that strain is measured and limited as for any other cloth.
    std::string model;
    /// Per grid cell ((width − 1) × (height − 1), row-major), 1 if the cloth has it: a cloth
    /// cut to an outline (a fabric cloth only). Empty: every cell. A particle of no cell is
    /// outside the cloth: pinned where it is, with no spring, bending element or triangle.
    std::vector<std::uint8_t> cells;

    /// Whether the cloth has cell (i, j) (false outside the grid).
    bool hasCell(int i, int j) const {
        if (i < 0 || j < 0 || i + 1 >= width || j + 1 >= height)
            return false;
        return cells.empty() || cells[static_cast<std::size_t>(j * (width - 1) + i)] != 0;
    }
    /// Whether particle (i, j) is a corner of one of the cloth's cells.
    bool inside(int i, int j) const {
        return hasCell(i - 1, j - 1) || hasCell(i, j - 1) || hasCell(i - 1, j) || hasCell(i, j);
    }
    /// Whether the edge from (i, j) to (i + 1, j) / to (i, j + 1) borders one of its cells.
    bool hasEdgeU(int i, int j) const { return hasCell(i, j - 1) || hasCell(i, j); }
    bool hasEdgeV(int i, int j) const { return hasCell(i - 1, j) || hasCell(i, j); }

    Index count() const { return static_cast<Index>(width * height); }
    Index local(int i, int j) const { return static_cast<Index>(j * width + i); }
    Index global(int i, int j) const { return first + local(i, j); }
    /// Rest position of particle (i, j), m (see `rest`).
    Vec3 restPosition(int i, int j) const {
        if (!rest.empty())
            return rest[local(i, j)];
        return Vec3((i - 0.5 * (width - 1)) * spacing, (j - 0.5 * (height - 1)) * spacing, 0.0);
    }
};

} // namespace telar::physics
