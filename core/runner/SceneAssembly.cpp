#include "SceneAssembly.h"

#include "plugin/PluginRegistry.h"
#include "sdk/Random.h"

#include <QCoreApplication>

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
    auto forces = createForces(d);
    if (!forces) {
        out.clear();
        return forces.failure();
    }
    for (auto& f : forces.value())
        out.world->addForce(std::move(f));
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
