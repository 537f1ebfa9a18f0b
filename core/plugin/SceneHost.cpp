#include "SceneHost.h"

#include "physics/ClothBuilder.h"
#include "physics/CylinderCollider.h"
#include "physics/StandardForces.h"

#include <atomic>
#include <cmath>
#include <stdexcept>

namespace telar {

namespace {

std::uint16_t nextSerial() {
    static std::atomic<std::uint32_t> counter{0};
    return static_cast<std::uint16_t>(counter.fetch_add(1) % 0xFFFFu + 1u); // never 0
}

physics::SpringKind kindOf(SpringFamily f) {
    return static_cast<physics::SpringKind>(static_cast<int>(f));
}

physics::SpringParams params(const SpringValues& s) {
    return {s.stiffness, s.damping};
}

template <class H> H makeHandle(int index, std::uint16_t serial, int size) {
    H h;
    if (index >= 0 && index < size) {
        h.index1 = static_cast<std::uint32_t>(index) + 1u;
        h.world = serial;
    }
    return h;
}

template <class H> int resolve(H h, std::uint16_t serial, std::size_t size) {
    if (h.isNull() || h.world != serial || h.index1 > size)
        return -1;
    return static_cast<int>(h.index1 - 1u);
}

/// A plugin's own field as a physics force: it reads the state through plain arrays.
class FieldForce final : public physics::Force {
public:
    FieldForce(std::string kind, ForceField* f) : kind_(std::move(kind)), field_(f) {}
    std::string kind() const override { return kind_; }
    void accumulate(const physics::StateView& s, const physics::ForceContext& ctx,
                    std::span<physics::Vec3> f) const override {
        ranges_.resize(ctx.cloths.size());
        materials_.resize(ctx.cloths.size());
        for (std::size_t c = 0; c < ctx.cloths.size(); ++c) {
            const physics::Cloth& cl = ctx.cloths[c];
            ranges_[c] = {static_cast<int>(cl.first), cl.width, cl.height};
            materials_[c] = material(cl);
        }
        ForceInput in;
        in.x = s.x.data();
        in.v = s.v.data();
        in.invMass = s.invMass.data();
        in.count = static_cast<int>(s.x.size());
        in.t = s.t;
        in.cloths = ranges_.data();
        in.clothCount = static_cast<int>(ranges_.size());
        in.materials = materials_.data();
        field_->accumulate(in, f.data());
    }
    bool setControl(std::string_view key, double value) override {
        return field_->setControl(QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size())),
                                  value);
    }

private:
    static ClothMaterial material(const physics::Cloth& cl) {
        ClothMaterial m;
        m.spacingU = cl.spacing;
        m.spacingV = cl.height > 1 && !cl.rest.empty()
                         ? (cl.restPosition(0, 1) - cl.restPosition(0, 0)).norm()
                         : cl.spacing;
        if (cl.fabric) {
            const physics::Fabric& f = *cl.fabric;
            m.hasFabric = true;
            m.fabric = FabricDesc{f.arealDensity, f.tensileWarp, f.tensileWeft, f.shearRigidity,
                                  f.bendingWarp,  f.bendingWeft, f.dampingTime, f.thickness};
        }
        m.model = cl.model.empty() ? "springs" : cl.model.c_str();
        m.cells = cl.cells.empty() ? nullptr : cl.cells.data();
        m.rest = cl.rest.empty() ? nullptr : cl.rest.data();
        return m;
    }

    std::string kind_;
    std::unique_ptr<ForceField> field_;
    mutable std::vector<ClothRange> ranges_;
    mutable std::vector<ClothMaterial> materials_;
};

} // namespace

// --- WorldContext -----------------------------------------------------------------------

WorldContext::WorldContext(physics::World& w) : w_(w), serial_(nextSerial()) {}

