#pragma once
// An example scene plugin for the Telar SDK (docs/plugin-sdk.md).
#include "sdk/ScenePlugin.h"

namespace telar::examples {

/// A banner hung from a horizontal pole by rings along its top edge (pinned particles of the
/// top row); the action "release" lets the rings of the right half go, so the banner swings
/// down from the left ones. The cloth parameters are the SDK's shared ones (ClothParams.h).
class BannerScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "banner.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar::examples
