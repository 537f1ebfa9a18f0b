#pragma once
#include "sdk/ForcePlugin.h"

namespace telar {

/// Gravity: Uniform gravitational acceleration, f = m g (seed §2.5).
class GravityForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "gravity.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    ParamSchema schema() const override;
    bool create(const ParamValues& values, quint64 seed, ForceSink& out) const override;
};

} // namespace telar
