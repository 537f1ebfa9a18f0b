// A build without Qt Charts: --plot says so (before any run).
#include "SweepPlot.h"

namespace telar::cli {
void checkPlotOptions(const SweepSpec&, PlotOptions*) {
    throw SpecError("--plot: this telar-cli was built without Qt Charts (qt6-charts-dev)");
}
void plotSweep(const std::vector<RunRecord>&, const SweepSpec&, const PlotOptions&) {
    throw SpecError("--plot: this telar-cli was built without Qt Charts (qt6-charts-dev)");
}
} // namespace telar::cli
