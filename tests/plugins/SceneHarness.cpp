#include "SceneHarness.h"

#include <QDir>
#include <QPluginLoader>

#include <map>

namespace telar::test {

struct SceneHarness::Loaded {
    std::unique_ptr<QPluginLoader> loader;
};

namespace {
std::map<QString, const ForcePlugin*>& forcePlugins() {
    static std::map<QString, const ForcePlugin*> m;
    return m;
}
} // namespace

SceneHarness::SceneHarness(const QString& sceneId) {
    const QDir root(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    for (const QString& kind : {QStringLiteral("scenes"), QStringLiteral("forces")}) {
        const QDir dir(root.filePath(kind));
        for (const QString& f : dir.entryList(QDir::Files)) {
            auto l = std::make_unique<Loaded>();
            l->loader = std::make_unique<QPluginLoader>(dir.filePath(f));
            QObject* o = l->loader->instance();
            if (!o)
                continue;
            if (auto* s = qobject_cast<ScenePlugin*>(o); s && s->id() == sceneId)
                scene_ = s;
            if (auto* fp = qobject_cast<ForcePlugin*>(o))
                forcePlugins()[fp->id()] = fp;
            loaded_.push_back(std::move(l));
        }
    }
    if (!scene_)
        error_ = QStringLiteral("scene plugin '%1' not found in %2").arg(sceneId, root.path());
}

SceneHarness::~SceneHarness() {
    inst_ = {}; // the world's forces and controller come from the plugins: free them first
}

bool SceneHarness::build(const ParamValues& values) {
    if (!scene_)
        return false;
    ParamValues full = scene_->schema().defaults();
    for (auto it = values.begin(); it != values.end(); ++it)
        full[it.key()] = it.value();
    ParamValues checked;
    if (auto e = scene_->schema().validateAll(full, &checked, QStringLiteral("scene."))) {
        error_ = *e;
        return false;
    }
    try {
        inst_ = scene_->build(checked);
    } catch (const std::exception& e) {
        error_ = QString::fromUtf8(e.what());
        return false;
    }
    sim_ = scene_->defaultSimulation();
    int index = 0;
    for (const ForceRef& r : scene_->defaultForces()) {
        auto it = forcePlugins().find(r.id);
        if (it == forcePlugins().end()) {
            error_ = QStringLiteral("force plugin '%1' not found").arg(r.id);
            return false;
        }
        ParamValues fv;
        QStringList unknown;
        if (auto e = it->second->schema().validateAll(
                r.values, &fv, QStringLiteral("forces[%1].").arg(index), &unknown)) {
            error_ = *e;
            return false;
        }
        if (!unknown.isEmpty()) {
            error_ = QStringLiteral("forces[%1] (%2): unknown keys %3")
                         .arg(index)
                         .arg(r.id, unknown.join(QStringLiteral(", ")));
            return false;
        }
        auto f = it->second->create(fv, sim_.seed * 1000003ull + static_cast<quint64>(index));
        f->setActive(r.enabled);
        inst_.world->addForce(std::move(f));
        ++index;
    }
    inst_.world->setIntegrator(physics::makeIntegrator(sim_.integrator.toStdString()));
    return true;
}

void SceneHarness::action(const QString& id, bool on) {
    if (inst_.controller)
        inst_.controller->action(*inst_.world, id, on);
}

std::optional<physics::HealthIssue> SceneHarness::step() {
    physics::World& w = *inst_.world;
    if (inst_.controller)
        inst_.controller->update(w, w.time(), sim_.dt);
    const double h = sim_.dt / sim_.substeps;
    for (int k = 0; k < sim_.substeps; ++k)
        if (auto bad = w.step(h))
            return bad;
    return std::nullopt;
}

std::optional<physics::HealthIssue> SceneHarness::runUntil(double t) {
    while (time() < t - 1e-9)
        if (auto bad = step())
            return bad;
    return std::nullopt;
}

physics::Vec3 clothCentroid(const physics::World& w, int c) {
    const physics::Cloth& cl = w.cloths()[static_cast<std::size_t>(c)];
    physics::Vec3 sum = physics::Vec3::Zero();
    for (physics::Index k = 0; k < cl.count(); ++k)
        sum += w.state().x[cl.first + k];
    return sum / cl.count();
}

} // namespace telar::test
