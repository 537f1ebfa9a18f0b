#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// The seed's §5.4 "Telón": a stage curtain in two halves, the second a copy of the first
/// turned 180° about the vertical axis. Each half is pinned at five top particles placed
/// closer together than the cloth's rest length, so that it hangs gathered in folds; the
/// "open" and "close" keys move the pins (TheatreController). The velvet is heavy and the
/// medium's drag high, for the slow, noble motion the seed asks for.
class TheatreScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "theatre.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar
