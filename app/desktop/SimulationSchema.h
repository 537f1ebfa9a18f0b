#pragma once
#include "params/ParamSchema.h"

namespace telar::desktop {

/// The simulation settings as a ParamSchema ("simulation.<key>"), so that the Simulation
/// dock is one more schema-driven form, with the keys of telar::simulationKeys().
const ParamSchema& simulationSchema();
/// Builds the schema again with the current language (its labels are translated).
/// Only call it from the GUI thread while no pointer into the schema is held.
void retranslateSimulationSchema();

} // namespace telar::desktop
