// telar-cli sweep and fit on the local executor, against the test plugins: the grid, the
// run folders, results in index order, failures reported by name, the resume, bad specs,
// the fit's search and its refusals, the plot. (The Slurm executor: scripts/ci-slurm.sh.)
#include "CliSupport.h"
#include "FitSearch.h"
#include "SweepExecutor.h"
#include "SweepSpec.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace telar::cli;

namespace {

/// A telar-cli run with its output as text (the sweep's messages are matched as QString).
struct Result {
    int code = -1;
    QString out, err;
};

Result cli(const QStringList& args, const QStringList& extraEnv = {}) {
    telar::test::CliOptions o;
    o.timeoutMs = 300000;
    o.env = extraEnv;
    const telar::test::CliRun r = telar::test::runCli(args, o);
    return {r.code, r.outText(), r.errText()};
}

QString write(const QTemporaryDir& d, const QString& name, const QByteArray& text) {
    const QString path = d.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(text);
    return path;
}

QStringList lines(const QString& path) {
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
}

QJsonObject json(const QString& path) {
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(f.readAll()).object();
}

// Two keys, four runs: scene.stiffness (first in key order, slowest) and scene.width.
const QByteArray kGrid = R"({"scene": "test-cloth", "duration": 0.05,
    "vary": {"scene.width": [4, 6], "scene.stiffness": {"from": 100, "to": 300, "steps": 2}}})";

// Run 1 blows up (exit 3): the pins are off, the push is huge.
const QByteArray kOneFails = R"({"scene": "test-cloth", "duration": 0.05,
    "set": {"scene.pinTop": false, "force.1.enabled": false},
    "vary": {"force.0.acceleration": [[0, -1, 0], [0, -1e7, 0]]}})";

} // namespace

TEST(SweepSpec, GridVariesTheLastKeyFastestInKeyOrder) {
    const SweepSpec s = parseSweepSpec(QJsonDocument::fromJson(kGrid).object(), "g.json");
    const std::vector<RunPoint> pts = expandGrid(s);
    ASSERT_EQ(pts.size(), 4u);
    EXPECT_EQ(pts[0].name(), "scene.stiffness=100 scene.width=4");
    EXPECT_EQ(pts[1].name(), "scene.stiffness=100 scene.width=6");
    EXPECT_EQ(pts[2].name(), "scene.stiffness=300 scene.width=4");
    EXPECT_EQ(pts[3].name(), "scene.stiffness=300 scene.width=6");
}

TEST(SweepSpec, RangesGiveExactEnds) {
    const SweepSpec s = parseSweepSpec(
        QJsonDocument::fromJson(R"({"scene": "x", "vary": {"a": {"from": 0, "to": 0.3,
            "step": 0.1}, "b": {"from": 1, "to": 2, "steps": 3}}})")
            .object(),
        "r.json");
    ASSERT_EQ(s.axes.size(), 2u);
    ASSERT_EQ(s.axes[0].values.size(), 4u);
    EXPECT_EQ(valueText(s.axes[0].values[3]), "0.3");
    ASSERT_EQ(s.axes[1].values.size(), 3u);
    EXPECT_EQ(valueText(s.axes[1].values[1]), "1.5");
    EXPECT_EQ(valueText(QJsonArray{6, 0, 0}), "6,0,0");
}

