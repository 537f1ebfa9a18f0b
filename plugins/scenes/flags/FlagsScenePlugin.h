#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// The seed's §5.1.2 "Varias banderas": five flags that look different but share the
/// same physics, on five poles in a row. One wind blows on all of them, but each flag
/// has its own gust schedule (physics::WindForce draws one per cloth), so they move
/// independently. "toggle-wind" switches the wind on and off.
class FlagsScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "flags.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    static constexpr int kMaxFlags = 5;

    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar
