#pragma once
#include "plugin/ForcePlugin.h"

namespace telar {

/// Constant force: The same force on every particle, the seed's FuerzaExterna (§3.7.2).
class ConstantForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "constant.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    QString id() const override { return QStringLiteral("constant"); }
    QString name() const override;
    QString description() const override;
    ParamSchema schema() const override;
    std::unique_ptr<physics::Force> create(const ParamValues& values, quint64 seed) const override;
};

} // namespace telar
