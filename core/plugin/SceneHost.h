#pragma once
// The host side of the plugin SDK (core/sdk): the SceneContext and SceneBuilder a scene
// plugin works through, and the ForceSink a force plugin makes its force through, all over
// one physics::World. Plugins never see these classes, only the SDK interfaces.
#include "physics/World.h"
#include "sdk/ForcePlugin.h"
#include "sdk/ScenePlugin.h"

#include <QStringList>

#include <memory>
#include <vector>

namespace telar {

/// A scene's handles resolved against its world. One per world: its serial is stamped into
/// every handle it gives out, so a handle from another (older) world is refused.
class WorldContext final : public SceneContext {
public:
    explicit WorldContext(physics::World& w);

    physics::World& world() { return w_; }
    std::uint16_t serial() const { return serial_; }
    ClothId clothHandle(int index) const;
    BodyId bodyHandle(int index) const;
    ColliderId colliderHandle(int index) const;
    /// The cloth's index in the world, or -1 for a null, stale or out-of-range handle.
    int clothIndex(ClothId c) const;
    int bodyIndex(BodyId b) const;
    int colliderIndex(ColliderId c) const;
    /// Remembers the mass of a cloth just added (its unpinned particles' share).
    void addClothMass(double kg) { clothMass_.push_back(kg); }
    /// True when the particle belongs to a cloth made from a fabric.
    bool inFabricCloth(physics::Index particle) const;

    // SceneView
    double time() const override;
    int clothCount() const override;
    ClothId cloth(int index) const override { return clothHandle(index); }
    int columns(ClothId c) const override;
    int rows(ClothId c) const override;
    Vec3 position(ClothId c, GridPoint p) const override;
    Vec3 velocity(ClothId c, GridPoint p) const override;
    bool isPinned(ClothId c, GridPoint p) const override;
    bool positions(ClothId c, Vec3* out, int count) const override;
    int bodyCount() const override;
    BodyId body(int index) const override { return bodyHandle(index); }
    Vec3 bodyPosition(BodyId b) const override;
    Vec3 bodyVelocity(BodyId b) const override;
    // SceneContext
    bool setPosition(ClothId c, GridPoint p, const Vec3& x) override;
    bool setVelocity(ClothId c, GridPoint p, const Vec3& v) override;
    bool resetCloth(ClothId c, const Vec3* x, int count) override;
    bool setPinned(ClothId c, GridPoint p, bool pinned) override;
    bool setClothMass(ClothId c, double kg) override;
    void setSpringStiffness(SpringFamily f, double k) override;
    void setSpringDamping(SpringFamily f, double c) override;
    SpringValues springValues(SpringFamily f) const override;
    bool setBodyPosition(BodyId b, const Vec3& x) override;
    bool setBodyVelocity(BodyId b, const Vec3& v) override;
    bool setBodyControlForce(BodyId b, const Vec3& f) override;
    bool setBodyDrag(BodyId b, double c) override;
    bool setColliderFriction(ColliderId c, double mu) override;
    int setForcesActive(const QString& forceId, bool on) override;
    int setForceControl(const QString& forceId, const QString& key, double value) override;

private:
    /// The world index of particle p of cloth c, or -1.
    long particle(ClothId c, GridPoint p) const;
    physics::Body* bodyAt(BodyId b);
    const physics::Body* bodyAt(BodyId b) const;
    void setSpringValue(SpringFamily f, bool stiffness, double x);

    physics::World& w_;
    std::uint16_t serial_;
    std::vector<double> clothMass_; ///< kg per cloth
};

/// What ScenePlugin::build works through: adds to the context's world and look.
/// The physics core's fabric for the SDK's (the same values, SI units).
physics::Fabric physicsFabric(const FabricDesc& d);

/// Cloth::thickness of a fabric cloth is at least this, m: the measured 0.2–1 mm of most
/// fabrics leave the cloth contact (ClothContact) too little room to catch a particle within
/// a step, so thinner fabrics are kept 1 mm apart.
inline constexpr double kMinClothThickness = 0.001;
/// Cloth::thickness of a cloth of per-spring constants (no fabric), m: 4 mm, illustrative.
inline constexpr double kSpringClothThickness = 0.004;
/// The thickness the cloth contact keeps around a cloth of fabric f (none: springs), m.
double clothThickness(const FabricDesc* f);

class WorldBuilder final : public SceneBuilder {
public:
    WorldBuilder(WorldContext& ctx, SceneLook& look) : ctx_(ctx), look_(look) {}

    const SceneView& view() const override { return ctx_; }
    ClothId addCloth(const ClothDesc& d) override;
    ClothId addFabricCloth(const ClothDesc& d, const FabricDesc& f) override;
    ClothId addFabricClothWith(const ClothDesc& d, const FabricDesc& f,
                               const FabricClothOptions& o) override;
    BodyId addSphereBody(const SphereBodyDesc& d) override;
    ColliderId addFloor(const FloorDesc& d) override;
    ColliderId addCylinder(const CylinderDesc& d) override;
    bool setStartPositions(ClothId c, const Vec3* x, int count) override;
    ColliderId bodyCollider(BodyId b) const override;
    void addClothLook(const ClothLook& l) override { look_.cloths.push_back(l); }
    void addBodyLook(const BodyLook& l) override { look_.bodies.push_back(l); }
    void addProp(const Prop& p) override { look_.props.push_back(p); }
    void setSky(const QString& top, const QString& bottom) override {
        look_.skyTop = top;
        look_.skyBottom = bottom;
    }
    void setCamera(const CameraSpec& c) override { look_.camera = c; }
    void setController(SceneController* c) override { controller_.reset(c); }
    void fail(const QString& message) override;
    bool failed() const override { return !error_.isEmpty(); }

    const QString& error() const { return error_; }
    std::unique_ptr<SceneController> takeController() { return std::move(controller_); }
    /// The internal-force models the cloths built so far name (besides springs), each once:
    /// the assembly adds their forces.
    const QStringList& clothModels() const { return models_; }

private:
    ColliderId addCollider(std::unique_ptr<physics::Collider> c);
    ClothId addClothOf(const ClothDesc& d, const FabricDesc* f,
                       const FabricClothOptions* o = nullptr);

    WorldContext& ctx_;
    SceneLook& look_;
    std::unique_ptr<SceneController> controller_;
    QString error_;
    QStringList models_;
};

/// What ForcePlugin::create makes its force through.
class ForceMaker final : public ForceSink {
public:
    /// kind: the force plugin's id, given to a plugin's own field.
    explicit ForceMaker(QString kind) : kind_(std::move(kind)) {}

    void gravity(const GravitySpec& s) override;
    void drag(const DragSpec& s) override;
    void constant(const ConstantSpec& s) override;
    void attractor(const AttractorSpec& s) override;
    void wind(const WindSpec& s) override;
    void field(ForceField* f) override;
    void fail(const QString& message) override;

    /// The force made (null after a failure or when nothing was made).
    std::unique_ptr<physics::Force> take() { return std::move(made_); }
    const QString& error() const { return error_; }

private:
    void set(std::unique_ptr<physics::Force> f);

    QString kind_;
    std::unique_ptr<physics::Force> made_;
    QString error_;
};

} // namespace telar
