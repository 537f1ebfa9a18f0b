#pragma once
#include "sdk/ForcePlugin.h"

namespace telar {

/// Wind: Gusty wind acting through the cloth's normals, the seed's FuerzaViento (§3.7.2, §5.1).
class WindForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "wind.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    ParamSchema schema() const override;
    bool create(const ParamValues& values, quint64 seed, ForceSink& out) const override;
};

} // namespace telar