ClothId WorldContext::clothHandle(int index) const {
    return makeHandle<ClothId>(index, serial_, static_cast<int>(w_.cloths().size()));
}
BodyId WorldContext::bodyHandle(int index) const {
    return makeHandle<BodyId>(index, serial_, static_cast<int>(w_.bodies().size()));
}
ColliderId WorldContext::colliderHandle(int index) const {
    return makeHandle<ColliderId>(index, serial_, static_cast<int>(w_.colliders().size()));
}
int WorldContext::clothIndex(ClothId c) const {
    return resolve(c, serial_, w_.cloths().size());
}
int WorldContext::bodyIndex(BodyId b) const {
    return resolve(b, serial_, w_.bodies().size());
}
int WorldContext::colliderIndex(ColliderId c) const {
    return resolve(c, serial_, w_.colliders().size());
}

long WorldContext::particle(ClothId c, GridPoint p) const {
    const int k = clothIndex(c);
    if (k < 0)
        return -1;
    const physics::Cloth& cl = w_.cloths()[static_cast<std::size_t>(k)];
    if (p.i < 0 || p.j < 0 || p.i >= cl.width || p.j >= cl.height)
        return -1;
    return static_cast<long>(cl.global(p.i, p.j));
}

physics::Body* WorldContext::bodyAt(BodyId b) {
    const int k = bodyIndex(b);
    return k < 0 ? nullptr : &w_.bodies()[static_cast<std::size_t>(k)];
}
const physics::Body* WorldContext::bodyAt(BodyId b) const {
    const int k = bodyIndex(b);
    return k < 0 ? nullptr : &w_.bodies()[static_cast<std::size_t>(k)];
}

double WorldContext::time() const {
    return w_.time();
}
int WorldContext::clothCount() const {
    return static_cast<int>(w_.cloths().size());
}
int WorldContext::columns(ClothId c) const {
    const int k = clothIndex(c);
    return k < 0 ? 0 : w_.cloths()[static_cast<std::size_t>(k)].width;
}
int WorldContext::rows(ClothId c) const {
    const int k = clothIndex(c);
    return k < 0 ? 0 : w_.cloths()[static_cast<std::size_t>(k)].height;
}
Vec3 WorldContext::position(ClothId c, GridPoint p) const {
    const long i = particle(c, p);
    return i < 0 ? Vec3::Zero() : w_.state().x[static_cast<std::size_t>(i)];
}
Vec3 WorldContext::velocity(ClothId c, GridPoint p) const {
    const long i = particle(c, p);
    return i < 0 ? Vec3::Zero() : w_.state().v[static_cast<std::size_t>(i)];
}
bool WorldContext::isPinned(ClothId c, GridPoint p) const {
    const long i = particle(c, p);
    return i >= 0 && w_.state().invMass[static_cast<std::size_t>(i)] == 0.0;
}
bool WorldContext::positions(ClothId c, Vec3* out, int count) const {
    const int k = clothIndex(c);
    if (k < 0 || out == nullptr)
        return false;
    const physics::Cloth& cl = w_.cloths()[static_cast<std::size_t>(k)];
    if (count != static_cast<int>(cl.count()))
        return false;
    std::copy_n(w_.state().x.begin() + cl.first, cl.count(), out);
    return true;
}
int WorldContext::bodyCount() const {
    return static_cast<int>(w_.bodies().size());
}
Vec3 WorldContext::bodyPosition(BodyId b) const {
    const physics::Body* p = bodyAt(b);
    return p ? p->x : Vec3::Zero();
}
Vec3 WorldContext::bodyVelocity(BodyId b) const {
    const physics::Body* p = bodyAt(b);
    return p ? p->v : Vec3::Zero();
}

bool WorldContext::setPosition(ClothId c, GridPoint p, const Vec3& x) {
    const long i = particle(c, p);
    if (i < 0)
        return false;
    w_.state().x[static_cast<std::size_t>(i)] = x;
    return true;
}
bool WorldContext::setVelocity(ClothId c, GridPoint p, const Vec3& v) {
    const long i = particle(c, p);
    if (i < 0)
        return false;
    w_.state().v[static_cast<std::size_t>(i)] = v;
    return true;
}
bool WorldContext::resetCloth(ClothId c, const Vec3* x, int count) {
    const int k = clothIndex(c);
    if (k < 0 || x == nullptr)
        return false;
    const physics::Cloth& cl = w_.cloths()[static_cast<std::size_t>(k)];
    if (count != static_cast<int>(cl.count()))
        return false;
    auto& s = w_.state();
    std::copy_n(x, cl.count(), s.x.begin() + cl.first);
    std::fill_n(s.v.begin() + cl.first, cl.count(), Vec3::Zero());
    return true;
}
bool WorldContext::setPinned(ClothId c, GridPoint p, bool pinned) {
    const long i = particle(c, p);
    if (i < 0)
        return false;
    double& invM = w_.state().invMass[static_cast<std::size_t>(i)];
    if (pinned) {
        invM = 0.0;
    } else if (invM == 0.0) {
        const int k = clothIndex(c);
        const physics::Cloth& cl = w_.cloths()[static_cast<std::size_t>(k)];
        if (cl.fabric) { // its share of the fabric around it
            invM = 1.0 / physics::fabricParticleMass(cl, p.i, p.j);
            return true;
        }
        const double m = static_cast<std::size_t>(k) < clothMass_.size()
                             ? clothMass_[static_cast<std::size_t>(k)]
                             : 1.0;
        invM = static_cast<double>(cl.count()) / m;
    }
    return true;
}
bool WorldContext::setClothMass(ClothId c, double kg) {
    const int k = clothIndex(c);
    if (k < 0 || !(kg > 0.0) || !std::isfinite(kg))
        return false;
    if (clothMass_.size() < w_.cloths().size())
        clothMass_.resize(w_.cloths().size(), 1.0);
    clothMass_[static_cast<std::size_t>(k)] = kg;
    const physics::Cloth& cl = w_.cloths()[static_cast<std::size_t>(k)];
    if (cl.fabric) // its mass is its fabric's areal density × its area
        return false;
    auto& s = w_.state();
    const double invM = static_cast<double>(cl.count()) / kg;
    for (physics::Index p = 0; p < cl.count(); ++p)
        if (s.invMass[cl.first + p] != 0.0)
            s.invMass[cl.first + p] = invM;
    return true;
}
bool WorldContext::inFabricCloth(physics::Index particle) const {
    const int k = w_.clothOf(particle);
    return k >= 0 && w_.cloths()[static_cast<std::size_t>(k)].fabric.has_value();
}
SpringValues WorldContext::springValues(SpringFamily f) const {
    const physics::SpringSet& sp = w_.springs();
    for (std::size_t s = 0; s < sp.size(); ++s)
        if (sp.kind(s) == kindOf(f) && !inFabricCloth(sp.endA(s)))
            return {sp.stiffness(s), sp.damping(s)};
    return {};
}
void WorldContext::setSpringValue(SpringFamily f, bool stiffness, double x) {
    SpringValues v = springValues(f); // keeps the other half as it is now
    (stiffness ? v.stiffness : v.damping) = x;
    physics::SpringSet& sp = w_.springs();
    bool anyFabric = false;
    for (const physics::Cloth& c : w_.cloths())
        anyFabric = anyFabric || c.fabric.has_value();
    if (!anyFabric) {
        sp.setParams(kindOf(f), params(v));
        return;
    }
    // A fabric cloth's springs come from its fabric: per-spring values do not apply.
    for (std::size_t s = 0; s < sp.size(); ++s)
        if (sp.kind(s) == kindOf(f) && !inFabricCloth(sp.endA(s)))
            sp.setParams(s, params(v));
}
void WorldContext::setSpringStiffness(SpringFamily f, double k) {
    setSpringValue(f, true, k);
}
void WorldContext::setSpringDamping(SpringFamily f, double c) {
    setSpringValue(f, false, c);
}
bool WorldContext::setBodyPosition(BodyId b, const Vec3& x) {
    physics::Body* p = bodyAt(b);
    if (p)
        p->x = x;
    return p != nullptr;
}
bool WorldContext::setBodyVelocity(BodyId b, const Vec3& v) {
    physics::Body* p = bodyAt(b);
    if (p)
        p->v = v;
    return p != nullptr;
}
bool WorldContext::setBodyControlForce(BodyId b, const Vec3& f) {
    physics::Body* p = bodyAt(b);
    if (p)
        p->controlForce = f;
    return p != nullptr;
}
bool WorldContext::setBodyDrag(BodyId b, double c) {
    physics::Body* p = bodyAt(b);
    if (p)
        p->drag = c;
    return p != nullptr;
}
bool WorldContext::setColliderFriction(ColliderId c, double mu) {
    const int k = colliderIndex(c);
    return k >= 0 && w_.colliders()[static_cast<std::size_t>(k)]->setFriction(mu);
}
int WorldContext::setForcesActive(const QString& forceId, bool on) {
    const std::string kind = forceId.toStdString();
    int n = 0;
    for (const auto& f : w_.forces())
        if (f->kind() == kind) {
            f->setActive(on);
            ++n;
        }
    return n;
}
int WorldContext::setForceControl(const QString& forceId, const QString& key, double value) {
    const std::string kind = forceId.toStdString();
    const std::string k = key.toStdString();
    int n = 0;
    for (const auto& f : w_.forces())
        if (f->kind() == kind && f->setControl(k, value))
            ++n;
    return n;
}