TEST(SweepSpec, BadFieldsNameTheirPath) {
    auto error = [](const QByteArray& text) {
        try {
            parseSweepSpec(QJsonDocument::fromJson(text).object(), "s.json");
        } catch (const SpecError& e) {
            return QString::fromUtf8(e.what());
        }
        return QString();
    };
    EXPECT_TRUE(error(R"({"vary": {}})").startsWith("s.json: scene: missing"));
    EXPECT_TRUE(error(R"({"scene": "x", "duration": -1})").startsWith("s.json: duration:"));
    EXPECT_TRUE(error(R"({"scene": "x", "vary": {"a": []}})").startsWith("s.json: vary.a:"));
    EXPECT_TRUE(
        error(R"({"scene": "x", "vary": {"a": [1, {}]}})").startsWith("s.json: vary.a[1]:"));
    EXPECT_TRUE(error(R"({"scene": "x", "vary": {"a": {"from": 1, "to": 2}}})").contains("steps"));
    EXPECT_TRUE(error(R"({"scene": "x", "colect": {}})").startsWith("s.json: colect: unknown key"));
    EXPECT_TRUE(error(R"({"scene": "x", "set": {"a": 1}, "vary": {"a": [2]}})")
                    .contains("also in \"set\""));
}

TEST(SweepSlurm, ArrayRangesCompressRuns) {
    EXPECT_EQ(arrayRanges({9, 0, 1, 2, 3, 7, 10, 11, 12}), "0-3,7,9-12");
    EXPECT_EQ(arrayRanges({5}), "5");
}

TEST(Sweep, ShortRunsAreGroupedOneSlurmTaskPerCpu) {
    // Slurm recycles a CPU about once a second: 64 flag runs of 0.15 s on 2 CPUs as 64
    // tasks took 32 s, as 4 tasks of 16 runs 8.0 s; 2 tasks take the 64 runs in turn.
    EXPECT_EQ(autoRunsPerTask(64, 2, 1), 32);
    EXPECT_EQ(autoRunsPerTask(8, 2, 1), 4);
    EXPECT_EQ(autoRunsPerTask(9, 2, 1), 5);   // 2 tasks: 5 and 4
    EXPECT_EQ(autoRunsPerTask(64, 8, 4), 32); // 2 task slots of 4 CPUs
    EXPECT_EQ(autoRunsPerTask(3, 100, 1), 1); // more CPUs than runs: one run a task
    EXPECT_EQ(autoRunsPerTask(64, 0, 1), 1);  // sinfo said nothing: one run a task
}

namespace {

QString readText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString("(none)");
}

void writeExecutable(const QString& path, const QByteArray& text) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    f.close();
    f.setPermissions(f.permissions() | QFile::ExeOwner);
}

} // namespace

TEST(SweepSlurm, TaskScriptTasksTakeEachRunOnceAndSkipClaimedOnes) {
    QTemporaryDir d;
    const QString slurm = d.filePath("slurm");
    ASSERT_TRUE(QDir().mkpath(slurm + "/claims-7"));
    // Run 3 was claimed by a task of the job that is not here: nobody may run it.
    writeExecutable(slurm + "/claims-7/3", "7_9\n");
    std::vector<RunJob> jobs;
    for (int i = 0; i < 6; ++i) {
        RunJob j;
        j.index = i;
        j.folder = QString("runs/%1").arg(i);
        j.dir = d.filePath(j.folder);
        ASSERT_TRUE(QDir().mkpath(j.dir));
        // Each run counts its starts in ran.txt; run 4 fails with exit code 3 and prints
        // no summary; the others print one. The sleep makes the two tasks meet.
        j.args = {"-c", i == 4 ? "echo x >> ran.txt; echo 'it broke' >&2; exit 3"
                               : "echo x >> ran.txt; sleep 0.05; echo '{\"run\": " +
                                     QString::number(i) + "}'"};
        jobs.push_back(j);
    }
    writeExecutable(slurm + "/task.sh", slurmTaskScript(slurm, jobs, "/bin/sh"));
    QProcess tasks[2];
    for (int t = 0; t < 2; ++t) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("SLURM_ARRAY_JOB_ID", "7");
        env.insert("SLURM_ARRAY_TASK_ID", QString::number(t));
        tasks[t].setProcessEnvironment(env);
        tasks[t].start("/bin/bash", {slurm + "/task.sh"});
    }
    int codes = 0;
    for (QProcess& p : tasks) {
        ASSERT_TRUE(p.waitForFinished(60000));
        codes += p.exitCode();
    }
    EXPECT_EQ(codes, 3); // the task that did run 4 exits with its code, the other with 0
    for (int i = 0; i < 6; ++i) {
        const QString dir = jobs[std::size_t(i)].dir;
        if (i == 3) {
            EXPECT_FALSE(QFileInfo::exists(dir + "/ran.txt"));
            EXPECT_FALSE(QFileInfo::exists(dir + "/status.json"));
            continue;
        }
        EXPECT_EQ(readText(dir + "/ran.txt"), "x\n") << "run " << i;
        const QString task = readText(slurm + QString("/claims-7/%1").arg(i)).trimmed();
        EXPECT_TRUE(task == "7_0" || task == "7_1") << "run " << i << ": " << task.toStdString();
        const QJsonObject st = json(dir + "/status.json");
        EXPECT_EQ(st["exitCode"].toInt(-1), i == 4 ? 3 : 0) << "run " << i;
        EXPECT_GT(st["wallSeconds"].toDouble(), i == 4 ? -1.0 : 0.04) << "run " << i;
        if (i == 4) {
            EXPECT_FALSE(QFileInfo::exists(dir + "/summary.json"));
            EXPECT_EQ(readText(dir + "/log.txt"), "it broke\n");
        } else {
            EXPECT_EQ(json(dir + "/summary.json")["run"].toInt(-1), i);
        }
    }
}

