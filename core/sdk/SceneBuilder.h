#pragma once
// How a scene plugin builds its scene: describe cloths, bodies and colliders with plain
// values and get handles back. The host owns everything built.
#include "sdk/FabricDesc.h"
#include "sdk/SceneLook.h"
#include "sdk/SceneView.h"

#include <QList>

namespace telar {

class SceneController;

/// A columns × rows grid of particles: particle (i, j) rests at origin + i·spacing·u +
/// j·spacingV·v (u, v unit vectors), and that flat grid is its rest shape. Springs follow the
/// seed's §3.7.2 (structural, bend two apart, shear diagonals), each resting at its ends'
/// distance in the rest shape; so do the solvers' long-range distances.
struct ClothDesc {
    QString name = QStringLiteral("cloth");
    int columns = 16;            ///< particles along u (≥ 2)
    int rows = 16;               ///< particles along v (≥ 2)
    double spacing = 1.0 / 15.0; ///< rest distance of neighbours along u, m
    double spacingV = 0.0;       ///< rest distance of neighbours along v, m; 0 = spacing
    Vec3 origin = Vec3::Zero();  ///< particle (0, 0), m
    Vec3 u = Vec3(1, 0, 0);
    Vec3 v = Vec3(0, -1, 0);
    double totalMass = 1.0; ///< kg, spread evenly
    SpringValues structural{200.0, 0.05};
    SpringValues bend{20.0, 0.01};
    SpringValues shear{50.0, 0.02};
    QList<GridPoint> pins;
};

/// A rigid sphere that pushes cloth out of itself (one-way coupling). A fixed body never moves
/// unless the scene moves it; a free one falls under the scene's gravity, feels its drag and
/// a control force the scene sets.
struct SphereBodyDesc {
    QString name = QStringLiteral("sphere");
    Vec3 center = Vec3::Zero(); ///< m
    Vec3 velocity = Vec3::Zero();
    double radius = 0.25;     ///< m
    double clothMargin = 0.0; ///< extra radius the cloth keeps, m (≈ half the cloth spacing)
    double mass = 1.0;        ///< kg
    double drag = 0.0;        ///< N·s/m
    bool fixed = true;
    bool gravity = true;
    double clothFriction = 0.0; ///< Coulomb μ of the cloth on it
};

/// A horizontal floor rectangle at height y with Coulomb friction; off its edges the cloth
/// falls.
struct FloorDesc {
    double y = 0.0; ///< m
    double xMin = -1e30, xMax = 1e30, zMin = -1e30, zMax = 1e30;
    double friction = 0.5;
    double skin = 0.0; ///< the cloth rests this far above y, m (a thickness that hides the floor)
};

/// A solid capped cylinder from a to b (a pole).
struct CylinderDesc {
    Vec3 a = Vec3::Zero();
    Vec3 b = Vec3(0, 1, 0);
    double radius = 0.05; ///< m
    double friction = 0.0;
};

/// What a fabric cloth may have besides addFabricCloth's (SceneBuilder::addFabricClothWith).
struct FabricClothOptions {
    /// Its internal forces: "springs" (the fabric discretised into structural and shear
    /// springs and bending elements for the actual cells) or the id of an internal-force model:
    /// a force plugin whose metadata says "clothModel": true ("energies", the study's §2), which
    /// then supplies all of the cloth's internal forces from the same fabric.
    QString model = QStringLiteral("springs");
    /// Cuts the cloth to an outline: per cell ((columns − 1) × (rows − 1), row-major, cell
    /// (i, j) between particles i, i + 1 and j, j + 1) true to keep it. Empty: every cell. A
    /// particle of no kept cell is outside the cloth: fixed, never drawn, with no force.
    QList<bool> keepCells;
};

/// Given to ScenePlugin::build. Adding fails (a null handle, and fail() is recorded with the
/// reason) for an impossible description; the build is then refused with that message.
class SceneBuilder {
public:
    /// The scene as built so far (particle positions, counts).
    virtual const SceneView& view() const = 0;
    virtual ClothId addCloth(const ClothDesc& d) = 0;
    virtual BodyId addSphereBody(const SphereBodyDesc& d) = 0;
    virtual ColliderId addFloor(const FloorDesc& d) = 0;
    virtual ColliderId addCylinder(const CylinderDesc& d) = 0;
    /// Puts a cloth just added into its start shape (row after row, as SceneView::positions);
    /// its rest shape stays the flat grid, so the springs start stretched or compressed
    /// where the two differ (the theatre's pleats). False unless count is its particle count.
    virtual bool setStartPositions(ClothId c, const Vec3* x, int count) = 0;
    /// The collider that follows a body (its sphere), for setColliderFriction.
    virtual ColliderId bodyCollider(BodyId b) const = 0;
    // How the scene looks, by value (sdk/SceneLook.h): a cloth's and a body's look go with
    // the cloths and bodies in the order added; props are drawn only, never simulated.
    virtual void addClothLook(const ClothLook& l) = 0;
    virtual void addBodyLook(const BodyLook& l) = 0;
    virtual void addProp(const Prop& p) = 0;
    virtual void setSky(const QString& top, const QString& bottom) = 0; ///< "#rrggbb"
    virtual void setCamera(const CameraSpec& c) = 0;
    /// The scene's controller; the host takes it over and deletes it (through its virtual
    /// destructor) when the scene goes. Null = none.
    virtual void setController(SceneController* c) = 0;
    /// Refuses the build with a message naming the value ("scene.sizeZ: 300 rows …").
    virtual void fail(const QString& message) = 0;
    virtual bool failed() const = 0;

    /// A cloth of a fabric in physical units (API 5): d's grid, placement and pins, but its
    /// mass from the fabric's areal density × its rest area and its springs and bending from
    /// the fabric (d's totalMass and spring values are not used). Declared after every
    /// API 4 member, so plugins built for API 4 keep working.
    virtual ClothId addFabricCloth(const ClothDesc& d, const FabricDesc& f) = 0;
    /// addFabricCloth with an internal-force model and an outline (API 5, appended). Fails
    /// for an unknown model, which the build reports when the scene is assembled.
    virtual ClothId addFabricClothWith(const ClothDesc& d, const FabricDesc& f,
                                       const FabricClothOptions& o) = 0;

protected:
    virtual ~SceneBuilder() = default;
};

} // namespace telar
