#pragma once
#include "Cloth.h"
#include "Types.h"

#include <span>

namespace telar::physics {

/// Per-vertex normals of a cloth, averaged from the adjacent faces (seed §3.3, the
/// interpolated-normal variant), weighted by face area. x is the whole world's position
/// array; out has cloth.count() entries. Degenerate vertices get (0,0,0).
void computeNormals(const Cloth& cloth, std::span<const Vec3> x, std::span<Vec3> out);

/// Area associated with each vertex (a third of each adjacent triangle's area), m².
void computeVertexAreas(const Cloth& cloth, std::span<const Vec3> x, std::span<double> out);

} // namespace telar::physics