namespace {

// A stand-in for Slurm's commands: sbatch starts the array's tasks here at once, in the
// background (FAKE_SLURM_CANCEL: it cancels them all instead; FAKE_SLURM_DIE: each task
// kills itself with SIGKILL as its first run ends, before the status); squeue, scontrol
// and sinfo answer from the state folder FAKE_SLURM (a 2-CPU partition).
void writeFakeSlurm(const QString& bin) {
    ASSERT_TRUE(QDir().mkpath(bin));
    writeExecutable(bin + "/sbatch", R"SH(#!/bin/bash
set -u
n=$(( $(cat "$FAKE_SLURM/next" 2>/dev/null || echo 40) + 1 )); echo "$n" > "$FAKE_SLURM/next"
array= out= script=
for a in "$@"; do
    case $a in --array=*) array=${a#--array=} ;; --output=*) out=${a#--output=} ;; --*) ;;
    *) script=$a ;; esac
done
mkdir -p "$FAKE_SLURM/$n"
last=${array##*-}
echo "$last" > "$FAKE_SLURM/$n/last"
if [ -n "${FAKE_SLURM_DIE:-}" ]; then
    sed 's/^    code=\$?$/    kill -9 $$/' "$script" > "$FAKE_SLURM/$n/task.sh"
    grep -q 'kill -9' "$FAKE_SLURM/$n/task.sh" || { echo "no run_one to break" >&2; exit 1; }
    script=$FAKE_SLURM/$n/task.sh
fi
for t in $(seq 0 "$last"); do
    if [ -n "${FAKE_SLURM_CANCEL:-}" ]; then echo "CANCELLED 0:15" > "$FAKE_SLURM/$n/$t"; continue; fi
    (
        SLURM_ARRAY_JOB_ID=$n SLURM_ARRAY_TASK_ID=$t bash "$script" > "${out//%a/$t}" 2>&1
        c=$?
        if [ "$c" = 0 ]; then s=COMPLETED; else s=FAILED; fi
        echo "$s $c:0" > "$FAKE_SLURM/$n/$t"
    ) < /dev/null > /dev/null 2>&1 &
done
echo "$n"
)SH");
    writeExecutable(bin + "/squeue", R"SH(#!/bin/bash
jobs= fmt=
while [ $# -gt 0 ]; do
    case $1 in -j) jobs=$2; shift ;; -o) fmt=$2; shift ;; esac
    shift
done
for j in ${jobs//,/ }; do
    [ -f "$FAKE_SLURM/$j/last" ] || { echo "slurm_load_jobs error: Invalid job id specified" >&2; exit 1; }
    for t in $(seq 0 "$(cat "$FAKE_SLURM/$j/last")"); do
        [ -f "$FAKE_SLURM/$j/$t" ] && continue
        if [ "$fmt" = %F ]; then echo "$j"; break; else echo RUNNING; fi
    done
done
)SH");
    writeExecutable(bin + "/scontrol", R"SH(#!/bin/bash
j=$3
for t in $(seq 0 "$(cat "$FAKE_SLURM/$j/last")"); do
    read -r s c < "$FAKE_SLURM/$j/$t"
    printf 'JobId=%s ArrayJobId=%s ArrayTaskId=%s JobName=telar-sweep\n   JobState=%s Reason=None ExitCode=%s\n\n' "$((j + t + 1))" "$j" "$t" "$s" "$c"
done
)SH");
    writeExecutable(bin + "/sinfo", "#!/bin/bash\necho 0/2/0/2\n");
}

} // namespace

TEST(Sweep, SlurmTasksThatDieLeaveTheirRunsToTheResume) {
    QTemporaryDir d;
    writeFakeSlurm(d.filePath("bin"));
    const QString state = d.filePath("state");
    ASSERT_TRUE(QDir().mkpath(state));
    const QString spec = write(d, "grid.json", kGrid);
    const QString out = d.filePath("out");
    const QStringList env{"PATH=" + d.filePath("bin") + ":" + qEnvironmentVariable("PATH"),
                          "FAKE_SLURM=" + state};
    const QStringList args{"sweep", spec, "-o", out, "--executor", "slurm"};

    // One task: it takes run 0 and dies doing it; nothing is left to take runs 1 to 3.
    const Result died =
        cli(args + QStringList{"--runs-per-task", "4"}, env + QStringList{"FAKE_SLURM_DIE=1"});
    EXPECT_EQ(died.code, 5) << died.err.toStdString();
    EXPECT_TRUE(died.err.contains("(1 task for 4 runs")) << died.err.toStdString();
    EXPECT_TRUE(died.err.contains(
        QRegularExpression("FAILED runs/000 \\(.*\\): no status .*; Slurm task 41_0 ended FAILED, "
                           "exit code 137:0 while doing it")))
        << died.err.toStdString();
    for (const char* run : {"001", "002", "003"})
        EXPECT_TRUE(died.err.contains(QRegularExpression(
            QString("FAILED runs/%1 \\(.*\\): no status .*; no task took it: Slurm task 41_0 "
                    "ended FAILED")
                .arg(run))))
            << died.err.toStdString();
    EXPECT_EQ(readText(state + "/41/task.sh").count("kill -9"), 1);
    const QStringList rows = lines(out + "/results.csv");
    ASSERT_EQ(rows.size(), 5);
    for (int i = 1; i <= 4; ++i)
        EXPECT_TRUE(rows[i].contains(",missing,")) << rows[i].toStdString();

    // Every task cancelled before it started: the runs are still missing, named so.
    const Result cancelled = cli(args, env + QStringList{"FAKE_SLURM_CANCEL=1"});
    EXPECT_EQ(cancelled.code, 5) << cancelled.err.toStdString();
    EXPECT_TRUE(cancelled.err.contains("(2 tasks for 4 runs")) << cancelled.err.toStdString();
    EXPECT_TRUE(cancelled.err.contains(
        "no task took it: Slurm task 42_0 ended CANCELLED, exit code 0:15; Slurm task 42_1 "
        "ended CANCELLED"))
        << cancelled.err.toStdString();

    // The resume: two tasks share the four runs, each run done once by one of them.
    const Result resumed = cli(args, env);
    ASSERT_EQ(resumed.code, 0) << resumed.err.toStdString();
    EXPECT_TRUE(resumed.err.contains("4 to run on Slurm")) << resumed.err.toStdString();
    for (int i = 0; i < 4; ++i) {
        const QString task = readText(out + QString("/slurm/claims-43/%1").arg(i)).trimmed();
        EXPECT_TRUE(task == "43_0" || task == "43_1") << task.toStdString();
    }
    EXPECT_EQ(QDir(out + "/slurm").entryList({"claims-*"}, QDir::Dirs).size(), 1);
    const QStringList done = lines(out + "/results.csv");
    ASSERT_EQ(done.size(), 5);
    for (int i = 1; i <= 4; ++i)
        EXPECT_TRUE(done[i].contains(",done,0,")) << done[i].toStdString();
    const Result again = cli(args, env);
    EXPECT_EQ(again.code, 0) << again.err.toStdString();
    EXPECT_TRUE(again.err.contains("4 already done")) << again.err.toStdString();
    EXPECT_FALSE(again.err.contains("submitted")) << again.err.toStdString();
}

