#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// The seed's §5.2 "Caída de una tela sobre esferas": a cloth released flat falls under
/// gravity onto fixed spheres placed at different heights, collides with them (§3.5) and
/// drapes over them down to the floor.
class DropScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "drop.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    static constexpr int kSpheres = 3;

    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar
