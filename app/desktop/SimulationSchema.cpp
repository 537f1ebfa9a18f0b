#include "SimulationSchema.h"

#include "scene/SimulationSchema.h"

namespace telar::desktop {

namespace {
// The GUI thread's copy of core's description (forms keep pointers into it); made again in
// the new language by retranslateSimulationSchema().
ParamSchema& schemaStorage() {
    static ParamSchema schema = makeSimulationSchema();
    return schema;
}
} // namespace

const ParamSchema& simulationSchema() {
    return schemaStorage();
}

void retranslateSimulationSchema() {
    schemaStorage() = makeSimulationSchema();
}

} // namespace telar::desktop
