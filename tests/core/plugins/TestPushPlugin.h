#pragma once
// Two force plugins for the core tests: a constant push (per unit mass) and seeded wind.
#include "plugin/ForcePlugin.h"

#include <QObject>

class TestPushPlugin : public QObject, public telar::ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "testpush.json")
    Q_INTERFACES(telar::ForcePlugin)

public:
    QString id() const override { return QStringLiteral("test-push"); }
    QString name() const override { return QStringLiteral("Test push"); }
    telar::ParamSchema schema() const override;
    std::unique_ptr<telar::physics::Force> create(const telar::ParamValues& values,
                                                  quint64 seed) const override;
};
