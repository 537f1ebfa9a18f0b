#pragma once
// The cloth parameters most scene plugins share (grid, size, mass, the three spring
// families of the seed §3.2), so that every scene names them the same way in forms,
// files and `--set scene.<key>=...`.
#include "params/ParamSchema.h"
#include "physics/ClothBuilder.h"
#include "physics/World.h"

namespace telar {

/// Default values a scene offers for its cloth parameters.
struct ClothParamDefaults {
    int gridWidth = 32;                            ///< particles along u
    int gridHeight = 32;                           ///< particles along v
    double width = 2.0;                            ///< m along u; spacing = width / (gridWidth - 1)
    double mass = 1.0;                             ///< kg, whole cloth
    physics::SpringParams structural{200.0, 0.05}; ///< N/m, N·s/m
    physics::SpringParams bend{20.0, 0.01};
    physics::SpringParams shear{50.0, 0.02};
    int maxGrid = 256;      ///< largest grid side offered
    double maxWidth = 20.0; ///< m
};

namespace clothparams {

/// Adds gridWidth, gridHeight, clothWidth, clothMass and {structural,bend,shear}
/// {Stiffness,Damping} to s. Stiffness and damping are live; the rest rebuilds.
/// `massLabel` names what the mass is (e.g. "Mass per strip").
void addTo(ParamSchema& s, const ClothParamDefaults& d, const QString& group,
           const QString& massLabel = {});

/// Fills width, height, spacing, totalMass and the spring parameters of b from validated
/// values.
void apply(const ParamValues& v, physics::ClothBuilder* b);

/// The spring parameters of one family from validated values.
physics::SpringParams springs(const ParamValues& v, physics::SpringKind kind);

/// Cloth height in metres for these values: spacing · (gridHeight - 1).
double height(const ParamValues& v);

/// If key is one of the live spring keys, sets that value on every spring of its family
/// in w and returns true; otherwise returns false and changes nothing.
bool applyLive(physics::World& w, const QString& key, const QVariant& value);

} // namespace clothparams
} // namespace telar
