#pragma once
// Executors of a sweep's runs: a process pool on this machine, or a Slurm job array.
// Either one only runs the jobs; what each run leaves in its folder (SweepRuns.h) is the
// result, so that a second call can resume.
#include "SweepRuns.h"

#include <QString>
#include <QStringList>

#include <chrono>
#include <vector>

namespace telar::cli {

/// Progress on stderr: a bar redrawn in place on a terminal, one line per finished run
/// otherwise (a log file, CI).
class SweepProgress {
public:
    SweepProgress(int total, int alreadyDone, bool terminal);
    void finished(const RunJob& job, int exitCode, double wallSeconds);
    /// Runs in flight (the bar shows them; Slurm reports pending ones apart).
    void setActive(int running, int pending);
    /// Redraws the bar (the elapsed time and estimate move).
    void tick();
    /// Ends the bar's line.
    void done();
    int failed() const { return failed_; }

private:
    void draw();
    int total_, done_, failed_ = 0, running_ = 0, pending_ = 0, finishedHere_ = 0;
    bool terminal_;
    std::chrono::steady_clock::time_point start_;
};

struct LocalOptions {
    int jobs = 1;    ///< processes at a time
    QString program; ///< telar-cli
};

/// Runs the jobs `jobs` at a time; every job ends with status.json in its folder.
void runLocal(const std::vector<RunJob>& jobs, const LocalOptions& o, SweepProgress& progress);

struct SlurmOptions {
    QString program;     ///< telar-cli, at the same path on every node
    QString partition;   ///< --partition (empty: the cluster's default)
    QString timeLimit;   ///< --time, e.g. "10:00" (empty: the partition's default)
    int cpusPerTask = 1; ///< --cpus-per-task (and each run's --threads)
    QStringList extra;   ///< further sbatch arguments, as given
    /// Runs per array task on average: the array has ceil(runs / K) tasks, each of which
    /// takes the next run no task has claimed until none is left (0: one task per CPU slot
    /// of the partition). Slurm recycles a CPU about once a second, so one task per short
    /// run would spend most of the sweep waiting for the scheduler.
    int runsPerTask = 0;
    double pollSeconds = 0.5;    ///< squeue: which tasks are still queued or running
    double statusSeconds = 0.05; ///< the runs' status.json files: which runs have ended
};

/// Failure of the scheduler itself (sbatch refused, squeue missing): the message says why.
struct SchedulerError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Writes DIR/slurm/task.sh (every array task claims the next run no task has taken, does
/// it, and goes on until none is left), submits it with sbatch --array, follows the runs'
/// status files and the tasks with squeue until every run has ended or no task is left, and
/// then asks scontrol how the tasks ended. Returns the scheduler's word per run index for the
/// runs that left no status ("Slurm task 12_1 ended CANCELLED, exit code 0:15 while doing
/// it", or "no task took it: ...").
std::vector<std::pair<int, QString>> runSlurm(const QString& dir, const std::vector<RunJob>& jobs,
                                              const SlurmOptions& o, SweepProgress& progress);

/// The array task script for `jobs`: each task (SLURM_ARRAY_JOB_ID, SLURM_ARRAY_TASK_ID)
/// claims run N by creating the file SLURMDIR/claims-JOB/N (O_EXCL) with its own id
/// ("JOB_TASK") in it, runs `PROGRAM ARGS` in the run's folder (stdout to summary.json,
/// stderr to log.txt) and writes its status.json in one write; runs another task claimed
/// are skipped. The script exits with the last failed run's exit code (0: all succeeded).
QByteArray slurmTaskScript(const QString& slurmDir, const std::vector<RunJob>& jobs,
                           const QString& program);

/// Refuses (SchedulerError) when a job submitted by an earlier call on DIR is still queued
/// or running: submitting its runs again would run them twice.
void checkNoEarlierJob(const QString& dir);

/// "0-3,7,9-12" for sbatch --array.
QString arrayRanges(std::vector<int> indices);

/// Runs per array task for `runs` runs on a partition of `cpus` CPUs (0: unknown) with
/// `cpusPerTask` each: one task per task slot (a second wave would wait for the
/// scheduler's next pass), at least 1 run per task.
int autoRunsPerTask(int runs, int cpus, int cpusPerTask);

} // namespace telar::cli
