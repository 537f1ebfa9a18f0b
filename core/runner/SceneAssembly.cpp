#include "SceneAssembly.h"

#include "sdk/FabricLibrary.h"

#include "io/ObjMesh.h"
#include "physics/ShapeColliders.h"
#include "physics/World.h"
#include "plugin/PluginRegistry.h"
#include "sdk/Random.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace telar {

namespace {

// The messages keep the "Runner" context they had before the runner was split.
QString tr(const char* s) {
    return QCoreApplication::translate("Runner", s);
}

/// A force's own seed: the simulation seed mixed with its index, so that two wind
/// instances in one scene gust independently while the same file always gusts the same.
quint64 mixSeed(quint64 seed, int index) {
    SplitMix64 r(seed ^ (0xD1B54A32D192ED03ull * static_cast<quint64>(index + 1)));
    return r.next();
}

} // namespace

QString forceListText(const SceneDescription& d) {
    QStringList parts;
    for (int i = 0; i < d.forces.size(); ++i)
        parts << QStringLiteral("%1 %2").arg(i).arg(d.forces[i].id);
    return parts.isEmpty() ? tr("the scene has no forces")
                           : tr("the scene has %1: %2")
                                 .arg(d.forces.size())
                                 .arg(parts.join(QStringLiteral(", ")));
}

Result<std::unique_ptr<physics::Force>> SceneAssembly::createForce(const SceneDescription& d,
                                                                   int i) const {
    using R = Result<std::unique_ptr<physics::Force>>;
    const ForceInstance& f = d.forces[i];
    const ForcePlugin* fp = reg_.force(f.id);
    if (!fp)
        return R::failure(tr("force.%1: unknown force \"%2\" (available: %3)")
                              .arg(i)
                              .arg(f.id, availableForces(reg_)));
    ForceMaker maker(f.id);
    bool made = false;
    try { // the SDK says a plugin must not throw; one that does still fails cleanly
        made = fp->create(f.values, mixSeed(d.simulation.seed, i), maker);
    } catch (const std::exception& e) {
        return R::failure(tr("force.%1 (%2): %3").arg(i).arg(f.id, QString::fromUtf8(e.what())));
    } catch (...) {
        return R::failure(tr("force.%1 (%2): the plugin failed").arg(i).arg(f.id));
    }
    std::unique_ptr<physics::Force> force = maker.take();
    if (!maker.error().isEmpty())
        return R::failure(tr("force.%1 (%2): %3").arg(i).arg(f.id, maker.error()));
    if (!made)
        return R::failure(tr("force.%1 (%2): the plugin failed").arg(i).arg(f.id));
    if (!force)
        return R::failure(tr("force.%1 (%2): the plugin created no force").arg(i).arg(f.id));
    return force;
}

Result<std::vector<std::unique_ptr<physics::Force>>>
SceneAssembly::createForces(const SceneDescription& d) const {
    std::vector<std::unique_ptr<physics::Force>> out;
    for (int i = 0; i < d.forces.size(); ++i) {
        if (!d.forces[i].enabled)
            continue;
        auto f = createForce(d, i);
        if (!f)
            return f.failure();
        out.push_back(std::move(f.value()));
    }
    return out;
}

std::unique_ptr<physics::Integrator> SceneAssembly::makeIntegrator(const SimulationSettings& s) {
    return physics::makeIntegrator(s.integrator.toStdString(), solverSettings(s));
}

void SceneAssembly::applyWorldSettings(physics::World& w, const SimulationSettings& s) {
    w.setStrainLimit(s.strainLimit);
    w.healthLimits().maxStretchRatio = 1.0 + s.unhealthyStrain;
    // The friction stays the world's; the world configures the contact again only when
    // the settings change (an unrelated live edit does not).
    physics::ClothContactSettings contact = w.clothContactSettings();
    contact.self = s.selfCollision;
    contact.between = s.clothCollision;
    w.setClothContact(contact);
}

QString SceneAssembly::meshPath(const SceneDescription& d, const QString& file) {
    if (QFileInfo(file).isAbsolute() || d.folder.isEmpty())
        return file;
    return QDir(d.folder).filePath(file);
}

Status SceneAssembly::addObjects(const SceneDescription& d, WorldBuilder& builder,
                                 BuiltScene& out) {
    using T = SceneObject::Type;
    for (qsizetype k = 0; k < d.objects.size(); ++k) {
        const SceneObject& o = d.objects[k];
        const QString path = QStringLiteral("objects[%1]").arg(k);
        const QString name = o.name.isEmpty() ? objectTypeName(o.type) : o.name;
        switch (o.type) {
        case T::Sphere: {
            SphereBodyDesc s;
            s.name = name;
            s.center = o.center;
            s.radius = o.radius;
            s.fixed = true;
            s.gravity = false;
            s.clothFriction = o.friction;
            if (builder.addSphereBody(s).isNull())
                return Failure{tr("%1: %2").arg(path, builder.error())};
            builder.addBodyLook(BodyLook{o.color, QString()});
            break;
        }
        case T::Box: {
            auto box = std::make_unique<physics::BoxCollider>(o.center, o.half);
            box->friction = o.friction;
            out.world->addCollider(std::move(box));
            Prop p;
            p.kind = Prop::Kind::Box;
            p.a = o.center;
            p.b = o.half;
            p.color = o.color;
            builder.addProp(p);
            break;
        }
        case T::Capsule: {
            auto capsule = std::make_unique<physics::CapsuleCollider>(o.a, o.b, o.radius);
            capsule->friction = o.friction;
            out.world->addCollider(std::move(capsule));
            Prop body;
            body.kind = Prop::Kind::Cylinder;
            body.a = o.a;
            body.b = o.b;
            body.radius = o.radius;
            body.color = o.color;
            builder.addProp(body);
            for (const physics::Vec3& end : {o.a, o.b}) {
                Prop cap = body;
                cap.kind = Prop::Kind::Sphere;
                cap.a = end;
                builder.addProp(cap);
            }
            break;
        }
        case T::Mesh: {
            Result<TriangleMesh> mesh = readObjMesh(meshPath(d, o.file));
            if (!mesh)
                return Failure{tr("%1.file: %2").arg(path, mesh.error()), mesh.failure().kind};
            for (physics::Vec3& v : mesh->vertices)
                v = o.center + o.scale * v;
            try {
                auto collider = std::make_unique<physics::MeshCollider>(
                    std::move(mesh->vertices), std::move(mesh->triangles), o.thickness);
                collider->friction = o.friction;
                out.world->addCollider(std::move(collider));
            } catch (const std::exception& e) {
                return Failure{tr("%1.file: %2").arg(path, QString::fromUtf8(e.what()))};
            }
            break;
        }
        case T::Cloth: {
            ClothDesc c;
            c.name = name;
            c.columns = o.columns;
            c.rows = o.rows;
            c.spacing = o.width / (o.columns - 1);
            c.spacingV = o.height / (o.rows - 1);
            c.totalMass = o.mass;
            c.u = Vec3(1, 0, 0);
            c.v = o.horizontal ? Vec3(0, 0, 1) : Vec3(0, -1, 0);
            c.origin = o.center - 0.5 * o.width * c.u - 0.5 * o.height * c.v;
            if (o.pinTop)
                for (int i = 0; i < o.columns; ++i)
                    c.pins.append(GridPoint{i, 0});
            const FabricPreset* fabric = FabricLibrary::builtIn().find(o.fabric);
            const ClothId cloth =
                fabric ? builder.addFabricCloth(c, fabric->values) : builder.addCloth(c);
            if (cloth.isNull())
                return Failure{tr("%1: %2").arg(path, builder.error())};
            builder.addClothLook(ClothLook{QString(), o.color, true});
            break;
        }
        }
    }
    return Status::success();
}

Result<BuiltScene> SceneAssembly::build(const SceneDescription& d) const {
    using R = Result<BuiltScene>;
    const ScenePlugin* sp = reg_.scene(d.sceneId);
    if (!sp)
        return R::failure(tr("scene.id: unknown scene \"%1\" (available: %2)")
                              .arg(d.sceneId, availableScenes(reg_)));
    BuiltScene out;
    out.world = std::make_unique<physics::World>();
    out.context = std::make_unique<WorldContext>(*out.world);
    WorldBuilder builder(*out.context, out.look);
    bool built = false;
    try { // the SDK says a plugin must not throw; one that does still fails cleanly
        built = sp->build(d.values, builder);
    } catch (const std::exception& e) {
        return R::failure(tr("scene \"%1\": %2").arg(d.sceneId, QString::fromUtf8(e.what())));
    } catch (...) {
        return R::failure(tr("scene \"%1\": the plugin failed to build it").arg(d.sceneId));
    }
    out.controller = builder.takeController();
    if (!built || builder.failed()) {
        const QString why = builder.error();
        out.clear();
        return why.isEmpty()
                   ? R::failure(tr("scene \"%1\": the plugin failed to build it").arg(d.sceneId))
                   : R::failure(tr("scene \"%1\": %2").arg(d.sceneId, why));
    }
    if (Status added = addObjects(d, builder, out); !added) {
        out.clear();
        return added.failure();
    }
    auto forces = createForces(d);
    if (!forces) {
        out.clear();
        return forces.failure();
    }
    for (auto& f : forces.value())
        out.world->addForce(std::move(f));
    if (Status models = addClothModels(d, builder.clothModels(), *out.world); !models) {
        out.clear();
        return models.failure();
    }
    if (Status ok = checkIntegrator(*out.world, d.simulation); !ok) {
        out.clear();
        return ok.failure();
    }
    auto integ = makeIntegrator(d.simulation);
    if (!integ) {
        out.clear();
        return R::failure(
            tr("simulation.integrator: unknown integrator \"%1\" (one of %2)")
                .arg(d.simulation.integrator, knownIntegrators().join(QStringLiteral(", "))));
    }
    out.world->setIntegrator(std::move(integ));
    applyWorldSettings(*out.world, d.simulation);
    out.world->finalize();
    return out;
}

Status SceneAssembly::checkIntegrator(const physics::World& w, const SimulationSettings& s) {
    const QString integ = s.integrator;
    // An unknown id is refused by name later (build); only a known solver that cannot take
    // a model's forces is refused here.
    const std::string id = integ.toStdString();
    if (physics::isExplicitIntegrator(id) || !physics::makeIntegrator(id))
        return Status::success();
    for (const physics::Cloth& c : w.cloths())
        if (!c.model.empty())
            return Failure{
                tr("simulation.integrator: cloth \"%1\" has the internal-force model "
                   "\"%2\", whose forces only the explicit integrators (euler, "
                   "symplectic, verlet, rk4) take; \"%3\" needs Jacobians or "
                   "constraints the model does not give. Choose one of them first, with a "
                   "small simulation.dt (0.0002 s for a 3 cm grid)")
                    .arg(QString::fromStdString(c.name), QString::fromStdString(c.model), integ)};
    return Status::success();
}

Result<std::unique_ptr<physics::Force>> SceneAssembly::makeClothModel(const PluginRegistry& reg,
                                                                      const QString& id,
                                                                      const ParamValues& set,
                                                                      quint64 seed) {
    using R = Result<std::unique_ptr<physics::Force>>;
    const PluginInfo* info = reg.info(QStringLiteral("force"), id);
    const ForcePlugin* fp = reg.force(id);
    if (!fp || !info || !info->clothModel) {
        QStringList known{QStringLiteral("springs")};
        for (const PluginInfo& i : reg.clothModels())
            known << i.id;
        return R::failure(tr("unknown internal-force model \"%1\" (available: %2)")
                              .arg(id, known.join(QStringLiteral(", "))));
    }
    ParamValues values = fp->schema().defaults();
    for (auto it = set.begin(); it != set.end(); ++it)
        values.insert(it.key(), it.value());
    ForceMaker maker(id);
    bool made = false;
    try { // the SDK says a plugin must not throw; one that does still fails cleanly
        made = fp->create(values, seed, maker);
    } catch (...) {
        made = false;
    }
    std::unique_ptr<physics::Force> force = maker.take();
    if (!made || !force)
        return R::failure(
            tr("the internal-force model \"%1\" failed: %2")
                .arg(id, maker.error().isEmpty() ? tr("it created no force") : maker.error()));
    return force;
}

Status SceneAssembly::addClothModels(const SceneDescription& d, const QStringList& models,
                                     physics::World& w) const {
    for (const QString& id : models) {
        auto force = makeClothModel(reg_, id, {}, d.simulation.seed);
        if (!force) {
            QString cloth; // the first cloth of that model, for the message
            for (const physics::Cloth& c : w.cloths())
                if (QString::fromStdString(c.model) == id) {
                    cloth = QString::fromStdString(c.name);
                    break;
                }
            return Failure{tr("cloth \"%1\": %2").arg(cloth, force.error())};
        }
        w.addForce(std::move(force.value()));
    }
    return Status::success();
}

int SceneAssembly::forceSlot(const SceneDescription& d, int index) {
    if (index < 0 || index >= d.forces.size() || !d.forces[index].enabled)
        return -1;
    int slot = 0;
    for (int j = 0; j < index; ++j)
        if (d.forces[j].enabled)
            ++slot;
    return slot;
}

Status SceneAssembly::replaceForces(BuiltScene& s, const SceneDescription& old,
                                    const SceneDescription& nd) const {
    auto made = createForces(nd);
    if (!made)
        return made.failure();
    std::vector<std::unique_ptr<physics::Force>>& fresh = made.value();
    auto& list = s.world->forces();
    int oldCount = 0;
    for (const ForceInstance& f : old.forces)
        oldCount += f.enabled ? 1 : 0;
    const auto first = list.begin();
    // Keep the on/off state a controller gave to a force that is still the same one.
    int k = 0;
    for (int i = 0; i < nd.forces.size(); ++i) {
        if (!nd.forces[i].enabled)
            continue;
        const int os = forceSlot(old, i);
        if (os >= 0 && i < old.forces.size() && old.forces[i].id == nd.forces[i].id &&
            static_cast<std::size_t>(os) < list.size())
            fresh[k]->setActive(list[os]->isActive());
        ++k;
    }
    list.erase(first, first + std::min<std::ptrdiff_t>(oldCount, list.end() - first));
    list.insert(list.begin(), std::make_move_iterator(fresh.begin()),
                std::make_move_iterator(fresh.end()));
    return Status::success();
}

} // namespace telar
