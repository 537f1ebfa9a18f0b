#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// Peirce's cantilever bending test (1930; ASTM D1388), as core/physics/Cantilever measures
/// it (`telar-cli measure cantilever`): a strip of a fabric lies on a horizontal platform
/// whose edge is the line x = 0, y = 0; its part on the platform is held (every particle
/// there pinned, the edge midway between the last two pinned columns, where the discrete
/// slope is held 0) and the overhang bends down under gravity. At the overhang l = 2c, c the
/// bending length (B / w)^(1/3), its tip lies 41.5° below the edge: the inclined line drawn.
class CantileverScenePlugin final : public QObject, public ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "cantilever.json")
    Q_INTERFACES(telar::ScenePlugin)
public:
    ParamSchema schema() const override;
    QList<SceneAction> actions() const override;
    QList<ForceRef> defaultForces() const override;
    SimulationSettings defaultSimulation() const override;
    bool build(const ParamValues& values, SceneBuilder& b) const override;
};

} // namespace telar
