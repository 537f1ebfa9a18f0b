#pragma once
#include "plugin/ForcePlugin.h"

#include <QObject>

class TestWindPlugin : public QObject, public telar::ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "testwind.json")
    Q_INTERFACES(telar::ForcePlugin)

public:
    QString id() const override { return QStringLiteral("test-wind"); }
    QString name() const override { return QStringLiteral("Test wind"); }
    telar::ParamSchema schema() const override;
    std::unique_ptr<telar::physics::Force> create(const telar::ParamValues& values,
                                                  quint64 seed) const override;
};
