#include "SceneHarness.h"

#include <stdexcept>

namespace telar::test {

const PluginRegistry& plugins() {
    static const PluginRegistry* reg = [] {
        auto* r = new PluginRegistry; // lives to the end: plugins are never unloaded mid-test
        r->scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
        return r;
    }();
    return *reg;
}

SceneRun::SceneRun(const QString& sceneId, const ParamValues& overrides,
                   std::optional<SimulationSettings> sim)
    : runner_(std::make_unique<Runner>(plugins())) {
    Result<SceneDescription> made = makeDefaultDescription(plugins(), sceneId);
    if (!made)
        throw std::invalid_argument(made.error().toStdString());
    SceneDescription& d = made.value();
    QString error;
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        d.values[it.key()] = it.value();
    if (sim)
        d.simulation = *sim;
    if (!validateDescription(plugins(), &d).into(&error) || !runner_->load(d).into(&error))
        throw std::invalid_argument(error.toStdString());
}

bool SceneRun::step() {
    if (runner_->step())
        return false;
    physicsSteps_ += static_cast<std::uint64_t>(std::max(1, simulation().substeps));
    return true;
}

bool SceneRun::advanceTo(double t) {
    while (time() < t - 1e-9)
        if (!step())
            return false;
    return true;
}

void SceneRun::action(const QString& id, bool on) {
    QString error;
    if (!runner_->action(id, on).into(&error))
        throw std::invalid_argument(error.toStdString());
}

physics::Vec3 SceneRun::at(int c, int i, int j) const {
    return runner_->world().state().x[cloth(c).global(i, j)];
}

physics::Vec3 SceneRun::columnMean(int c, int i) const {
    physics::Vec3 m = physics::Vec3::Zero();
    for (int j = 0; j < cloth(c).height; ++j)
        m += at(c, i, j);
    return m / cloth(c).height;
}

} // namespace telar::test
