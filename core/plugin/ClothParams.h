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
    int columns = 32;                              ///< particles along u
    int rows = 32;                                 ///< particles along v
    double width = 2.0;                            ///< m along u
    double height = 2.0;                           ///< m along v
    double mass = 1.0;                             ///< kg, whole cloth
    physics::SpringParams structural{200.0, 0.05}; ///< N/m, N·s/m
    physics::SpringParams bend{20.0, 0.01};
    physics::SpringParams shear{50.0, 0.02};
    int maxGrid = 256;      ///< largest grid side offered
    double maxWidth = 20.0; ///< m, also the largest height
};

namespace clothparams {

/// Default values of the three spring families (stiffness N/m, damping N·s/m).
struct SpringDefaults {
    physics::SpringParams structural, bend, shear;
};

/// Adds {structural,bend,shear}{Stiffness,Damping} to s, all Live, in the "Springs" group:
/// the same labels, ranges and steps in every scene.
void addSprings(ParamSchema& s, const SpringDefaults& d);

/// Adds columns, rows, width, height, totalMass and the springs (addSprings) to s. Mass,
/// stiffness and damping are live; the rest rebuilds. Size and resolution are
/// independent: a coarser grid is the same cloth.
/// `massLabel` names what the mass is (e.g. "Mass per strip").
void addTo(ParamSchema& s, const ClothParamDefaults& d, const QString& group,
           const QString& massLabel = {});

/// Fills width, height, spacing (along u), totalMass and the spring parameters of b from
/// validated values.
void apply(const ParamValues& v, physics::ClothBuilder* b);

/// Adds b to w as a cloth width × height metres: b.addTo(w) with the spacing along v
/// that gives the height (cells taller or wider than square when it differs from the
/// spacing along u); rest lengths and the solvers' rest distances follow that grid. Returns the
/// cloth index; throws std::invalid_argument like ClothBuilder::addTo.
int build(const ParamValues& v, const physics::ClothBuilder& b, physics::World& w);

/// The spring parameters of one family from validated values.
physics::SpringParams springs(const ParamValues& v, physics::SpringKind kind);

/// Cloth height in metres ("height").
double height(const ParamValues& v);
/// Rest distance between neighbours along v, m.
double spacingAlongV(const ParamValues& v);

/// If key is one of the live spring keys, sets that value on every spring of its family
/// in w and returns true; "totalMass" gives every free particle of every cloth its new
/// mass share (pins stay pinned). Otherwise returns false and changes nothing.
bool applyLive(physics::World& w, const QString& key, const QVariant& value);

} // namespace clothparams
} // namespace telar
