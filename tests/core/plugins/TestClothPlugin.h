#pragma once
// A small, fully known scene for the core tests: one hanging W×H cloth, three actions
// (press, hold, toggle) and a controller that records what it was told.
#include "sdk/ScenePlugin.h"

#include <QObject>

class TestClothPlugin : public QObject, public telar::ScenePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "testcloth.json")
    Q_INTERFACES(telar::ScenePlugin)

public:
    telar::ParamSchema schema() const override;
    QList<telar::SceneAction> actions() const override;
    QList<telar::ForceRef> defaultForces() const override;
    telar::SimulationSettings defaultSimulation() const override;
    bool build(const telar::ParamValues& values, telar::SceneBuilder& b) const override;
};