// --- WorldBuilder -----------------------------------------------------------------------

void WorldBuilder::fail(const QString& message) {
    if (error_.isEmpty()) // the first reason is the one to show
        error_ = message.isEmpty() ? QStringLiteral("scene: the build failed") : message;
}

physics::Fabric physicsFabric(const FabricDesc& d) {
    physics::Fabric f;
    f.arealDensity = d.arealDensity;
    f.tensileWarp = d.tensileWarp;
    f.tensileWeft = d.tensileWeft;
    f.shearRigidity = d.shearRigidity;
    f.bendingWarp = d.bendingWarp;
    f.bendingWeft = d.bendingWeft;
    f.dampingTime = d.dampingTime;
    f.thickness = d.thickness;
    return f;
}

double clothThickness(const FabricDesc* f) {
    if (!f)
        return kSpringClothThickness;
    return std::isfinite(f->thickness) && f->thickness > kMinClothThickness ? f->thickness
                                                                            : kMinClothThickness;
}

ClothId WorldBuilder::addCloth(const ClothDesc& d) {
    return addClothOf(d, nullptr);
}

ClothId WorldBuilder::addFabricCloth(const ClothDesc& d, const FabricDesc& f) {
    return addClothOf(d, &f);
}

ClothId WorldBuilder::addFabricClothWith(const ClothDesc& d, const FabricDesc& f,
                                         const FabricClothOptions& o) {
    return addClothOf(d, &f, &o);
}

ClothId WorldBuilder::addClothOf(const ClothDesc& d, const FabricDesc* f,
                                 const FabricClothOptions* o) {
    physics::ClothBuilder b;
    b.name = d.name.toStdString();
    b.width = d.columns;
    b.height = d.rows;
    b.spacing = d.spacing;
    b.spacingV = d.spacingV;
    b.origin = d.origin;
    b.u = d.u;
    b.v = d.v;
    b.totalMass = d.totalMass;
    b.structural = params(d.structural);
    b.bend = params(d.bend);
    b.shear = params(d.shear);
    b.thickness = clothThickness(f);
    if (f)
        b.fabric = physicsFabric(*f);
    if (o) {
        if (o->model.isEmpty()) {
            fail(QStringLiteral("scene: cloth \"%1\": no internal-force model named").arg(d.name));
            return {};
        }
        if (o->model != QLatin1String("springs"))
            b.model = o->model.toStdString();
        if (!o->keepCells.isEmpty()) {
            b.keepCells.reserve(static_cast<std::size_t>(o->keepCells.size()));
            for (bool keep : o->keepCells)
                b.keepCells.push_back(keep ? 1 : 0);
        }
    }
    b.pins.reserve(static_cast<std::size_t>(d.pins.size()));
    for (const GridPoint& p : d.pins)
        b.pins.emplace_back(p.i, p.j);
    try {
        const int index = b.addTo(ctx_.world());
        ctx_.addClothMass(b.mass());
        if (!b.model.empty() && !models_.contains(QString::fromStdString(b.model)))
            models_ << QString::fromStdString(b.model);
        return ctx_.clothHandle(index);
    } catch (const std::exception& e) {
        fail(QStringLiteral("scene: ") + QString::fromStdString(e.what()));
        return {};
    }
}

