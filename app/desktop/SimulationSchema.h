#pragma once
#include "params/ParamSchema.h"

namespace telar::desktop {

/// The simulation settings as a ParamSchema ("simulation.<key>"), so that the Simulation
/// dock is one more schema-driven form: integrator, dt, substeps, seed.
const ParamSchema& simulationSchema();

} // namespace telar::desktop
