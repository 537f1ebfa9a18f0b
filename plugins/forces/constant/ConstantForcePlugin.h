#pragma once
#include "sdk/ForcePlugin.h"

namespace telar {

/// Constant force: The same force on every particle, the seed's FuerzaExterna (§3.7.2).
class ConstantForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "constant.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    ParamSchema schema() const override;
    bool create(const ParamValues& values, quint64 seed, ForceSink& out) const override;
};

} // namespace telar