BodyId WorldBuilder::addSphereBody(const SphereBodyDesc& d) {
    if (!(d.radius > 0.0) || !(d.mass > 0.0) || !d.center.allFinite()) {
        fail(QStringLiteral("scene: body \"%1\" needs a finite centre and a positive radius and "
                            "mass")
                 .arg(d.name));
        return {};
    }
    physics::Body b;
    b.name = d.name.toStdString();
    b.x = d.center;
    b.v = d.velocity;
    b.radius = d.radius;
    b.clothMargin = d.clothMargin;
    b.mass = d.mass;
    b.drag = d.drag;
    b.fixed = d.fixed;
    b.gravity = d.gravity;
    return ctx_.bodyHandle(ctx_.world().addBody(b, d.clothFriction));
}

bool WorldBuilder::setStartPositions(ClothId c, const Vec3* x, int count) {
    const int k = ctx_.clothIndex(c);
    if (k < 0 || x == nullptr)
        return false;
    const physics::Cloth& cl = ctx_.world().cloths()[static_cast<std::size_t>(k)];
    if (count != static_cast<int>(cl.count()))
        return false;
    std::copy_n(x, cl.count(), ctx_.world().state().x.begin() + cl.first);
    return true;
}

ColliderId WorldBuilder::bodyCollider(BodyId b) const {
    const int k = ctx_.bodyIndex(b);
    const auto& colliders = ctx_.world().colliders();
    for (std::size_t c = 0; k >= 0 && c < colliders.size(); ++c)
        if (colliders[c]->followedBody() == k) // the world's own link, kept nowhere else
            return ctx_.colliderHandle(static_cast<int>(c));
    return {};
}

ColliderId WorldBuilder::addCollider(std::unique_ptr<physics::Collider> c) {
    ctx_.world().addCollider(std::move(c));
    return ctx_.colliderHandle(static_cast<int>(ctx_.world().colliders().size()) - 1);
}

ColliderId WorldBuilder::addFloor(const FloorDesc& d) {
    auto floor = std::make_unique<physics::FloorCollider>();
    floor->y = d.y;
    floor->xMin = d.xMin;
    floor->xMax = d.xMax;
    floor->zMin = d.zMin;
    floor->zMax = d.zMax;
    floor->friction = d.friction;
    floor->skin = d.skin;
    return addCollider(std::move(floor));
}

ColliderId WorldBuilder::addCylinder(const CylinderDesc& d) {
    if (!(d.radius > 0.0) || (d.b - d.a).norm() <= 0.0) {
        fail(QStringLiteral("scene: a cylinder needs a positive radius and two distinct ends"));
        return {};
    }
    return addCollider(std::make_unique<physics::CylinderCollider>(d.a, d.b, d.radius, d.friction));
}

// --- ForceMaker -------------------------------------------------------------------------

void ForceMaker::set(std::unique_ptr<physics::Force> f) {
    if (made_ || !error_.isEmpty()) {
        fail(QStringLiteral("the plugin made more than one force"));
        made_.reset();
        return;
    }
    made_ = std::move(f);
}
void ForceMaker::gravity(const GravitySpec& s) {
    set(std::make_unique<physics::GravityForce>(s.acceleration));
}
void ForceMaker::drag(const DragSpec& s) {
    set(std::make_unique<physics::DragForce>(s.coefficient, s.massProportional));
}
void ForceMaker::constant(const ConstantSpec& s) {
    set(std::make_unique<physics::ConstantForce>(s.force, s.perUnitMass));
}
void ForceMaker::attractor(const AttractorSpec& s) {
    set(std::make_unique<physics::AttractorForce>(s));
}
void ForceMaker::wind(const WindSpec& s) {
    set(std::make_unique<physics::WindForce>(s));
}
void ForceMaker::field(ForceField* f) {
    if (!f) {
        fail(QStringLiteral("the plugin gave a null force field"));
        return;
    }
    set(std::make_unique<FieldForce>(kind_.toStdString(), f));
}
void ForceMaker::fail(const QString& message) {
    if (error_.isEmpty())
        error_ = message.isEmpty() ? QStringLiteral("the plugin failed") : message;
    made_.reset();
}

} // namespace telar