TEST(FitSearch, FirstRoundSpansTheBracketLaterRoundsItsInside) {
    const auto a = fitRoundValues(0, 7, 8, 1);
    ASSERT_EQ(a.size(), 8u);
    EXPECT_DOUBLE_EQ(a.front(), 0);
    EXPECT_DOUBLE_EQ(a.back(), 7);
    const auto b = fitRoundValues(0, 9, 8, 2);
    ASSERT_EQ(b.size(), 8u);
    EXPECT_DOUBLE_EQ(b.front(), 1);
    EXPECT_DOUBLE_EQ(b.back(), 8);
}

TEST(FitSearch, NarrowsToTheStraddlingPairOfADecreasingResponse) {
    std::vector<FitPoint> pts;
    for (double x : fitRoundValues(0, 7, 8, 1))
        pts.push_back({x, 10 - x * x});
    const FitStep s = fitStep(pts, 0.0, 0.01); // 10 - x^2 = 0 at x = 3.162
    ASSERT_EQ(s.kind, FitStep::Kind::Narrowed) << s.message.toStdString();
    EXPECT_DOUBLE_EQ(s.lo, 3);
    EXPECT_DOUBLE_EQ(s.hi, 4);
    EXPECT_GT(s.estimate, 3);
    EXPECT_LT(s.estimate, 4);
}

TEST(FitSearch, ConvergesWithinOnePercentInFewRounds) {
    auto f = [](double x) { return std::exp(0.3 * x); };
    const double target = 4.0; // x = ln(4) / 0.3 = 4.62
    double lo = 0, hi = 10;
    std::vector<FitPoint> ends;
    int round = 1;
    FitStep s;
    for (; round <= 5; ++round) {
        std::vector<FitPoint> pts = ends;
        for (double x : fitRoundValues(lo, hi, 8, round))
            pts.push_back({x, f(x)});
        s = fitStep(pts, target, 0.01);
        if (s.kind != FitStep::Kind::Narrowed)
            break;
        lo = s.lo;
        hi = s.hi;
        ends = {{lo, f(lo)}, {hi, f(hi)}};
    }
    ASSERT_EQ(s.kind, FitStep::Kind::Converged);
    EXPECT_LE(round, 3);
    EXPECT_LE(std::abs(s.best.q - target), 0.01 * target);
}

