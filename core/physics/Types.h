#pragma once
// Basic numeric types of the physics core. SI units throughout: metres, kilograms,
// seconds, newtons. y is up.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace telar::physics {

using Vec3 = Eigen::Vector3d; ///< 24 bytes, no alignment requirement (not vectorised type)
using Mat3 = Eigen::Matrix3d;
using Index = std::uint32_t;

/// The three spring families of the seed (§3.2): stretching/repelling, bending, trellising.
enum class SpringKind : std::uint8_t { Structural = 0, Bend = 1, Shear = 2 };
inline constexpr int kSpringKindCount = 3;

inline const char* springKindName(SpringKind k) {
    switch (k) {
    case SpringKind::Structural:
        return "structural";
    case SpringKind::Bend:
        return "bend";
    case SpringKind::Shear:
        return "shear";
    }
    return "?";
}

} // namespace telar::physics
