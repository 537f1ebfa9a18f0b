#include "SceneHarness.h"

#include <QDir>
#include <QPluginLoader>

#include <stdexcept>

namespace telar::test {

const PluginSet& PluginSet::instance() {
    static const PluginSet set;
    return set;
}

PluginSet::PluginSet() {
    for (const char* kind : {"scenes", "forces"}) {
        QDir dir(QStringLiteral(TELAR_TEST_PLUGIN_DIR "/") + QLatin1String(kind));
        for (const QString& f : dir.entryList({QStringLiteral("*.so")}, QDir::Files)) {
            auto loader = std::make_unique<QPluginLoader>(dir.filePath(f));
            QObject* o = loader->instance();
            if (!o) {
                failures_ << f + QStringLiteral(": ") + loader->errorString();
                continue;
            }
            if (auto* s = qobject_cast<ScenePlugin*>(o))
                scenes_[s->id()] = s;
            else if (auto* fp = qobject_cast<ForcePlugin*>(o))
                forces_[fp->id()] = fp;
            else
                failures_ << f + QStringLiteral(": not a Telar plugin");
            loaders_.push_back(std::move(loader));
        }
    }
}

const ScenePlugin* PluginSet::scene(const QString& id) const {
    auto it = scenes_.find(id);
    return it == scenes_.end() ? nullptr : it->second;
}

const ForcePlugin* PluginSet::force(const QString& id) const {
    auto it = forces_.find(id);
    return it == forces_.end() ? nullptr : it->second;
}

SceneRun::SceneRun(const QString& sceneId, const ParamValues& overrides,
                   std::optional<SimulationSettings> sim) {
    const PluginSet& plugins = PluginSet::instance();
    const ScenePlugin* scene = plugins.scene(sceneId);
    if (!scene)
        throw std::runtime_error("no scene plugin '" + sceneId.toStdString() + "'");
    if (auto err = scene->schema().validateAll(overrides, &values_, QStringLiteral("scene.")))
        throw std::runtime_error(err->toStdString());
    sim_ = sim.value_or(scene->defaultSimulation());
    inst_ = scene->build(values_);
    auto integrator = physics::makeIntegrator(sim_.integrator.toStdString());
    if (!integrator)
        throw std::runtime_error("unknown integrator " + sim_.integrator.toStdString());
    inst_.world->setIntegrator(std::move(integrator));
    int index = 0;
    for (const ForceRef& ref : scene->defaultForces()) {
        const ForcePlugin* fp = plugins.force(ref.id);
        if (!fp)
            throw std::runtime_error("no force plugin '" + ref.id.toStdString() + "'");
        ParamValues fv;
        if (auto err =
                fp->schema().validateAll(ref.values, &fv, QStringLiteral("forces[%1].").arg(index)))
            throw std::runtime_error(err->toStdString());
        auto force = fp->create(fv, sim_.seed * 1000003ull + static_cast<quint64>(index));
        force->setActive(ref.enabled);
        inst_.world->addForce(std::move(force));
        ++index;
    }
    inst_.world->finalize();
}

bool SceneRun::step() {
    if (issue_)
        return false;
    physics::World& w = *inst_.world;
    if (inst_.controller)
        inst_.controller->update(w, w.time(), sim_.dt);
    const double h = sim_.dt / sim_.substeps;
    for (int k = 0; k < sim_.substeps; ++k) {
        issue_ = w.step(h);
        ++physicsSteps_;
        if (issue_)
            return false;
    }
    return true;
}

bool SceneRun::advanceTo(double t) {
    while (time() < t - 1e-9)
        if (!step())
            return false;
    return true;
}

void SceneRun::action(const QString& id, bool on) {
    if (inst_.controller)
        inst_.controller->action(*inst_.world, id, on);
}

physics::Vec3 SceneRun::at(int c, int i, int j) const {
    return inst_.world->state().x[cloth(c).global(i, j)];
}

physics::Vec3 SceneRun::columnMean(int c, int i) const {
    physics::Vec3 m = physics::Vec3::Zero();
    for (int j = 0; j < cloth(c).height; ++j)
        m += at(c, i, j);
    return m / cloth(c).height;
}

} // namespace telar::test
