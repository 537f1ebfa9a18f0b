#pragma once
// telar-cli sweep --plot PNG: a measured quantity against one varied key, one line per value
// of a second, drawn with Qt Charts off-screen.
#include "SweepRuns.h"
#include "SweepSpec.h"

namespace telar::cli {

struct PlotOptions {
    QString png;
    QString quantity;  ///< y: a number of the run summary (quantity())
    QString xKey;      ///< x: a varied key (default: the first)
    QString seriesKey; ///< one line per value (default: the second varied key, if any)
};

/// Fills the default keys and checks them against the spec's axes (SpecError naming the
/// option and the keys that would do).
void checkPlotOptions(const SweepSpec& spec, PlotOptions* o);

/// Draws the done runs and writes the PNG (IoError when it cannot be written, SpecError when
/// no run reports the quantity). A vector value is plotted by its length.
void plotSweep(const std::vector<RunRecord>& runs, const SweepSpec& spec, const PlotOptions& o);

} // namespace telar::cli
