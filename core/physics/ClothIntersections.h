#pragma once
// Intersections between cloth surfaces (issue 15): pairs of triangles that share no
// particle and pass through each other, the measure of how well contact between cloth
// surfaces holds. A spatial hash over the triangles' boxes finds the candidates.
#include "Cloth.h"
#include "Types.h"

#include <span>
#include <vector>

namespace telar::physics {

/// One triangle of a cloth: global particle indices and the cloth's index in the world.
struct ContactTriangle {
    Index v[3];
    int cloth;
};

/// The triangles of every cloth, with global particle indices.
std::vector<ContactTriangle> clothTriangles(std::span<const Cloth> cloths);

/// Pairs of triangles that share no particle and intersect (an edge of one passes through
/// the other; coplanar overlaps do not count), for all cloths of x. perPair[a * n + b]
/// (a <= b, n cloths) counts the pairs between cloths a and b; a == b: a cloth with itself.
struct IntersectionCount {
    std::size_t total = 0;
    std::vector<std::size_t> perPair;
};
IntersectionCount countIntersections(std::span<const Cloth> cloths, std::span<const Vec3> x);

} // namespace telar::physics
