#pragma once
// telar-cli sweep --plot PNG: a measured quantity against one varied key, one line per value
// of a second, drawn with Qt Charts off-screen. The drawing is done by telar-sweep-plot, a
// helper beside telar-cli, so that telar-cli itself (started once per run of a sweep) loads
// no GUI library: Qt Gui, Widgets and Charts cost some 30 ms of start-up per process.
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

/// Runs telar-sweep-plot on DIR/results.json (SpecError or IoError with its message).
void runPlotHelper(const QString& dir, const PlotOptions& o);

/// (telar-sweep-plot) Draws the done runs and writes the PNG (IoError when it cannot be
/// written, SpecError when no run reports the quantity). A vector is plotted by its length.
void plotSweep(const std::vector<RunRecord>& runs, const PlotOptions& o);
/// (telar-sweep-plot) The records of a results.json.
std::vector<RunRecord> readResults(const QString& resultsJson);

} // namespace telar::cli
