#pragma once
#include "sdk/ForcePlugin.h"

namespace telar {

/// The study's energies (seed §2) as an internal-force model: a force plugin with
/// "clothModel": true, which the host adds for every cloth built with the model "energies"
/// (FabricClothOptions::model, the scenes' `fabricModel`). Its field reads each cloth's
/// fabric and rest geometry from ForceInput::materials; the cloth has no springs of its own.
class EnergiesForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "energies.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    ParamSchema schema() const override;
    bool create(const ParamValues& values, quint64 seed, ForceSink& out) const override;
};

} // namespace telar
