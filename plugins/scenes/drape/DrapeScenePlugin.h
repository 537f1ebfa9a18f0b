#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// Cusick's drape test (1968; ISO 9073-9), as core/physics/Drape measures it (`telar-cli
/// measure drape`): a square grid of a fabric cut to a disc (the cells whose centre lies
/// inside) is held flat on a smaller pedestal disc (its particles within the pedestal's
/// radius pinned, as the instrument's two clamping discs hold it) and drapes round it into
/// folds, the nodes; its shadow on the plane below gives the drape coefficient.
class DrapeScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "drape.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar
