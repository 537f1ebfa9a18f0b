#include "Normals.h"

namespace telar::physics {

void computeNormals(const Cloth& cloth, std::span<const Vec3> x, std::span<Vec3> out) {
    const Vec3* p = x.data() + cloth.first;
    for (Index i = 0; i < cloth.count(); ++i)
        out[i].setZero();
    // The cross product's length is twice the face area: summing raw cross products is
    // the area-weighted average of the adjacent face normals.
    for (const auto& t : cloth.triangles) {
        const Vec3 n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
        out[t[0]] += n;
        out[t[1]] += n;
        out[t[2]] += n;
    }
    for (Index i = 0; i < cloth.count(); ++i) {
        const double len = out[i].norm();
        if (len > 1e-300)
            out[i] /= len;
        else
            out[i].setZero();
    }
}

void computeVertexAreas(const Cloth& cloth, std::span<const Vec3> x, std::span<double> out) {
    const Vec3* p = x.data() + cloth.first;
    for (Index i = 0; i < cloth.count(); ++i)
        out[i] = 0.0;
    for (const auto& t : cloth.triangles) {
        const double a = 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm() / 3.0;
        out[t[0]] += a;
        out[t[1]] += a;
        out[t[2]] += a;
    }
}

} // namespace telar::physics
