#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// The seed's §5.3 "Colisión de una esfera con una cortina": a curtain hung by several of
/// its top particles from a rail, moved by a gentle wind, and a rigid sphere under gravity
/// and air drag that the user steers with the keyboard (forward, back, sideways, up) to
/// hit the curtain and dent it. The sphere is a physics::Body: World::addBody gives it a
/// sphere collider that follows it (seed §3.5.2, moving spheres), and the floor catches it.
class CurtainScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "curtain.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar
