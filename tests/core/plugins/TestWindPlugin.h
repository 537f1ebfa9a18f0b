#pragma once
#include "sdk/ForcePlugin.h"

#include <QObject>

class TestWindPlugin : public QObject, public telar::ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "testwind.json")
    Q_INTERFACES(telar::ForcePlugin)

public:
    telar::ParamSchema schema() const override;
    bool create(const telar::ParamValues& values, quint64 seed,
                telar::ForceSink& out) const override;
};
