#pragma once
// The cloth parameters most scene plugins share (grid, size, mass, the three spring
// families of the seed §3.2), so that every scene names them the same way in forms,
// files and `--set scene.<key>=...`.
#include "params/ParamSchema.h"
#include "sdk/SceneBuilder.h"

#include <optional>

namespace telar {

/// Default values a scene offers for its cloth parameters.
struct ClothParamDefaults {
    int columns = 32;                     ///< particles along u
    int rows = 32;                        ///< particles along v
    double width = 2.0;                   ///< m along u
    double height = 2.0;                  ///< m along v
    double mass = 1.0;                    ///< kg, whole cloth
    SpringValues structural{200.0, 0.05}; ///< N/m, N·s/m
    SpringValues bend{20.0, 0.01};
    SpringValues shear{50.0, 0.02};
    int maxGrid = 256;      ///< largest grid side offered
    double maxWidth = 20.0; ///< m, also the largest height
};

namespace clothparams {

/// Default values of the three spring families (stiffness N/m, damping N·s/m).
struct SpringDefaults {
    SpringValues structural, bend, shear;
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

/// The cloth these values describe (columns, rows, width, height, totalMass and the springs;
/// name, origin, u, v and pins left as given in `base`): spacing along u from the width and
/// along v from the height, so cells are taller or wider than square when they differ.
ClothDesc clothDesc(const ParamValues& v, ClothDesc base = {});

/// Adds the fabric keys to s in a "Fabric" group (all Rebuild): `fabric`, a choice of
/// "springs" (the per-spring constants of the Springs group: the seed's model, and the
/// default, so scenes keep their look), every preset of FabricLibrary::builtIn() by id, or
/// "custom"; and the custom fabric's values in the file's units (fabricArealDensity g/m²,
/// fabricTensileWarp/Weft N/m, fabricShear N/m, fabricBendingWarp/Weft µN·m,
/// fabricDamping ms, fabricThickness mm), used when `fabric` is "custom". addTo() calls it.
void addFabric(ParamSchema& s, const QString& defaultFabric = QStringLiteral("springs"));

/// Adds just the choice `fabric` ("springs" or a preset id, no "custom") to s in `group`:
/// for a cloth without custom fabric fields (the Objects dock's cloths).
void addFabricChoice(ParamSchema& s, const QString& group);

/// The fabric validated values choose (in SI units), or none for "springs" or a schema
/// without the keys. An unknown preset id (a file from a newer Telar) gives none.
std::optional<FabricDesc> fabric(const ParamValues& v);

/// The custom-fabric keys and the values of preset `id` in their units, for a form that
/// shows what a preset holds (empty for an unknown id).
ParamValues fabricValues(const QString& id);

/// Adds cloth d to b, made of the fabric the values choose (addFabricCloth) or of its own
/// spring constants (addCloth).
ClothId addCloth(SceneBuilder& b, const ClothDesc& d, const ParamValues& v);

/// The spring values of one family from validated values.
SpringValues springs(const ParamValues& v, SpringFamily f);

/// Cloth height in metres ("height").
double height(const ParamValues& v);
/// Rest distance between neighbours along v, m.
double spacingAlongV(const ParamValues& v);

/// If key is one of the live spring keys, sets that value on every spring of its family;
/// "totalMass" gives every cloth that mass (pins stay pinned). Otherwise returns false and
/// changes nothing.
bool applyLive(SceneContext& s, const QString& key, const QVariant& value);

} // namespace clothparams
} // namespace telar
