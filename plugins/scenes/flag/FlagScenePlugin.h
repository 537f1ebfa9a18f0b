#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// The seed's §5.1 "Bandera": a pole on the ground with a flag pinned at four points of
/// its edge; the wind ramps up to a steady speed and gusts now and then, so the flag
/// sags and recovers. Holding "cut-wind" removes the wind.
class FlagScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "flag.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar
