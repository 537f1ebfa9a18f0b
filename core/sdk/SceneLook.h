#pragma once
// What a scene looks like besides its simulated state: textures, props, sky, camera.
// Plain data, read by the viewport and stored in recordings.
#include "sdk/Math.h"

#include <QString>

#include <vector>

namespace telar {

/// Texture orientation: the image's top-left pixel is uv (0, 0), i.e. grid particle (0, 0)
/// (Cloth::uvs: u along i, v along j, v growing down the image). A flag's particle (0, 0)
/// is its top corner at the pole, so the image shows upright on the side facing +z.
struct ClothLook {
    QString texture; ///< Qt resource (":/scenes/flag/spain.png") or file path; "" = colour
    QString color = "#d0d0d0"; ///< used when there is no texture, and as tint
    bool doubleSided = true;
};

struct BodyLook {
    QString color = "#c03030";
    QString texture;
};

/// Static decoration: poles, floor, boxes.
struct Prop {
    enum class Kind { Cylinder, Box, Sphere, Plane };
    Kind kind = Kind::Cylinder;
    Vec3 a = Vec3::Zero(); ///< Cylinder: one end; Box/Sphere/Plane: centre
    Vec3 b = Vec3::Zero(); ///< Cylinder: other end; Box: half extents; Plane:
                           ///< (half x, 0, half z)
    double radius = 0.02;  ///< Cylinder/Sphere, m
    QString color = "#808080";
    QString texture;
};

struct CameraSpec {
    Vec3 position = Vec3(0, 1.5, 4);
    Vec3 target = Vec3(0, 0.5, 0);
    double fovDegrees = 45.0;
};

struct SceneLook {
    std::vector<ClothLook> cloths; ///< parallel to World::cloths()
    std::vector<BodyLook> bodies;  ///< parallel to World::bodies()
    std::vector<Prop> props;
    QString skyTop = "#6fa8dc";
    QString skyBottom = "#e8f1fa";
    CameraSpec camera;
};

} // namespace telar
