#pragma once
// An example force plugin for the Telar SDK (docs/plugin-sdk.md): a field of its own
// (ForceField) over the host's plain particle arrays, with a schema of its own.
#include "sdk/ForcePlugin.h"

namespace telar::examples {

/// The air of a Rankine vortex (Rankine 1858; e.g. Acheson, Elementary Fluid Dynamics, §5.4):
/// about an axis through `center`, the air turns at speed w(r) = maxSpeed · r / R inside the
/// core (r < R, a solid-body rotation) and maxSpeed · R / r outside it, and rises at
/// `updraft` along the axis. Each particle is pulled towards the air's velocity with a linear
/// drag per unit mass, f = m k (w_air − v), so the result does not depend on the grid.
class VortexForcePlugin final : public QObject, public ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "vortex.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    ParamSchema schema() const override;
    bool create(const ParamValues& values, quint64 seed, ForceSink& out) const override;
};

} // namespace telar::examples
