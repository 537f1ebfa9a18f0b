#pragma once
// The sweep spec (telar-cli sweep SPEC.json): which scene, what to vary, how long, what to
// collect; and its expansion into one RunPoint per point of the grid.
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <stdexcept>
#include <vector>

namespace telar::cli {

/// A spec that cannot be used; the message names the file and the JSON path.
struct SpecError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// One varied key and its values, as given (numbers, [x,y,z] lists, strings, booleans).
struct SweepAxis {
    QString key; ///< a `run --set` key: "scene.columns", "force.2.velocity", "simulation.dt"
    std::vector<QJsonValue> values;
};

struct SweepSpec {
    QString scene;         ///< scene id, or a .telar file (absolute after parse)
    double duration = 5.0; ///< simulated seconds per run
    int threads = 1;       ///< `run --threads` of each run
    QStringList actions;   ///< `run --action T:ID[:on|off]`, as given
    std::vector<std::pair<QString, QJsonValue>> fixed; ///< "set": the same in every run
    std::vector<SweepAxis> axes; ///< "vary", in key order (the last varies fastest)
    bool record = false;         ///< collect.recording: each run writes run.telarrec
    double fps = 30.0;           ///< collect.fps, frames per second of the recording
};

/// One run of the grid: its index (the row, the folder and the Slurm task id) and values.
struct RunPoint {
    int index = 0;
    std::vector<std::pair<QString, QJsonValue>> values; ///< one per axis, in axis order
    /// "force.2.velocity=6,0,0 scene.columns=20" (what failure reports call the run).
    QString name() const;
};

/// Reads a spec from JSON; `file` is for messages and resolves a relative scene file.
SweepSpec parseSweepSpec(const QJsonObject& o, const QString& file);
/// Reads SPEC.json (SpecError on a missing file, bad JSON or a bad field).
SweepSpec readSweepSpec(const QString& path);
/// Every combination of the axes' values (first axis slowest); one empty run without axes.
std::vector<RunPoint> expandGrid(const SweepSpec& spec);
/// A spec value as `--set` text: 6 → "6", [6,0,0] → "6,0,0", true → "true".
QString valueText(const QJsonValue& v);

} // namespace telar::cli
