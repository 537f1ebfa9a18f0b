#pragma once
#include "Types.h"

#include <array>
#include <string>
#include <vector>

namespace telar::physics {

/// Topology of one cloth grid inside a World: its particles are the contiguous range
/// [first, first + width*height) of the world's ParticleState, row-major: local index
/// j*width + i, i along the grid's u axis (columns), j along v (rows).
struct Cloth {
    std::string name;
    Index first = 0;
    int width = 0;                               ///< particles along u
    int height = 0;                              ///< particles along v
    double spacing = 0.0;                        ///< rest distance of neighbours, m
    std::vector<std::array<Index, 3>> triangles; ///< local indices, two per grid cell
    std::vector<std::array<float, 2>> uvs;       ///< per particle, u in [0,1] along i, v along j

    Index count() const { return static_cast<Index>(width * height); }
    Index local(int i, int j) const { return static_cast<Index>(j * width + i); }
    Index global(int i, int j) const { return first + local(i, j); }
};

} // namespace telar::physics
