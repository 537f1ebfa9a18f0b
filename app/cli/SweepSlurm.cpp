// The Slurm executor: one job array per call, one task per run.
#include "SweepExecutor.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QThread>

#include <algorithm>
#include <iostream>
#include <map>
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

/// The task script. Array task T does the runs of group T one after the other; each runs
/// the same `telar-cli run` line as the local executor, with the arguments of its run.json,
/// and writes the same status.json. The task fails when one of its runs failed.
QByteArray taskScript(const std::vector<std::vector<const RunJob*>>& groups,
                      const SlurmOptions& o) {
    QString s =
        QStringLiteral(
            "#!/bin/bash\n"
            "# Written by telar-cli sweep: array task T does the runs of group T.\n"
            "set -u\n"
            "rc=0\n"
            "run_one() {\n"
            "    local run=$1 start end ms code\n"
            "    shift\n"
            "    cd \"$run\" || return 4\n"
            "    start=$(date +%s%N)\n"
            "    %1 \"$@\" > summary.json.part 2> log.txt\n"
            "    code=$?\n"
            "    end=$(date +%s%N)\n"
            "    ms=$(( (end - start) / 1000000 ))\n"
            "    if [ -s summary.json.part ]; then mv -f summary.json.part summary.json; "
            "else rm -f summary.json.part; fi\n"
            "    printf '{\"exitCode\":%d,\"wallSeconds\":%d.%03d,\"host\":\"%s\"}\\n' "
            "\"$code\" $(( ms / 1000 )) $(( ms % 1000 )) \"$(hostname)\" > status.json.part\n"
            "    mv -f status.json.part status.json\n"
            "    return \"$code\"\n"
            "}\n"
            "case \"${SLURM_ARRAY_TASK_ID:-}\" in\n")
            .arg(shellQuote(o.program));
    for (std::size_t t = 0; t < groups.size(); ++t) {
        s += QStringLiteral("%1)\n").arg(t);
        for (const RunJob* j : groups[t]) {
            QStringList args;
            for (const QString& a : j->args)
                args << shellQuote(a);
            s += QStringLiteral("    run_one %1 %2 || rc=$?\n")
                     .arg(shellQuote(j->dir), args.join(QLatin1Char(' ')));
        }
        s += QStringLiteral("    ;;\n");
    }
    s += QStringLiteral(
        "*) echo \"telar-cli sweep: no runs for array task '${SLURM_ARRAY_TASK_ID:-}'\" >&2; "
        "exit 2 ;;\n"
        "esac\n"
        "exit \"$rc\"\n");
    return s.toUtf8();
}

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
    const int perTask =
        o.runsPerTask > 0
            ? o.runsPerTask
            : autoRunsPerTask(int(jobs.size()), partitionCpus(o.partition), o.cpusPerTask);
    std::vector<std::vector<const RunJob*>> groups;
    std::map<int, int> taskOf; // run index -> array task id
    for (const RunJob& j : jobs) {
        if (groups.empty() || int(groups.back().size()) >= perTask)
            groups.emplace_back();
        groups.back().push_back(&j);
        taskOf[j.index] = int(groups.size()) - 1;
    }
    const QString script = slurmDir + QStringLiteral("/task.sh");
    writeFile(script, taskScript(groups, o));
    QFile::setPermissions(script, QFile::permissions(script) | QFile::ExeOwner);

    std::vector<int> indices;
    for (std::size_t t = 0; t < groups.size(); ++t)
        indices.push_back(int(t));
    // The scheduler's own log of a task (%a: the array task id); copied beside the run's log
    // when the task left no status of its own.
    QStringList args{QStringLiteral("--parsable"),
                     QStringLiteral("--job-name=telar-sweep"),
                     QStringLiteral("--array=") + arrayRanges(indices),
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
    std::cerr << "sweep: submitted job array " << jobId.toStdString() << " (" << groups.size()
              << (groups.size() == 1 ? " task" : " tasks") << ", " << perTask
              << (perTask == 1 ? " run" : " runs") << " per task)\n";

    // Follow: squeue lists the tasks still queued or running; status.json files say which
    // have ended. polling squeue answers within pollSeconds (sbatch --wait backs off to 32 s).
    std::set<int> reported;
    auto reportFinished = [&] {
        for (const RunJob& j : jobs) {
            if (reported.count(j.index))
                continue;
            const QString st = j.dir + QStringLiteral("/status.json");
            if (!QFileInfo::exists(st))
                continue;
            QFile f(st);
            if (!f.open(QIODevice::ReadOnly))
                continue;
            const QByteArray b = f.readAll();
            const QRegularExpressionMatch mc =
                QRegularExpression(QStringLiteral("\"exitCode\":(-?\\d+)"))
                    .match(QString::fromUtf8(b));
            const QRegularExpressionMatch mw =
                QRegularExpression(QStringLiteral("\"wallSeconds\":([0-9.]+)"))
                    .match(QString::fromUtf8(b));
            reported.insert(j.index);
            progress.finished(j, mc.hasMatch() ? mc.captured(1).toInt() : -1,
                              mw.hasMatch() ? mw.captured(1).toDouble() : 0.0);
        }
    };
    int missedPolls = 0;
    for (;;) {
        const Output q = command(QStringLiteral("squeue"),
                                 {QStringLiteral("-h"), QStringLiteral("-r"), QStringLiteral("-j"),
                                  jobId, QStringLiteral("-o"), QStringLiteral("%T")});
        reportFinished();
        if (!q.started)
            throw SchedulerError("squeue not found on PATH");
        if (q.code != 0) {
            // "Invalid job id": the controller has already forgotten the job. A controller
            // that does not answer is given a minute before the sweep gives up on it.
            if (q.err.contains(QLatin1String("Invalid job id")))
                break;
            if (++missedPolls * o.pollSeconds > 60)
                throw SchedulerError(("squeue fails: " + q.err).toStdString());
        } else {
            missedPolls = 0;
            int running = 0, pending = 0;
            for (const QString& line : q.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
                if (line.trimmed() == QLatin1String("PENDING"))
                    ++pending;
                else
                    ++running;
            }
            progress.setActive(running, pending);
            if (running + pending == 0)
                break;
        }
        progress.tick();
        QThread::usleep(static_cast<unsigned long>(o.pollSeconds * 1e6));
    }
    // A task that ends writes status.json before it exits: give the shared folder a moment.
    for (int i = 0; i < 20 && reported.size() < jobs.size(); ++i) {
        reportFinished();
        if (reported.size() < jobs.size())
            QThread::usleep(100000);
    }
    progress.setActive(0, 0);
    if (reported.size() == jobs.size())
        return verdicts;
    // The tasks that left no status: cancelled, timed out, node failure, killed before the
    // script could write it. The controller remembers how they ended (MinJobAge).
    const auto records = taskRecords(jobId);
    for (const RunJob& j : jobs) {
        if (reported.count(j.index))
            continue;
        const int task = taskOf[j.index];
        QString why = QStringLiteral("Slurm has no record of it");
        auto it = records.find(task);
        if (it != records.end()) {
            auto get = [&](const char* k) {
                auto f = it->second.find(QLatin1String(k));
                return f == it->second.end() ? QString() : f->second;
            };
            why = QStringLiteral("Slurm task %1_%2 ended %3, exit code %4")
                      .arg(jobId)
                      .arg(task)
                      .arg(get("JobState"), get("ExitCode"));
            const QString reason = get("Reason");
            if (!reason.isEmpty() && reason != QLatin1String("None"))
                why += QStringLiteral(" (%1)").arg(reason);
        } else {
            why = QStringLiteral("Slurm no longer knows task %1_%2 (cancelled before it started?)")
                      .arg(jobId)
                      .arg(task);
        }
        // The scheduler's log of the task, for the report's last line.
        QFile::copy(slurmDir + QStringLiteral("/task-%1.out").arg(task),
                    j.dir + QStringLiteral("/slurm.out"));
        verdicts.emplace_back(j.index, why);
        progress.finished(j, -1, 0.0);
    }
    return verdicts;
}

} // namespace telar::cli
