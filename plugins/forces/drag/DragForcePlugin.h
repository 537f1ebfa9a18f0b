#pragma once
#include "sdk/ForcePlugin.h"

namespace telar {

/// Air drag: Linear drag against the motion of every particle, the seed's rozamiento (§3.4).
class DragForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "drag.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    ParamSchema schema() const override;
    bool create(const ParamValues& values, quint64 seed, ForceSink& out) const override;
};

} // namespace telar
