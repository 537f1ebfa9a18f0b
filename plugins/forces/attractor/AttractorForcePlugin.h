#pragma once
#include "plugin/ForcePlugin.h"

namespace telar {

/// Attractor: A point that pulls (or pushes) particles, the seed's Atraccion.
class AttractorForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "attractor.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    QString id() const override { return QStringLiteral("attractor"); }
    QString name() const override;
    QString description() const override;
    ParamSchema schema() const override;
    std::unique_ptr<physics::Force> create(const ParamValues& values, quint64 seed) const override;
};

} // namespace telar
