#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// The seed's §5.5 "Escena artística": horizontal poles in the air above a white floor
/// of finite size (a tatami) with nothing beneath it; dozens of narrow strips with icons
/// hang from the poles. Each press of "release" lets the next strips go; the wind carries
/// them down onto the floor, drags them across it (the wind is stronger than the floor's
/// friction) and over its edge, and they fall into the void.
class StripsScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "strips.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;

    /// Number of icon textures embedded (":/scenes/strips/icons/icon00.png" …).
    static constexpr int kIconCount = 12;
};

} // namespace telar
