#pragma once
// Picking in the 3D view: the ray through a pixel of the orbit camera, the cloth particle it
// meets first (through the triangles drawn), and the point under the cursor on a plane.
#include "SceneInfo.h"

#include <QPointF>
#include <QSizeF>

#include <optional>

namespace telar::desktop {

struct Ray {
    physics::Vec3 origin = physics::Vec3::Zero();
    physics::Vec3 direction = physics::Vec3::UnitZ(); ///< unit
};

/// The ray from camera c through pixel `pixel` (top-left origin, pixel centres at +0.5) of a
/// view of `size` pixels: a perspective of vertical field of view c.fovDegrees, up +y, as
/// the viewport draws it.
Ray cameraRay(const CameraSpec& c, QSizeF size, QPointF pixel);

/// The first triangle of any cloth of `frame` the ray passes through, and in it the particle
/// nearest to where it does.
struct ClothHit {
    int cloth = -1;
    int column = 0;
    int row = 0;
    physics::Vec3 point = physics::Vec3::Zero();    ///< where the ray meets the triangle, m
    physics::Vec3 particle = physics::Vec3::Zero(); ///< the particle's position, m
    double distance = 0.0;                          ///< along the ray, m
};
std::optional<ClothHit> pickCloth(const SceneInfo& scene, const FrameSnapshot& frame,
                                  const Ray& ray);

/// Where the ray meets the plane through `point` with normal `normal` (nothing when it runs
/// parallel to it or meets it behind its origin).
std::optional<physics::Vec3> rayPlane(const Ray& ray, const physics::Vec3& point,
                                      const physics::Vec3& normal);

} // namespace telar::desktop
