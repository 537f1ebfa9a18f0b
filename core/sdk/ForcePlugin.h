#pragma once
// The force plugin interface: a schema, and a factory that either asks the host for one of
// its standard fields (sdk/ForceSpecs.h) or hands over a field of its own (ForceField).
#include "params/ParamSchema.h"
#include "sdk/FabricDesc.h"
#include "sdk/ForceSpecs.h"
#include "sdk/PluginIds.h"

#include <QObject>
#include <QtPlugin>

namespace telar {

/// A cloth's particles in the state arrays: first + i + j · columns.
struct ClothRange {
    int first = 0;
    int columns = 0;
    int rows = 0;
};

/// A cloth's rest geometry and material, for an internal-force model (API 5).
struct ClothMaterial {
    double spacingU = 0.0; ///< rest distance of neighbours along u (columns), m
    double spacingV = 0.0; ///< along v (rows), m
    bool hasFabric = false;
    FabricDesc fabric; ///< SI units; meaningful when hasFabric
    /// The cloth's internal-force model: "springs", or the id of the clothModel force plugin
    /// that supplies its internal forces (UTF-8, never null).
    const char* model = "springs";
    /// Per cell ((columns − 1) × (rows − 1), row-major) 1 if the cloth has it; null = every cell.
    const unsigned char* cells = nullptr;
    /// Rest positions by local index (columns × rows), m; null = the flat grid of the spacings.
    const Vec3* rest = nullptr;
};

/// The state a field reads: contiguous arrays of `count` particles at time t (possibly an
/// intermediate stage of a multi-stage integrator: never keep these pointers).
struct ForceInput {
    const Vec3* x = nullptr;         ///< m
    const Vec3* v = nullptr;         ///< m/s
    const double* invMass = nullptr; ///< 1/kg; 0 = pinned
    int count = 0;
    double t = 0.0; ///< s
    const ClothRange* cloths = nullptr;
    int clothCount = 0;
    /// API 5, appended: per cloth (clothCount of them) its rest geometry and material.
    const ClothMaterial* materials = nullptr;
};

/// A force field of the plugin's own. accumulate() adds to f[0..count) and must not change
/// anything it reads (an integrator may evaluate it several times per step). It enters
/// implicit solvers explicitly (no Jacobians).
class ForceField {
public:
    virtual ~ForceField() = default;
    virtual void accumulate(const ForceInput& in, Vec3* f) const = 0;
    /// A named control value sent by a scene (SceneContext::setForceControl); false = unknown.
    virtual bool setControl(const QString& /*key*/, double /*value*/) { return false; }
};

/// Receives what ForcePlugin::create makes: exactly one field, or a failure.
class ForceSink {
public:
    virtual void gravity(const GravitySpec& s) = 0;
    virtual void drag(const DragSpec& s) = 0;
    virtual void constant(const ConstantSpec& s) = 0;
    virtual void attractor(const AttractorSpec& s) = 0;
    virtual void wind(const WindSpec& s) = 0;
    /// A field of the plugin's own; the host takes it over and deletes it through its virtual
    /// destructor.
    virtual void field(ForceField* f) = 0;
    virtual void fail(const QString& message) = 0;

protected:
    virtual ~ForceSink() = default;
};

/// A force type. Identity from the metadata JSON only, as for scenes.
class ForcePlugin {
public:
    virtual ~ForcePlugin() = default;
    virtual ParamSchema schema() const = 0;
    /// values are validated and complete; seed is the simulation seed mixed with the force's
    /// index, for forces with randomness (the same seed gives the same gusts). Returns false
    /// after out.fail(message). Must not throw.
    virtual bool create(const ParamValues& values, quint64 seed, ForceSink& out) const = 0;
};

} // namespace telar

Q_DECLARE_INTERFACE(telar::ForcePlugin, TELAR_FORCE_PLUGIN_IID)
