#pragma once
#include "plugin/ForcePlugin.h"

namespace telar {

/// Gravity: Uniform gravitational acceleration, f = m g (seed §2.5).
class GravityForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "gravity.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    QString id() const override { return QStringLiteral("gravity"); }
    QString name() const override;
    QString description() const override;
    ParamSchema schema() const override;
    std::unique_ptr<physics::Force> create(const ParamValues& values, quint64 seed) const override;
};

} // namespace telar