TEST(FitSearch, RefusesATurnAndATargetOutside) {
    std::vector<FitPoint> pts;
    for (double x : fitRoundValues(-3, 3, 8, 1))
        pts.push_back({x, x * x + 0.1 * x});
    const FitStep s = fitStep(pts, 2.0, 0.01);
    EXPECT_EQ(s.kind, FitStep::Kind::NotMonotone);
    EXPECT_TRUE(s.message.contains("not monotone")) << s.message.toStdString();
    const FitStep o = fitStep({{0, 1}, {1, 2}, {2, 3}}, 7.0, 0.01);
    EXPECT_EQ(o.kind, FitStep::Kind::NotBracketed);
    EXPECT_TRUE(o.message.contains("outside")) << o.message.toStdString();
    // A wobble smaller than the tolerance is not a turn.
    const FitStep w = fitStep({{0, 1}, {1, 2}, {2, 1.999}, {3, 3}}, 2.5, 0.01);
    EXPECT_EQ(w.kind, FitStep::Kind::Narrowed) << w.message.toStdString();
}

TEST(Sweep, GridRunsEveryPointIntoItsFolderAndResultsInIndexOrder) {
    QTemporaryDir d;
    const QString spec = write(d, "grid.json", kGrid);
    const QString out = d.filePath("out");
    const Result r = cli({"sweep", spec, "-o", out, "-j", "2"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QStringList csv = lines(out + "/results.csv");
    ASSERT_EQ(csv.size(), 5) << csv.join('\n').toStdString();
    EXPECT_TRUE(csv[0].startsWith("index,name,scene.stiffness,scene.width,state,exitCode,"))
        << csv[0].toStdString();
    for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(csv[i + 1].startsWith(QString::number(i) + ",")) << csv[i + 1].toStdString();
    EXPECT_TRUE(csv[4].startsWith("3,scene.stiffness=300 scene.width=6,300,6,done,0,"));
    const QJsonArray runs = json(out + "/results.json")["runs"].toArray();
    ASSERT_EQ(runs.size(), 4);
    for (const char* f : {"scene.telar", "summary.json", "log.txt", "status.json", "run.json"})
        EXPECT_TRUE(QFileInfo::exists(out + "/runs/003/" + f)) << f;
    // The run's own scene file holds its values; its summary says what it ran.
    const QJsonObject scene = json(out + "/runs/003/scene.telar");
    EXPECT_EQ(scene["scene"]["values"]["width"].toInt(), 6);
    EXPECT_EQ(scene["scene"]["values"]["stiffness"].toDouble(), 300);
    EXPECT_EQ(runs[3]["summary"]["particles"].toInt(), 6 * 5);
    EXPECT_EQ(runs[0]["summary"]["particles"].toInt(), 4 * 5);
    EXPECT_TRUE(r.out.contains("4 of 4 runs done")) << r.out.toStdString();
    // Not a terminal: one plain line per finished run.
    EXPECT_EQ(r.err.count("sweep: ["), 4) << r.err.toStdString();
}

TEST(Sweep, ResumeRunsOnlyWhatIsMissing) {
    QTemporaryDir d;
    const QString spec = write(d, "grid.json", kGrid);
    const QString out = d.filePath("out");
    ASSERT_EQ(cli({"sweep", spec, "-o", out}).code, 0);
    const QDateTime before = QFileInfo(out + "/runs/000/log.txt").lastModified();
    QFile::remove(out + "/runs/002/status.json");
    const Result r = cli({"sweep", spec, "-o", out, "-j", "2"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("3 already done, 1 to run")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("runs/002 done")) << r.err.toStdString();
    EXPECT_EQ(QFileInfo(out + "/runs/000/log.txt").lastModified(), before);
    EXPECT_EQ(lines(out + "/results.csv").size(), 5);
    // Nothing missing: nothing runs.
    const Result again = cli({"sweep", spec, "-o", out});
    EXPECT_EQ(again.code, 0);
    EXPECT_TRUE(again.err.contains("4 already done")) << again.err.toStdString();
    EXPECT_FALSE(again.err.contains("sweep: [")) << again.err.toStdString();
}

TEST(Sweep, FailedRunIsReportedByNameAndTheOthersFinish) {
    QTemporaryDir d;
    const QString spec = write(d, "fail.json", kOneFails);
    const QString out = d.filePath("out");
    const Result r = cli({"sweep", spec, "-o", out, "-j", "2"});
    EXPECT_EQ(r.code, 5) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("FAILED runs/001 (force.0.acceleration=0,-1e+07,0): exit code 3"))
        << r.err.toStdString();
    // The last line of its log: run's message about where it became unhealthy.
    EXPECT_TRUE(r.err.contains("last log line: telar-cli run:")) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("1 of 2 runs done, 1 failed")) << r.out.toStdString();
    const QStringList csv = lines(out + "/results.csv");
    ASSERT_EQ(csv.size(), 3);
    EXPECT_TRUE(csv[1].contains(",done,0,")) << csv[1].toStdString();
    EXPECT_TRUE(csv[2].contains(",failed,3,")) << csv[2].toStdString();
    // A second call runs the failed one again, only it.
    const Result again = cli({"sweep", spec, "-o", out});
    EXPECT_EQ(again.code, 5);
    EXPECT_TRUE(again.err.contains("1 already done, 1 to run")) << again.err.toStdString();
}

TEST(Sweep, BadSpecIsRefusedBeforeAnyRun) {
    QTemporaryDir d;
    const QString out = d.filePath("out");
    auto expect = [&](const QByteArray& text, const QStringList& words) {
        const QString spec = write(d, "bad.json", text);
        const Result r = cli({"sweep", spec, "-o", out});
        SCOPED_TRACE(text.toStdString());
        EXPECT_EQ(r.code, 2) << r.err.toStdString();
        EXPECT_EQ(r.err.trimmed().count('\n'), 0) << r.err.toStdString();
        for (const QString& w : words)
            EXPECT_TRUE(r.err.contains(w))
                << r.err.toStdString() << " should name " << w.toStdString();
        EXPECT_FALSE(QFileInfo::exists(out + "/runs"));
    };
    expect(R"({"scene": "test-cloth", "vary": {"scene.nope": [1]}})",
           {"bad.json", "vary.scene.nope"});
    expect(R"({"scene": "test-cloth", "vary": {"scene.width": [4, 1000]}})",
           {"vary.scene.width = 1000", "width"});
    expect(R"({"scene": "nope"})", {"bad.json", "scene", "nope", "test-cloth"});
    expect("{\"scene\": \"test-cloth\",\n \"vary\": [1,}", {"bad.json:2:"});
    expect(R"({"scene": "test-cloth", "vary": {"scene.width": [4]}, "actions": ["x:nope"]})",
           {"--action"});
    const Result noOut = cli({"sweep", write(d, "ok.json", kGrid)});
    EXPECT_EQ(noOut.code, 2);
    EXPECT_TRUE(noOut.err.contains("-o DIR")) << noOut.err.toStdString();
    const Result badJ = cli({"sweep", write(d, "ok.json", kGrid), "-o", out, "-j", "0"});
    EXPECT_EQ(badJ.code, 2);
    EXPECT_TRUE(badJ.err.contains("--jobs")) << badJ.err.toStdString();
    const Result io = cli({"sweep", write(d, "ok.json", kGrid), "-o", "/dev/null/out"});
    EXPECT_EQ(io.code, 4) << io.err.toStdString();
    EXPECT_TRUE(io.err.contains("/dev/null/out")) << io.err.toStdString();
    const Result slurmJ = cli({"sweep", write(d, "ok.json", kGrid), "-o", out, "--partition", "x"});
    EXPECT_EQ(slurmJ.code, 2);
    EXPECT_TRUE(slurmJ.err.contains("--executor slurm")) << slurmJ.err.toStdString();
}

TEST(Sweep, HelpPrintsUsageOnStdout) {
    for (const char* cmd : {"sweep", "fit"}) {
        for (const char* h : {"-h", "--help"}) {
            const Result r = cli({cmd, h});
            EXPECT_EQ(r.code, 0);
            EXPECT_TRUE(r.out.startsWith(QString("usage: telar-cli ") + cmd))
                << r.out.toStdString();
            EXPECT_TRUE(r.out.contains("5 some runs failed")) << r.out.toStdString();
            EXPECT_TRUE(r.err.isEmpty());
        }
    }
    const Result top = cli({"--help"});
    EXPECT_TRUE(top.out.contains("sweep SPEC.json -o DIR")) << top.out.toStdString();
}

TEST(Sweep, PlotDrawsOneLinePerSeriesValue) {
    QTemporaryDir d;
    const QString spec = write(d, "grid.json", kGrid);
    const QString png = d.filePath("plot.png");
    const Result r = cli({"sweep", spec, "-o", d.filePath("out"), "-j", "2", "--plot", png,
                          "--plot-y", "lowestY", "--plot-x", "scene.width"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    QImage img(png);
    ASSERT_FALSE(img.isNull());
    EXPECT_EQ(img.size(), QSize(960, 640));
    // Two series in two colours besides the white background, the grey grid and black text.
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 2)
        for (int x = 0; x < img.width(); x += 2) {
            const QColor c = img.pixelColor(x, y);
            if (c.saturation() > 120 && c.value() > 80)
                colours.insert(qRgb(c.red() / 32, c.green() / 32, c.blue() / 32));
        }
    EXPECT_GE(colours.size(), 2);
    const Result bad = cli({"sweep", spec, "-o", d.filePath("out"), "--plot", png, "--plot-y",
                            "lowestY", "--plot-x", "scene.nope"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_TRUE(bad.err.contains("scene.nope")) << bad.err.toStdString();
    const Result noY = cli({"sweep", spec, "-o", d.filePath("out"), "--plot", png});
    EXPECT_EQ(noY.code, 2);
    EXPECT_TRUE(noY.err.contains("--plot-y")) << noY.err.toStdString();
}

TEST(Fit, FindsTheOffsetThatPutsTheClothAtATarget) {
    QTemporaryDir d;
    const QString spec = write(d, "fit.json", R"({"scene": "test-cloth", "duration": 0.02})");
    const QString out = d.filePath("fit");
    const Result r = cli(
        {"fit",    spec, "-o",   out,  "--key",      "scene.offset",        "--format", "0,{},0",
         "--from", "0",  "--to", "10", "--quantity", "cloths.0.centroid.1", "--target", "3.3",
         "--runs", "4",  "-j",   "2",  "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_TRUE(o["converged"].toBool());
    EXPECT_NEAR(o["measured"].toDouble(), 3.3, 0.033);
    EXPECT_LE(o["rounds"].toArray().size(), 5);
    EXPECT_TRUE(QFileInfo::exists(out + "/round-1/results.csv"));
    EXPECT_TRUE(QFileInfo::exists(out + "/fit.json"));
}

TEST(Fit, RefusesATargetOutsideTheResponsesAndAnUnknownQuantity) {
    QTemporaryDir d;
    const QString spec = write(d, "fit.json", R"({"scene": "test-cloth", "duration": 0.02})");
    const Result out = cli({"fit", spec, "-o", d.filePath("a"), "--key", "scene.offset", "--format",
                            "0,{},0", "--from", "0", "--to", "1", "--quantity",
                            "cloths.0.centroid.1", "--target", "50", "--runs", "3"});
    EXPECT_EQ(out.code, 6) << out.err.toStdString();
    EXPECT_TRUE(out.out.contains("outside")) << out.out.toStdString();
    const Result bad =
        cli({"fit", spec, "-o", d.filePath("c"), "--key", "scene.offset", "--format", "0,{},0",
             "--from", "0", "--to", "1", "--quantity", "nope", "--target", "1", "--runs", "2"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_TRUE(bad.err.contains("--quantity nope")) << bad.err.toStdString();
    EXPECT_TRUE(bad.err.contains("cloths.0.centroid.1")) << bad.err.toStdString();
}
