#pragma once
// The SDK's vector type: the physics core's own (Eigen's 3-vector of doubles, 24 bytes, no
// alignment requirement), so values cross the plugin boundary without conversion. SI
// units throughout: metres, kilograms, seconds, newtons; y is up. Qt-free.
#include <Eigen/Core>

namespace telar {

using Vec3 = Eigen::Vector3d;

/// The three spring families of a cloth grid (seed §3.2): stretching (structural, to the four
/// neighbours), bending (two apart along rows and columns) and trellising (shear, diagonals).
enum class SpringFamily : unsigned char { Structural = 0, Bend = 1, Shear = 2 };

/// Stiffness and damping of one spring family.
struct SpringValues {
    double stiffness = 0.0; ///< N/m (Hooke constant of one spring)
    double damping = 0.0;   ///< N·s/m along the spring axis
};

} // namespace telar
