// The Slurm executor: one job array per call; its tasks claim the runs one by one.
#include "SweepExecutor.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QThread>

#include <chrono>

#include <algorithm>
#include <iostream>
#include <map>
#include <numeric>
#include <set>

namespace telar::cli {

namespace {

struct Output {
    bool started = false;
    int code = -1;
    QString out, err;
};

Output command(const QString& program, const QStringList& args, int timeoutMs = 60000) {
    QProcess p;
    p.setStandardInputFile(QProcess::nullDevice());
    p.start(program, args);
    Output o;
    if (!p.waitForStarted(timeoutMs))
        return o;
    o.started = true;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        o.err = QStringLiteral("timed out after %1 s").arg(timeoutMs / 1000);
        return o;
    }
    o.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    o.out = QString::fromUtf8(p.readAllStandardOutput());
    o.err = QString::fromUtf8(p.readAllStandardError()).trimmed();
    return o;
}

/// POSIX shell quoting: 'it'\''s'.
QString shellQuote(const QString& s) {
    QString q = s;
    q.replace(QLatin1Char('\''), QStringLiteral("'\\''"));
    return QLatin1Char('\'') + q + QLatin1Char('\'');
}

QString jobsFile(const QString& dir) {
    return QDir(dir).absoluteFilePath(QStringLiteral("slurm/jobs"));
}

/// The claims of job JOB: the file claims-JOB/N holds the id of the task that took run N.
QString claimsDir(const QString& slurmDir, const QString& jobId) {
    return slurmDir + QStringLiteral("/claims-") + jobId;
}

} // namespace

QByteArray slurmTaskScript(const QString& slurmDir, const std::vector<RunJob>& jobs,
                           const QString& program) {
    // Between two runs the script starts no process but the run's own (on a loaded node a
    // process costs milliseconds): the claim is a noclobber (O_EXCL) redirection, the clock
    // is $EPOCHREALTIME, the status one printf.
    QString s = QStringLiteral(
                    "#!/bin/bash\n"
                    "# Written by telar-cli sweep. Every array task of the job takes the next run\n"
                    "# no task has claimed (the claim file is created with O_EXCL, on a shared\n"
                    "# folder too, and names its task), does it, and goes on until none is left:\n"
                    "# the scheduler starts the tasks once, and a slow run holds up only its own\n"
                    "# task.\n"
                    "set -u -C\n"
                    "job=${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-0}}\n"
                    "task=${job}_${SLURM_ARRAY_TASK_ID:-0}\n"
                    "claims=%1/claims-$job\n"
                    "[ -d \"$claims\" ] || mkdir -p \"$claims\" || exit 4\n"
                    "rc=0\n"
                    "# t: microseconds since the epoch.\n"
                    "now() { if [ -n \"${EPOCHREALTIME:-}\" ]; then t=${EPOCHREALTIME//[!0-9]/}; "
                    "else t=$(date +%s%N); t=${t%???}; fi; }\n"
                    "run_one() {\n"
                    "    local run=$1 start ms code\n"
                    "    shift\n"
                    "    cd \"$run\" || return 4\n"
                    "    now; start=$t\n"
                    "    %2 \"$@\" >| summary.json 2>| log.txt\n"
                    "    code=$?\n"
                    "    now; ms=$(( (t - start) / 1000 ))\n"
                    "    [ -s summary.json ] || rm -f summary.json\n"
                    "    printf '{\"exitCode\":%d,\"wallSeconds\":%d.%03d,\"host\":\"%s\"}\\n' "
                    "\"$code\" $(( ms / 1000 )) $(( ms % 1000 )) \"${HOSTNAME:-}\" >| status.json\n"
                    "    return \"$code\"\n"
                    "}\n"
                    "# claim N DIR ARGS...: run N, unless another task has claimed it.\n"
                    "claim() {\n"
                    "    { echo \"$task\" > \"$claims/$1\"; } 2>/dev/null || return 0\n"
                    "    shift\n"
                    "    run_one \"$@\" || rc=$?\n"
                    "}\n")
                    .arg(shellQuote(slurmDir), shellQuote(program));
    for (const RunJob& j : jobs) {
        QStringList args;
        for (const QString& a : j.args)
            args << shellQuote(a);
        s += QStringLiteral("claim %1 %2 %3\n")
                 .arg(QString::number(j.index), shellQuote(j.dir), args.join(QLatin1Char(' ')));
    }
    s += QStringLiteral("exit \"$rc\"\n");
    return s.toUtf8();
}

namespace {

/// CPUs of the partition (or of the default one), as sinfo counts them; 0 when unknown.
int partitionCpus(const QString& partition) {
    QStringList args{QStringLiteral("-h"), QStringLiteral("-o"), QStringLiteral("%C")};
    if (!partition.isEmpty())
        args << QStringLiteral("-p") << partition;
    const Output o = command(QStringLiteral("sinfo"), args, 10000);
    if (!o.started || o.code != 0)
        return 0;
    int total = 0;
    // "allocated/idle/other/total", one line per partition
    for (const QString& line : o.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        total += line.trimmed().section(QLatin1Char('/'), 3, 3).toInt();
    return total;
}

/// scontrol show job ID: one record per array task, "Key=Value" words.
std::map<int, std::map<QString, QString>> taskRecords(const QString& jobId) {
    std::map<int, std::map<QString, QString>> out;
    const Output o =
        command(QStringLiteral("scontrol"), {QStringLiteral("show"), QStringLiteral("job"), jobId});
    if (!o.started || o.code != 0)
        return out;
    static const QRegularExpression word(QStringLiteral("(\\w+)=(\\S*)"));
    for (const QString& rec : o.out.split(QRegularExpression(QStringLiteral("\\n\\s*\\n")))) {
        std::map<QString, QString> kv;
        for (auto it = word.globalMatch(rec); it.hasNext();) {
            const auto m = it.next();
            kv.emplace(m.captured(1), m.captured(2));
        }
        bool ok = false;
        const int task = kv[QStringLiteral("ArrayTaskId")].toInt(&ok);
        if (ok)
            out[task] = kv;
    }
    return out;
}

} // namespace

QString arrayRanges(std::vector<int> indices) {
    std::sort(indices.begin(), indices.end());
    QStringList parts;
    for (std::size_t i = 0; i < indices.size();) {
        std::size_t j = i;
        while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1)
            ++j;
        parts << (j == i ? QString::number(indices[i])
                         : QStringLiteral("%1-%2").arg(indices[i]).arg(indices[j]));
        i = j + 1;
    }
    return parts.join(QLatin1Char(','));
}

int autoRunsPerTask(int runs, int cpus, int cpusPerTask) {
    if (runs <= 0 || cpus <= 0)
        return 1;
    const int slots = std::max(1, cpus / std::max(1, cpusPerTask));
    return std::max(1, (runs + slots - 1) / slots);
}

void checkNoEarlierJob(const QString& dir) {
    QFile f(jobsFile(dir));
    if (!f.open(QIODevice::ReadOnly))
        return;
    QStringList ids;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (!line.trimmed().isEmpty())
            ids << QString::fromUtf8(line.trimmed());
    if (ids.isEmpty())
        return;
    const Output o = command(QStringLiteral("squeue"),
                             {QStringLiteral("-h"), QStringLiteral("-o"), QStringLiteral("%F"),
                              QStringLiteral("-j"), ids.join(QLatin1Char(','))});
    if (!o.started)
        throw SchedulerError("squeue not found on PATH (is Slurm installed here?)");
    // A job the controller has forgotten makes squeue fail: then nothing is left of it.
    if (o.code != 0)
        return;
    const QString active = o.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts).value(0).trimmed();
    if (!active.isEmpty())
        throw SchedulerError(QStringLiteral("job %1, submitted for %2 by an earlier call, is still "
                                            "queued or running: wait for it or scancel %1")
                                 .arg(active, dir)
                                 .toStdString());
}

std::vector<std::pair<int, QString>> runSlurm(const QString& dir, const std::vector<RunJob>& jobs,
                                              const SlurmOptions& o, SweepProgress& progress) {
    std::vector<std::pair<int, QString>> verdicts;
    if (jobs.empty())
        return verdicts;
    const QString slurmDir = QDir(dir).absoluteFilePath(QStringLiteral("slurm"));
    if (!QDir().mkpath(slurmDir))
        throw IoError((slurmDir + QStringLiteral(": cannot create the folder")).toStdString());
    const int runs = int(jobs.size());
    const int perTask = o.runsPerTask > 0
                            ? o.runsPerTask
                            : autoRunsPerTask(runs, partitionCpus(o.partition), o.cpusPerTask);
    const int tasks = (runs + perTask - 1) / perTask;
    // The claims of earlier jobs (none is still running: checkNoEarlierJob) say nothing now.
    for (const QFileInfo& fi : QDir(slurmDir).entryInfoList({QStringLiteral("claims-*")},
                                                            QDir::Dirs | QDir::NoDotAndDotDot))
        QDir(fi.absoluteFilePath()).removeRecursively();
    const QString script = slurmDir + QStringLiteral("/task.sh");
    writeFile(script, slurmTaskScript(slurmDir, jobs, o.program));
    QFile::setPermissions(script, QFile::permissions(script) | QFile::ExeOwner);

    std::vector<int> taskIds(std::size_t(tasks), 0);
    std::iota(taskIds.begin(), taskIds.end(), 0);
    // The scheduler's own log of a task (%a: the array task id); copied beside the run's log
    // when the task left no status of its own.
    QStringList args{QStringLiteral("--parsable"),
                     QStringLiteral("--job-name=telar-sweep"),
                     QStringLiteral("--array=") + arrayRanges(taskIds),
                     QStringLiteral("--output=") + slurmDir + QStringLiteral("/task-%a.out"),
                     QStringLiteral("--chdir=") + QDir(dir).absolutePath(),
                     QStringLiteral("--cpus-per-task=") + QString::number(o.cpusPerTask)};
    if (!o.partition.isEmpty())
        args << QStringLiteral("--partition=") + o.partition;
    if (!o.timeLimit.isEmpty())
        args << QStringLiteral("--time=") + o.timeLimit;
    args << o.extra << script;
    const Output sub = command(QStringLiteral("sbatch"), args);
    if (!sub.started)
        throw SchedulerError("sbatch not found on PATH (is Slurm installed here?)");
    if (sub.code != 0)
        throw SchedulerError(
            ("sbatch refused the job array: " + (sub.err.isEmpty() ? sub.out.trimmed() : sub.err))
                .toStdString());
    const QString jobId = sub.out.trimmed().section(QLatin1Char(';'), 0, 0);
    if (jobId.isEmpty() || !QRegularExpression(QStringLiteral("^\\d+$")).match(jobId).hasMatch())
        throw SchedulerError(("sbatch printed no job id: " + sub.out.trimmed()).toStdString());
    {
        QFile f(jobsFile(dir));
        if (!f.open(QIODevice::Append) || f.write((jobId + QLatin1Char('\n')).toUtf8()) < 0)
            throw IoError((f.fileName() + QStringLiteral(": ") + f.errorString()).toStdString());
    }
    std::cerr << "sweep: submitted job array " << jobId.toStdString() << " (" << tasks
              << (tasks == 1 ? " task" : " tasks") << " for " << runs
              << (runs == 1 ? " run" : " runs") << ", each task takes the next run left)\n";

    // Follow: the status.json files say which runs have ended (read every statusMs, so the
    // sweep ends as soon as its last run does); squeue, asked every pollSeconds, lists the
    // tasks still queued or running (sbatch --wait would back off to 32 s).
    std::set<int> reported;
    static const QRegularExpression codeRe(QStringLiteral("\"exitCode\":(-?\\d+)"));
    static const QRegularExpression wallRe(QStringLiteral("\"wallSeconds\":([0-9.]+)"));
    // The tasks take the runs in order, so the next statuses to come are those of the first
    // runs not reported yet: a quick look reads `window` of them, a full one all.
    const std::size_t window = std::size_t(2 * tasks + 16);
    auto reportFinished = [&](bool full) {
        std::size_t looked = 0;
        for (const RunJob& j : jobs) {
            if (reported.count(j.index))
                continue;
            if (!full && ++looked > window)
                break;
            QFile f(j.dir + QStringLiteral("/status.json"));
            if (!f.open(QIODevice::ReadOnly))
                continue;
            const QString b = QString::fromUtf8(f.readAll());
            const QRegularExpressionMatch mc = codeRe.match(b);
            const QRegularExpressionMatch mw = wallRe.match(b);
            // The task writes it with one write(): until then it is empty.
            if (!mc.hasMatch() || !b.contains(QLatin1Char('}')))
                continue;
            reported.insert(j.index);
            progress.finished(j, mc.captured(1).toInt(),
                              mw.hasMatch() ? mw.captured(1).toDouble() : 0.0);
        }
    };
    int pendingTasks = 0;
    auto activeTasks = [&](bool* gone) {
        const Output q = command(QStringLiteral("squeue"),
                                 {QStringLiteral("-h"), QStringLiteral("-r"), QStringLiteral("-j"),
                                  jobId, QStringLiteral("-o"), QStringLiteral("%T")});
        *gone = false;
        if (!q.started)
            throw SchedulerError("squeue not found on PATH");
        if (q.code != 0) {
            // "Invalid job id": the controller has already forgotten the job.
            *gone = q.err.contains(QLatin1String("Invalid job id"));
            return q.err.isEmpty() ? QStringLiteral("exit code %1").arg(q.code) : q.err;
        }
        int running = 0, pending = 0;
        for (const QString& line : q.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
            if (line.trimmed() == QLatin1String("PENDING"))
                ++pending;
            else
                ++running;
        }
        progress.setActive(running, pending);
        pendingTasks = pending;
        *gone = running + pending == 0;
        return QString();
    };
    const auto pollPeriod = std::chrono::duration<double>(o.pollSeconds);
    auto lastPoll = std::chrono::steady_clock::now() - pollPeriod;
    auto failingSince = std::chrono::steady_clock::time_point{};
    bool failing = false;
    for (;;) {
        const bool full = std::chrono::steady_clock::now() - lastPoll >= pollPeriod;
        reportFinished(full);
        // Every run has its status: the tasks find nothing left to claim and end.
        if (reported.size() == jobs.size())
            break;
        const auto now = std::chrono::steady_clock::now();
        if (now - lastPoll >= pollPeriod) {
            lastPoll = now;
            bool gone = false;
            const QString err = activeTasks(&gone);
            if (gone)
                break;
            // A controller that does not answer is given a minute before the sweep gives up.
            if (!err.isEmpty()) {
                if (!failing)
                    failingSince = now;
                failing = true;
                if (now - failingSince > std::chrono::seconds(60))
                    throw SchedulerError(("squeue fails: " + err).toStdString());
            } else {
                failing = false;
            }
            progress.tick();
        }
        QThread::usleep(static_cast<unsigned long>(o.statusSeconds * 1e6));
    }
    if (reported.size() == jobs.size()) {
        // The tasks end a moment after the last status: wait for them (briefly) so that a
        // second call does not find this job still running. Tasks still queued would only
        // find nothing left to claim: they are cancelled.
        for (int i = 0; i < 40; ++i) {
            bool gone = false;
            if (!activeTasks(&gone).isEmpty() || gone)
                break;
            if (pendingTasks > 0)
                command(QStringLiteral("scancel"), {QStringLiteral("--state=PENDING"), jobId});
            QThread::usleep(50000);
        }
        progress.setActive(0, 0);
        return verdicts;
    }
    // A task that ends writes status.json before it exits: give the shared folder a moment.
    for (int i = 0; i < 20 && reported.size() < jobs.size(); ++i) {
        reportFinished(true);
        if (reported.size() < jobs.size())
            QThread::usleep(100000);
    }
    progress.setActive(0, 0);
    if (reported.size() == jobs.size())
        return verdicts;
    // The runs that left no status: their task was cancelled, timed out, lost its node, was
    // killed before the script could write it; or no task was left to take them. The
    // controller remembers how the tasks ended (MinJobAge).
    const auto records = taskRecords(jobId);
    auto field = [](const std::map<QString, QString>& rec, const char* k) {
        auto f = rec.find(QLatin1String(k));
        return f == rec.end() ? QString() : f->second;
    };
    auto ended = [&](int task) {
        auto it = records.find(task);
        if (it == records.end())
            return QStringLiteral("Slurm no longer knows task %1_%2 (cancelled before it started?)")
                .arg(jobId)
                .arg(task);
        QString why = QStringLiteral("Slurm task %1_%2 ended %3, exit code %4")
                          .arg(jobId)
                          .arg(task)
                          .arg(field(it->second, "JobState"), field(it->second, "ExitCode"));
        const QString reason = field(it->second, "Reason");
        if (!reason.isEmpty() && reason != QLatin1String("None"))
            why += QStringLiteral(" (%1)").arg(reason);
        return why;
    };
    const QString claims = claimsDir(slurmDir, jobId);
    for (const RunJob& j : jobs) {
        if (reported.count(j.index))
            continue;
        QFile c(claims + QStringLiteral("/%1").arg(j.index));
        const QString claimant =
            c.open(QIODevice::ReadOnly) ? QString::fromUtf8(c.readAll()).trimmed() : QString();
        bool ok = false;
        const int task = claimant.section(QLatin1Char('_'), 1, 1).toInt(&ok);
        QString why;
        if (ok) {
            why = ended(task) + QStringLiteral(" while doing it");
            // The scheduler's log of the task, for the report's last line.
            QFile::copy(slurmDir + QStringLiteral("/task-%1.out").arg(task),
                        j.dir + QStringLiteral("/slurm.out"));
        } else {
            QStringList how;
            for (int t = 0; t < tasks; ++t)
                how << ended(t);
            why = QStringLiteral("no task took it: ") + how.join(QStringLiteral("; "));
        }
        verdicts.emplace_back(j.index, why);
        progress.finished(j, -1, 0.0);
    }
    return verdicts;
}

} // namespace telar::cli
