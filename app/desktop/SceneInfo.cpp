#include "SceneInfo.h"

#include "physics/Normals.h"
#include "physics/ShapeColliders.h"
#include "physics/World.h"
#include "runner/Runner.h"

namespace telar::desktop {

std::shared_ptr<SceneInfo> SceneInfo::fromWorld(const physics::World& w, const SceneLook& look,
                                                const QList<SceneAction>& actions) {
    auto info = std::make_shared<SceneInfo>();
    for (const physics::Cloth& c : w.cloths()) {
        ClothTopology t;
        t.name = QString::fromStdString(c.name);
        t.width = c.width;
        t.height = c.height;
        t.triangles.reserve(c.triangles.size());
        for (const auto& tri : c.triangles)
            t.triangles.push_back({tri[0], tri[1], tri[2]});
        t.uvs = c.uvs;
        if (!c.cells.empty()) {
            t.inside.resize(t.count());
            for (int j = 0; j < c.height; ++j)
                for (int i = 0; i < c.width; ++i)
                    t.inside[c.local(i, j)] = c.inside(i, j) ? 1 : 0;
        }
        if (t.uvs.size() != t.count()) { // be robust to a builder that left UVs out
            t.uvs.resize(t.count());
            for (int j = 0; j < c.height; ++j)
                for (int i = 0; i < c.width; ++i)
                    t.uvs[c.local(i, j)] = {float(i) / std::max(1, c.width - 1),
                                            float(j) / std::max(1, c.height - 1)};
        }
        info->cloths.push_back(std::move(t));
    }
    const physics::SpringSet& springs = w.springs();
    for (std::size_t s = 0; s < springs.size(); ++s) {
        int i = 0, j = 0;
        const int k = w.clothOf(springs.endA(s), &i, &j);
        if (k < 0 || k != w.clothOf(springs.endB(s)))
            continue;
        const physics::Cloth& c = w.cloths()[static_cast<std::size_t>(k)];
        const auto family = static_cast<std::size_t>(springs.kind(s));
        if (family >= 3)
            continue;
        info->cloths[static_cast<std::size_t>(k)].springs[family].push_back(
            {static_cast<std::uint32_t>(springs.endA(s) - c.first),
             static_cast<std::uint32_t>(springs.endB(s) - c.first),
             static_cast<float>(springs.restLength(s))});
    }
    info->look = look;
    info->actions = actions;
    info->particles = w.state().size();
    return info;
}

std::shared_ptr<SceneInfo> SceneInfo::fromRunner(const Runner& r) {
    auto info = fromWorld(r.world(), r.look(), r.actions());
    // The scene's own obstacles come first; the boxes, capsules and meshes added follow.
    int addedShapes = 0;
    for (const SceneObject& o : r.description().objects)
        addedShapes += o.type == SceneObject::Type::Box || o.type == SceneObject::Type::Capsule ||
                               o.type == SceneObject::Type::Mesh
                           ? 1
                           : 0;
    QStringList statics;
    for (const auto& c : r.world().colliders())
        if (c->followedBody() < 0)
            statics << QString::fromStdString(c->kind());
    info->obstacles = statics.mid(0, std::max<qsizetype>(0, statics.size() - addedShapes));
    // The mesh objects are added in order, as mesh colliders: their colours by that order.
    QStringList colors;
    for (const SceneObject& o : r.description().objects)
        if (o.type == SceneObject::Type::Mesh)
            colors << o.color;
    for (const auto& c : r.world().colliders()) {
        const auto* mesh = dynamic_cast<const physics::MeshCollider*>(c.get());
        if (!mesh)
            continue;
        MeshShape s;
        s.color =
            colors.value(static_cast<qsizetype>(info->meshes.size()), QStringLiteral("#8fb3d9"));
        std::vector<physics::Vec3> n(mesh->vertices().size(), physics::Vec3::Zero());
        for (const auto& t : mesh->triangles()) {
            const physics::Vec3 face = (mesh->vertices()[t[1]] - mesh->vertices()[t[0]])
                                           .cross(mesh->vertices()[t[2]] - mesh->vertices()[t[0]]);
            for (physics::Index k : t) {
                n[k] += face;
                s.indices.push_back(k);
            }
        }
        for (std::size_t k = 0; k < n.size(); ++k) {
            const physics::Vec3 unit =
                n[k].norm() > 0.0 ? physics::Vec3(n[k].normalized()) : physics::Vec3::UnitY();
            for (int a = 0; a < 3; ++a) {
                s.positions.push_back(static_cast<float>(mesh->vertices()[k][a]));
                s.normals.push_back(static_cast<float>(unit[a]));
            }
        }
        info->meshes.push_back(std::move(s));
    }
    info->sceneId = r.description().sceneId;
    for (const SceneAction& a : r.actions())
        if (a.kind == SceneAction::Kind::Toggle)
            info->toggles.insert(a.id, r.actionState(a.id));
    return info;
}

FrameSnapshot snapshotOfWorld(const physics::World& w) {
    FrameSnapshot s;
    s.time = w.time();
    const auto& x = w.state().x;
    std::vector<physics::Vec3> n;
    for (const physics::Cloth& c : w.cloths()) {
        FrameSnapshot::ClothFrame f;
        const std::size_t count = c.count();
        n.assign(count, physics::Vec3::Zero());
        physics::computeNormals(c, x, n);
        f.positions.resize(count * 3);
        f.normals.resize(count * 3);
        for (std::size_t k = 0; k < count; ++k) {
            for (int d = 0; d < 3; ++d) {
                f.positions[k * 3 + d] = float(x[c.first + k][d]);
                f.normals[k * 3 + d] = float(n[k][d]);
            }
        }
        s.cloths.push_back(std::move(f));
    }
    for (const physics::Body& b : w.bodies())
        s.bodies.push_back({b.x, b.radius});
    return s;
}

bool sameTopology(const SceneInfo& a, const SceneInfo& b) {
    if (a.cloths.size() != b.cloths.size() || a.particles != b.particles ||
        a.look.bodies.size() != b.look.bodies.size())
        return false;
    for (std::size_t k = 0; k < a.cloths.size(); ++k)
        if (a.cloths[k].width != b.cloths[k].width || a.cloths[k].height != b.cloths[k].height ||
            a.cloths[k].triangles != b.cloths[k].triangles)
            return false;
    return true;
}

bool sameLook(const SceneLook& a, const SceneLook& b) {
    if (a.cloths.size() != b.cloths.size() || a.bodies.size() != b.bodies.size() ||
        a.props.size() != b.props.size() || a.skyTop != b.skyTop || a.skyBottom != b.skyBottom ||
        a.camera.position != b.camera.position || a.camera.target != b.camera.target ||
        a.camera.fovDegrees != b.camera.fovDegrees)
        return false;
    for (std::size_t k = 0; k < a.cloths.size(); ++k)
        if (a.cloths[k].texture != b.cloths[k].texture || a.cloths[k].color != b.cloths[k].color ||
            a.cloths[k].doubleSided != b.cloths[k].doubleSided)
            return false;
    for (std::size_t k = 0; k < a.bodies.size(); ++k)
        if (a.bodies[k].color != b.bodies[k].color || a.bodies[k].texture != b.bodies[k].texture)
            return false;
    for (std::size_t k = 0; k < a.props.size(); ++k) {
        const Prop& p = a.props[k];
        const Prop& q = b.props[k];
        if (p.kind != q.kind || p.a != q.a || p.b != q.b || p.radius != q.radius ||
            p.color != q.color || p.texture != q.texture)
            return false;
    }
    return true;
}

} // namespace telar::desktop
