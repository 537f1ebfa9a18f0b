#pragma once
#include "sdk/ForcePlugin.h"

namespace telar {

/// Attractor: A point that pulls (or pushes) particles, the seed's Atraccion.
class AttractorForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "attractor.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    ParamSchema schema() const override;
    bool create(const ParamValues& values, quint64 seed, ForceSink& out) const override;
};

} // namespace telar
