#pragma once
// The sweep folder DIR: one folder per run (runs/NNN: scene.telar, run.json, summary.json,
// log.txt, status.json) and results.csv / results.json, one row per run in index order.
#include "ExitCodes.h"
#include "SweepSpec.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <stdexcept>
#include <vector>

namespace telar::cli {

/// A run to be executed: `telar-cli ARGS` in `dir`, its stdout to summary.json and its
/// stderr to log.txt, its exit code and wall time to status.json.
struct RunJob {
    int index = 0;
    QString name;   ///< RunPoint::name()
    QString folder; ///< "runs/007": the folder under DIR
    QString dir;    ///< absolute path of the run folder
    QStringList args;
};

/// What one run left behind, read back from its folder.
struct RunRecord {
    int index = 0;
    QString name, folder;
    std::vector<std::pair<QString, QJsonValue>> values;
    enum class State { Done, Failed, Missing } state = State::Missing;
    int exitCode = -1;        ///< -1 when the run left no status (killed, cancelled, never run)
    double wallSeconds = 0.0; ///< the whole `telar-cli run` process
    QString reason;           ///< why it failed, beyond the exit code (scheduler state)
    QString lastLogLine;      ///< the last non-empty line of log.txt
    QJsonObject summary;      ///< the `run --json` summary (also of an unhealthy run)
};

/// Folder name of run `index` among `count` runs: "runs/007".
QString runFolder(int index, int count);

/// Writes every run's scene.telar and run.json (the arguments of its `telar-cli run`).
/// Returns the jobs still to run: no status.json with exit code 0, or a scene or arguments
/// that differ from the earlier call's. `scenes[i]` is run i's scene file content.
std::vector<RunJob> prepareRuns(const QString& dir, const SweepSpec& spec,
                                const std::vector<RunPoint>& points,
                                const std::vector<QByteArray>& scenes);

/// Reads status.json / summary.json / log.txt of every run.
std::vector<RunRecord> collectRuns(const QString& dir, const std::vector<RunPoint>& points);

/// Writes status.json of a finished run: {"exitCode", "wallSeconds"}; the summary is
/// kept (summary.json) when the run printed one.
void finishRun(const RunJob& job, int exitCode, double wallSeconds);

/// results.json (every record) and results.csv (index, name, the varied keys, state,
/// exit code, wall seconds, then every number of the summary, flattened as in quantity()).
void writeResults(const QString& dir, const SweepSpec& spec, const std::vector<RunRecord>& recs);

/// A number reported by a run: a dotted path into its summary ("highestY",
/// "cloths.0.centroid.1"); nullopt when the run has none. (Measurements of a fabric, once
/// they exist, join here as "measure.<name>".)
std::optional<double> quantity(const RunRecord& r, const QString& name);
/// The numbers of a summary, flattened to dotted paths, in a stable order.
std::vector<std::pair<QString, QJsonValue>> flatten(const QJsonObject& summary);

/// Writes `bytes` atomically (IoError on failure), synced to disk.
void writeFile(const QString& path, const QByteArray& bytes);
/// Writes `bytes` atomically (a temporary file renamed over `path`; IoError on failure)
/// without waiting for the disk: for a run folder's files, which a crash at worst leaves
/// to be written again by the next call (an fsync costs milliseconds, and a sweep writes
/// three files per run).
void writeRunFile(const QString& path, const QByteArray& bytes);

} // namespace telar::cli
