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

bool setErr(QString* error, const QString& msg) {
    if (error)
        *error = msg;
    return false;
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

std::unique_ptr<physics::Force> SceneAssembly::createForce(const SceneDescription& d, int i,
                                                           QString* error) const {
    const ForceInstance& f = d.forces[i];
    const ForcePlugin* fp = reg_.force(f.id);
    if (!fp) {
        setErr(error, tr("force.%1: unknown force \"%2\" (available: %3)")
                          .arg(i)
                          .arg(f.id, availableForces(reg_)));
        return nullptr;
    }
    ForceMaker maker(f.id);
    bool made = false;
    try { // the SDK says a plugin must not throw; one that does still fails cleanly
        made = fp->create(f.values, mixSeed(d.simulation.seed, i), maker);
    } catch (const std::exception& e) {
        setErr(error, tr("force.%1 (%2): %3").arg(i).arg(f.id, QString::fromUtf8(e.what())));
        return nullptr;
    } catch (...) {
        setErr(error, tr("force.%1 (%2): the plugin failed").arg(i).arg(f.id));
        return nullptr;
    }
    std::unique_ptr<physics::Force> force = maker.take();
    if (!maker.error().isEmpty())
        setErr(error, tr("force.%1 (%2): %3").arg(i).arg(f.id, maker.error()));
    else if (!made)
        setErr(error, tr("force.%1 (%2): the plugin failed").arg(i).arg(f.id));
    else if (!force)
        setErr(error, tr("force.%1 (%2): the plugin created no force").arg(i).arg(f.id));
    return made && maker.error().isEmpty() ? std::move(force) : nullptr;
}

bool SceneAssembly::createForces(const SceneDescription& d,
                                 std::vector<std::unique_ptr<physics::Force>>* out,
                                 QString* error) const {
    for (int i = 0; i < d.forces.size(); ++i) {
        if (!d.forces[i].enabled)
            continue;
        auto f = createForce(d, i, error);
        if (!f)
            return false;
        out->push_back(std::move(f));
    }
    return true;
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
    std::vector<std::unique_ptr<physics::Force>> forces;
    QString error;
    if (!createForces(d, &forces, &error)) {
        out.clear();
        return R::failure(error);
    }
    for (auto& f : forces)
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

bool SceneAssembly::replaceForces(BuiltScene& s, const SceneDescription& old,
                                  const SceneDescription& nd, QString* error) const {
    std::vector<std::unique_ptr<physics::Force>> fresh;
    if (!createForces(nd, &fresh, error))
        return false;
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
    return true;
}

} // namespace telar
