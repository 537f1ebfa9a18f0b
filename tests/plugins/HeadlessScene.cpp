#include "HeadlessScene.h"

#include "scene/SceneDescription.h"

#include <gtest/gtest.h>

namespace telar::test {

const PluginRegistry& registry() {
    static PluginRegistry* reg = [] {
        auto* r = new PluginRegistry; // never freed: plugin code must outlive every test
        r->scanFolder(QStringLiteral(TELAR_SCENE_TEST_PLUGIN_DIR));
        return r;
    }();
    return *reg;
}

SceneHarness::SceneHarness(const QString& sceneId) : sceneId_(sceneId), runner_(registry()) {
    if (!ok()) {
        error_ = QStringLiteral("scene plugin '%1' not found in %2")
                     .arg(sceneId, QStringLiteral(TELAR_SCENE_TEST_PLUGIN_DIR));
        for (const PluginFailure& f : registry().failures())
            error_ += QStringLiteral("\n  %1: %2").arg(f.file, f.reason);
    }
}

bool SceneHarness::build(const ParamValues& values) {
    SceneDescription d;
    if (!makeDefaultDescription(registry(), sceneId_, &d, &error_))
        return false;
    for (auto it = values.begin(); it != values.end(); ++it)
        d.values[it.key()] = it.value();
    return runner_.load(d, &error_);
}

void SceneHarness::action(const QString& id, bool on) {
    QString err;
    if (!runner_.action(id, on, &err))
        ADD_FAILURE() << err.toStdString();
}

physics::Vec3 clothCentroid(const physics::World& w, int c) {
    const physics::Cloth& cl = w.cloths()[static_cast<std::size_t>(c)];
    physics::Vec3 sum = physics::Vec3::Zero();
    for (physics::Index k = 0; k < cl.count(); ++k)
        sum += w.state().x[cl.first + k];
    return sum / cl.count();
}

} // namespace telar::test
