#include "ViewportPick.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace telar::desktop {

using physics::Vec3;

Ray cameraRay(const CameraSpec& c, QSizeF size, QPointF pixel) {
    Ray r;
    r.origin = c.position;
    const Vec3 toTarget = c.target - c.position;
    if (toTarget.norm() < 1e-12 || size.width() <= 0.0 || size.height() <= 0.0)
        return r;
    const Vec3 forward = toTarget.normalized();
    Vec3 right = forward.cross(Vec3::UnitY());
    if (right.norm() < 1e-12)
        right = Vec3::UnitX();
    right.normalize();
    const Vec3 up = right.cross(forward);
    const double tanV = std::tan(c.fovDegrees * std::numbers::pi / 360.0);
    const double aspect = size.width() / size.height();
    const double x = 2.0 * pixel.x() / size.width() - 1.0;  // -1 left, +1 right
    const double y = 1.0 - 2.0 * pixel.y() / size.height(); // +1 top
    r.direction = (forward + right * (x * tanV * aspect) + up * (y * tanV)).normalized();
    return r;
}

namespace {
/// Möller–Trumbore: the distance along the ray to triangle (a, b, c) and the barycentric
/// (u, v) of the hit (weights of b and c), or nothing.
std::optional<double> hitTriangle(const Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c,
                                  double* u, double* v) {
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14)
        return std::nullopt; // parallel (cloth is two-sided: either winding counts)
    const double inv = 1.0 / det;
    const Vec3 s = ray.origin - a;
    // A sliver of tolerance: a click exactly on the cloth's border (a particle on its edge,
    // positions in float) still hits.
    constexpr double kEdge = 1e-4;
    *u = s.dot(p) * inv;
    if (*u < -kEdge || *u > 1.0 + kEdge)
        return std::nullopt;
    const Vec3 q = s.cross(e1);
    *v = ray.direction.dot(q) * inv;
    if (*v < -kEdge || *u + *v > 1.0 + kEdge)
        return std::nullopt;
    const double t = e2.dot(q) * inv;
    if (t <= 0.0)
        return std::nullopt;
    return t;
}

Vec3 vertex(const std::vector<float>& xyz, std::uint32_t k) {
    return Vec3(xyz[k * 3], xyz[k * 3 + 1], xyz[k * 3 + 2]);
}
} // namespace

std::optional<ClothHit> pickCloth(const SceneInfo& scene, const FrameSnapshot& frame,
                                  const Ray& ray) {
    std::optional<ClothHit> best;
    double nearest = std::numeric_limits<double>::infinity();
    const std::size_t n = std::min(scene.cloths.size(), frame.cloths.size());
    for (std::size_t k = 0; k < n; ++k) {
        const ClothTopology& topo = scene.cloths[k];
        const std::vector<float>& xyz = frame.cloths[k].positions;
        if (xyz.size() != topo.count() * 3 || topo.width <= 0)
            continue;
        for (const auto& tri : topo.triangles) {
            if (tri[0] >= topo.count() || tri[1] >= topo.count() || tri[2] >= topo.count())
                continue;
            const Vec3 a = vertex(xyz, tri[0]), b = vertex(xyz, tri[1]), c = vertex(xyz, tri[2]);
            double u = 0.0, v = 0.0;
            const std::optional<double> t = hitTriangle(ray, a, b, c, &u, &v);
            if (!t || *t >= nearest)
                continue;
            nearest = *t;
            const Vec3 hit = ray.origin + ray.direction * *t;
            std::uint32_t corner = tri[0];
            for (std::uint32_t q : {tri[1], tri[2]})
                if ((vertex(xyz, q) - hit).squaredNorm() <
                    (vertex(xyz, corner) - hit).squaredNorm())
                    corner = q;
            ClothHit h;
            h.cloth = static_cast<int>(k);
            h.column = static_cast<int>(corner % static_cast<std::uint32_t>(topo.width));
            h.row = static_cast<int>(corner / static_cast<std::uint32_t>(topo.width));
            h.point = hit;
            h.particle = vertex(xyz, corner);
            h.distance = *t;
            best = h;
        }
    }
    return best;
}

std::optional<Vec3> rayPlane(const Ray& ray, const Vec3& point, const Vec3& normal) {
    const double den = ray.direction.dot(normal);
    if (std::abs(den) < 1e-12)
        return std::nullopt;
    const double t = (point - ray.origin).dot(normal) / den;
    if (t <= 0.0)
        return std::nullopt;
    return ray.origin + ray.direction * t;
}

} // namespace telar::desktop
