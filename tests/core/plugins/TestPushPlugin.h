#pragma once
// Two force plugins for the core tests: a constant push (per unit mass) and seeded wind.
#include "sdk/ForcePlugin.h"

#include <QObject>

class TestPushPlugin : public QObject, public telar::ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "testpush.json")
    Q_INTERFACES(telar::ForcePlugin)

public:
    telar::ParamSchema schema() const override;
    bool create(const telar::ParamValues& values, quint64 seed,
                telar::ForceSink& out) const override;
};
