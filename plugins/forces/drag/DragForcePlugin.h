#pragma once
#include "plugin/ForcePlugin.h"

namespace telar {

/// Air drag: Linear drag against the motion of every particle, the seed's rozamiento (§3.4).
class DragForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "drag.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    QString id() const override { return QStringLiteral("drag"); }
    QString name() const override;
    QString description() const override;
    ParamSchema schema() const override;
    std::unique_ptr<physics::Force> create(const ParamValues& values, quint64 seed) const override;
};

} // namespace telar
