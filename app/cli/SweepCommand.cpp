// telar-cli sweep SPEC.json -o DIR and telar-cli fit SPEC.json -o DIR: many runs of one
// scene, on this machine or on a Slurm cluster (SweepExecutor.h), with their results
// collected in DIR (SweepRuns.h).
#include "SweepCommand.h"

#include "ArgParser.h"
#include "FitSearch.h"
#include "SweepExecutor.h"
#include "SweepPlot.h"
#include "SweepRuns.h"
#include "SweepSpec.h"

#include "plugin/PluginRegistry.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>

#include <cmath>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace telar::cli {

namespace {

const char* kSpecText =
    "          {\"scene\": ID|FILE, \"duration\": S, \"vary\": {KEY: [values] |\n"
    "          {\"from\": A, \"to\": B, \"steps\": N}}, \"set\": {KEY: value},\n"
    "          \"actions\": [\"T:ID[:on|off]\"], \"collect\": {\"recording\": true, \"fps\": F}}\n";

const char* kSweepExits =
    "exit codes: 0 done, 2 bad input, 4 I/O failure, 5 some runs failed (the others'\n"
    "results are written; a second call runs only what is missing or failed),\n"
    "6 fit found no answer (response not monotone, target outside, or rounds used up)\n";

void sweepHelp(std::ostream& os) {
    os << "usage: telar-cli sweep SPEC.json -o DIR [options]\n"
          "Runs `telar-cli run` once per point of the grid SPEC describes and collects the\n"
          "summaries in DIR/results.csv and DIR/results.json (one row per run, in grid order:\n"
          "keys of \"vary\" in alphabetical order, the last one varying fastest). DIR/runs/NNN\n"
          "holds each run's scene.telar, summary.json, log.txt and status.json.\n"
          "options:\n"
          "  -o, --output DIR        the sweep folder (created; an existing one is resumed)\n"
          "  --executor local|slurm  local: a process pool here (default); slurm: one job\n"
          "                          array whose tasks take the runs one by one (DIR must be\n"
          "                          on a shared folder)\n"
          "  -j, --jobs N            local: runs at a time (default 1)\n"
          "  --partition P           slurm: sbatch --partition\n"
          "  --time LIMIT            slurm: sbatch --time, per task (e.g. 10:00)\n"
          "  --cpus-per-task C       slurm: sbatch --cpus-per-task (default: the spec's threads)\n"
          "  --sbatch-arg ARG        slurm: one more sbatch argument (repeatable)\n"
          "  --runs-per-task K       slurm: runs per array task on average: ceil(runs / K)\n"
          "                          tasks, each taking the next run left until none is\n"
          "                          (default: one task per CPU of the partition, as sinfo\n"
          "                          counts them; Slurm starts tasks at about one per CPU\n"
          "                          per second, so short runs share tasks)\n"
          "  --plot PNG              draw QUANTITY against KEY, one line per value of the\n"
          "                          series key (default: the first and second varied keys)\n"
          "  --plot-y QUANTITY       a number of the run summary: highestY, cloths.0.centroid.1\n"
          "spec:\n"
       << kSpecText << kSweepExits;
}

void fitHelp(std::ostream& os) {
    os << "usage: telar-cli fit SPEC.json -o DIR --key KEY --from A --to B --quantity Q\n"
          "                     --target T [options]\n"
          "Finds the value of KEY in [A, B] for which the runs report QUANTITY = T, by rounds\n"
          "of N runs spread over the bracket; each round keeps the interval between the two\n"
          "runs that straddle the target (N-section). The response must be monotone in the\n"
          "bracket: the fit says so and stops when it is not. SPEC is a sweep spec without\n"
          "\"vary\"; round R is the sweep DIR/round-R (resumable like any sweep).\n"
          "options:\n"
          "  --key KEY          the parameter (a --set key: force.2.strength, scene.totalMass)\n"
          "  --from A --to B    the bracket\n"
          "  --format TEXT      the value's text with {} for the number, e.g. \"{},0,0\" to fit\n"
          "                     the x of a vector (force.2.velocity)\n"
          "  --quantity Q       a number of the run summary (highestY, cloths.0.centroid.1)\n"
          "  --target T         the value to reach\n"
          "  --tolerance REL    relative to |T| (absolute when T = 0); default 0.01\n"
          "  --runs N           runs per round (default 8)\n"
          "  --rounds R         rounds at most (default 5)\n"
          "  --json             print DIR/fit.json\n"
          "  executor options as for sweep: --executor, -j, --partition, --time,\n"
          "  --cpus-per-task, --sbatch-arg, --runs-per-task\n"
       << kSweepExits;
}

std::vector<std::string> expandShort(std::vector<std::string> args) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string& a = args[i];
        if (a == "-o")
            a = "--output";
        else if (a == "-j")
            a = "--jobs";
        else if (a.rfind("-j", 0) == 0 && a.size() > 2 && a[2] != '-' && a.rfind("--", 0) != 0)
            a = "--jobs=" + a.substr(2);
        else if (a.rfind("-o=", 0) == 0)
            a = "--output=" + a.substr(3);
        // The value of --sbatch-arg may itself look like an option: keep it as given.
        if ((a == "--sbatch-arg") && i + 1 < args.size())
            ++i;
    }
    return args;
}

const std::vector<std::string> kExecutorOptions = {"executor", "jobs",          "partition",
                                                   "time",     "cpus-per-task", "sbatch-arg",
                                                   "output",   "runs-per-task"};

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

struct Executor {
    bool slurm = false;
    LocalOptions local;
    SlurmOptions cluster;
    bool cpusGiven = false;
};

Executor parseExecutor(const ArgParser& p) {
    Executor e;
    const std::string kind = p.string("executor", "local");
    if (kind != "local" && kind != "slurm")
        throw UsageError("--executor: '" + kind + "' is not local or slurm");
    e.slurm = kind == "slurm";
    e.local.jobs = p.integer("jobs", 1, 1, 1024);
    e.local.program = QCoreApplication::applicationFilePath();
    e.cluster.program = e.local.program;
    e.cluster.partition = q(p.string("partition", ""));
    e.cluster.timeLimit = q(p.string("time", ""));
    e.cpusGiven = p.value("cpus-per-task").has_value();
    e.cluster.cpusPerTask = p.integer("cpus-per-task", 1, 1, 1024);
    e.cluster.runsPerTask = p.integer("runs-per-task", 0, 0, 1000000);
    for (const std::string& a : p.values("sbatch-arg"))
        e.cluster.extra << q(a);
    if (!e.slurm) {
        for (const char* o : {"partition", "time", "cpus-per-task", "sbatch-arg", "runs-per-task"})
            if (p.value(o))
                throw UsageError(std::string("--") + o + " is an option of --executor slurm");
    } else if (p.value("jobs")) {
        throw UsageError(
            "-j is an option of --executor local (Slurm decides how many run at once)");
    }
    return e;
}

/// The base scene of the spec: a file, or the defaults of a scene id.
SceneDescription baseScene(const PluginRegistry& reg, const SweepSpec& spec, const QString& file) {
    if (spec.scene.startsWith(QLatin1Char('/'))) {
        const Result<SceneFile::Contents> r = SceneFile::read(spec.scene, reg);
        if (!r)
            throw SpecError((file + QStringLiteral(": scene: ") + r.error()).toStdString());
        return r->description;
    }
    if (!reg.scene(spec.scene))
        throw SpecError(QStringLiteral("%1: scene: \"%2\" is neither a scene id (available: %3) "
                                       "nor a .telar file")
                            .arg(file, spec.scene, availableScenes(reg))
                            .toStdString());
    const Result<SceneDescription> d = makeDefaultDescription(reg, spec.scene);
    if (!d)
        throw SpecError((file + QStringLiteral(": scene: ") + d.error()).toStdString());
    return *d;
}

/// Each run's scene file: the base scene with "set" and the run's values applied, checked
/// by the runner exactly as `run --set` checks them (so a bad key fails here, not in 64 runs).
std::vector<QByteArray> runScenes(const PluginRegistry& reg, const SweepSpec& spec,
                                  const std::vector<RunPoint>& points, const QString& file) {
    const SceneDescription base = baseScene(reg, spec, file);
    Runner runner(reg);
    if (const Status loaded = runner.load(base); !loaded)
        throw SpecError((file + QStringLiteral(": scene: ") + loaded.error()).toStdString());
    auto apply = [&](const QString& where, const QString& key, const QJsonValue& v) {
        QString k = key;
        if (!k.contains(QLatin1Char('.')) && reg.scene(base.sceneId)->schema().find(k))
            k = QStringLiteral("scene.") + k;
        if (const auto set = runner.setValueText(k, valueText(v)); !set)
            throw SpecError(
                QStringLiteral("%1: %2: %3").arg(file, where, set.error()).toStdString());
    };
    std::vector<QByteArray> out;
    out.reserve(points.size());
    for (const RunPoint& p : points) {
        if (p.index > 0)
            if (const auto reapplied = runner.apply(base); !reapplied)
                throw SpecError(
                    (file + QStringLiteral(": scene: ") + reapplied.error()).toStdString());
        for (const auto& [k, v] : spec.fixed)
            apply(QStringLiteral("set.") + k, k, v);
        for (const auto& [k, v] : p.values)
            apply(QStringLiteral("vary.%1 = %2").arg(k, valueText(v)), k, v);
        out.push_back(SceneFile::serialize(runner.description(), reg));
    }
    return out;
}

struct SweepOutcome {
    std::vector<RunRecord> records;
    int failed = 0;
    int ran = 0;
};

/// Prepares DIR, runs what is missing or failed on the executor, collects and writes the
/// results, and reports the failed runs on stderr.
SweepOutcome executeSweep(const PluginRegistry& reg, SweepSpec spec, const QString& specFile,
                          const QString& dir, const Executor& ex) {
    if (ex.slurm && ex.cpusGiven)
        spec.threads = ex.cluster.cpusPerTask;
    const std::vector<RunPoint> points = expandGrid(spec);
    const std::vector<QByteArray> scenes = runScenes(reg, spec, points, specFile);
    if (!QDir().mkpath(dir))
        throw IoError((dir + QStringLiteral(": cannot create the folder")).toStdString());
    if (ex.slurm)
        checkNoEarlierJob(dir);
    const std::vector<RunJob> todo = prepareRuns(dir, spec, points, scenes);
    const int total = static_cast<int>(points.size());
    const int already = total - static_cast<int>(todo.size());
    std::cerr << "sweep: " << total << " runs in " << dir.toStdString();
    if (already > 0)
        std::cerr << ", " << already << " already done";
    if (!todo.empty())
        std::cerr << ", " << todo.size() << " to run "
                  << (ex.slurm ? "on Slurm"
                               : "here, " + std::to_string(ex.local.jobs) + " at a time");
    std::cerr << "\n";

    SweepProgress progress(total, already, isatty(STDERR_FILENO) == 1);
    std::vector<std::pair<int, QString>> verdicts;
    if (ex.slurm) {
        SlurmOptions o = ex.cluster;
        o.cpusPerTask = spec.threads;
        verdicts = runSlurm(dir, todo, o, progress);
    } else {
        runLocal(todo, ex.local, progress);
    }
    if (!todo.empty())
        progress.done();

    SweepOutcome out;
    out.ran = static_cast<int>(todo.size());
    out.records = collectRuns(dir, points);
    for (const auto& [index, why] : verdicts)
        out.records[static_cast<std::size_t>(index)].reason = why;
    writeResults(dir, spec, out.records);
    for (const RunRecord& r : out.records) {
        if (r.state == RunRecord::State::Done)
            continue;
        ++out.failed;
        std::cerr << "sweep: FAILED " << r.folder.toStdString() << " (" << r.name.toStdString()
                  << "): ";
        if (r.exitCode >= 0)
            std::cerr << "exit code " << r.exitCode;
        else if (r.state == RunRecord::State::Failed)
            std::cerr << "killed by a signal";
        else
            std::cerr << "no status (killed before it could write one, or never run)";
        if (!r.reason.isEmpty())
            std::cerr << "; " << r.reason.toStdString();
        std::cerr << "; last log line: "
                  << (r.lastLogLine.isEmpty() ? std::string("(empty log)")
                                              : r.lastLogLine.toStdString())
                  << "\n";
    }
    return out;
}

void loadPlugins(PluginRegistry& reg) {
    reg.scanDefault();
}

int sweepCommand(const std::vector<std::string>& args) {
    std::vector<std::string> names = kExecutorOptions;
    for (const char* n : {"plot", "plot-x", "plot-y", "plot-series"})
        names.push_back(n);
    ArgParser p(expandShort(args), names, {}, {"sbatch-arg"});
    if (p.positional().size() != 1)
        throw UsageError("expected one spec file: telar-cli sweep SPEC.json -o DIR (see --help)");
    if (!p.value("output"))
        throw UsageError("-o DIR is required: telar-cli sweep SPEC.json -o DIR");
    const Executor ex = parseExecutor(p);
    const QString specFile = q(p.positional()[0]);
    const QString dir = QDir(q(*p.value("output"))).absolutePath();
    const QString plot = q(p.string("plot", ""));
    for (const char* o : {"plot-x", "plot-y", "plot-series"})
        if (p.value(o) && plot.isEmpty())
            throw UsageError(std::string("--") + o + " needs --plot PNG");
    if (!plot.isEmpty() && !p.value("plot-y"))
        throw UsageError("--plot needs --plot-y QUANTITY (a number of the run summary, e.g. "
                         "highestY or cloths.0.centroid.1)");
    const SweepSpec spec = readSweepSpec(specFile);
    PlotOptions po;
    if (!plot.isEmpty()) {
        po.png = plot;
        po.quantity = q(*p.value("plot-y"));
        po.xKey = q(p.string("plot-x", ""));
        po.seriesKey = q(p.string("plot-series", ""));
        checkPlotOptions(spec, &po); // before the runs: a typo must not cost a sweep
    }
    PluginRegistry reg;
    loadPlugins(reg);
    const SweepOutcome out = executeSweep(reg, spec, specFile, dir, ex);
    const int total = static_cast<int>(out.records.size());
    std::cout << "sweep: " << total - out.failed << " of " << total << " runs done";
    if (out.failed)
        std::cout << ", " << out.failed << " failed";
    std::cout << "; results in " << dir.toStdString() << "/results.csv and results.json\n";
    if (!plot.isEmpty()) {
        runPlotHelper(dir, po);
        std::cout << "sweep: plot in " << plot.toStdString() << "\n";
    }
    return out.failed ? kExitRunsFailed : 0;
}

QString num(double v) {
    return QString::number(v, 'g', 8);
}

int fitCommand(const std::vector<std::string>& args) {
    std::vector<std::string> names = kExecutorOptions;
    for (const char* n :
         {"key", "from", "to", "format", "quantity", "target", "tolerance", "runs", "rounds"})
        names.push_back(n);
    ArgParser p(expandShort(args), names, {"json"}, {"sbatch-arg"});
    if (p.positional().size() != 1)
        throw UsageError("expected one spec file: telar-cli fit SPEC.json -o DIR --key KEY ... "
                         "(see --help)");
    for (const char* o : {"output", "key", "from", "to", "quantity", "target"})
        if (!p.value(o))
            throw UsageError(std::string(o == std::string("output") ? "-o DIR" : "--") +
                             (o == std::string("output") ? "" : o) +
                             " is required (see telar-cli fit --help)");
    const Executor ex = parseExecutor(p);
    const QString specFile = q(p.positional()[0]);
    const QString dir = QDir(q(*p.value("output"))).absolutePath();
    const QString key = q(*p.value("key"));
    double lo = p.number("from", 0, -1e300, 1e300);
    double hi = p.number("to", 0, -1e300, 1e300);
    if (!(lo < hi))
        throw UsageError("--from must be below --to (the bracket [A, B])");
    const QString format = q(p.string("format", "{}"));
    if (!format.contains(QLatin1String("{}")))
        throw UsageError("--format: '" + format.toStdString() + "' has no {} for the value");
    const QString quantityName = q(*p.value("quantity"));
    const double target = p.number("target", 0, -1e300, 1e300);
    const double tolerance = p.number("tolerance", 0.01, 0.0, 1e300, true);
    const int runs = p.integer("runs", 8, 2, 10000);
    const int rounds = p.integer("rounds", 5, 1, 100);

    SweepSpec spec = readSweepSpec(specFile);
    if (!spec.axes.empty())
        throw SpecError((specFile + QStringLiteral(": vary: fit varies --key itself; give the "
                                                   "other values under \"set\""))
                            .toStdString());
    for (const auto& f : spec.fixed)
        if (f.first == key)
            throw SpecError(
                (specFile + QStringLiteral(": set.%1: is the key the fit varies").arg(key))
                    .toStdString());
    PluginRegistry reg;
    loadPlugins(reg);

    QJsonArray roundsJson;
    std::vector<FitPoint> bracket; // the measured ends of the current bracket
    FitStep step;
    int code = kExitNoFit;
    int round = 1;
    for (; round <= rounds; ++round) {
        const std::vector<double> xs = fitRoundValues(lo, hi, runs, round);
        SweepSpec s = spec;
        SweepAxis axis{key, {}};
        for (double x : xs) {
            const QString n = QString::number(x, 'g', 12);
            if (format == QLatin1String("{}"))
                axis.values.push_back(n.toDouble());
            else
                axis.values.push_back(QString(format).replace(QLatin1String("{}"), n));
        }
        s.axes = {axis};
        const QString roundDir = dir + QStringLiteral("/round-%1").arg(round);
        std::cerr << "fit: round " << round << ": " << key.toStdString() << " in ["
                  << num(lo).toStdString() << ", " << num(hi).toStdString() << "]\n";
        const SweepOutcome out = executeSweep(reg, s, specFile, roundDir, ex);
        if (out.failed) {
            std::cerr << "fit: round " << round << " has failed runs (see above): a second call "
                      << "resumes it\n";
            return kExitRunsFailed;
        }
        std::vector<FitPoint> pts = bracket;
        QJsonArray ptsJson;
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const auto v = quantity(out.records[i], quantityName);
            if (!v) {
                QStringList known;
                for (const auto& [k, val] : flatten(out.records[i].summary))
                    if (val.isDouble())
                        known << k;
                throw SpecError(QStringLiteral("--quantity %1: the runs report no such number "
                                               "(they report: %2)")
                                    .arg(quantityName, known.join(QStringLiteral(", ")))
                                    .toStdString());
            }
            pts.push_back({xs[i], *v});
            ptsJson.append(QJsonArray{xs[i], *v});
        }
        step = fitStep(pts, target, tolerance);
        roundsJson.append(QJsonObject{{QStringLiteral("round"), round},
                                      {QStringLiteral("from"), lo},
                                      {QStringLiteral("to"), hi},
                                      {QStringLiteral("points"), ptsJson}});
        std::cerr << "fit: round " << round << ": nearest " << key.toStdString() << " = "
                  << num(step.best.x).toStdString() << " gives " << quantityName.toStdString()
                  << " = " << num(step.best.q).toStdString() << "\n";
        if (step.kind == FitStep::Kind::Converged) {
            code = 0;
            break;
        }
        if (step.kind != FitStep::Kind::Narrowed) {
            std::cerr << "fit: " << step.message.toStdString() << "\n";
            break;
        }
        lo = step.lo;
        hi = step.hi;
        bracket.clear();
        for (const FitPoint& pt : pts)
            if (pt.x == lo || pt.x == hi)
                bracket.push_back(pt);
    }
    const bool converged = code == 0;
    const double off =
        target != 0 ? std::abs(step.best.q - target) / std::abs(target) : std::abs(step.best.q);
    QJsonObject result{{QStringLiteral("key"), key},
                       {QStringLiteral("quantity"), quantityName},
                       {QStringLiteral("target"), target},
                       {QStringLiteral("tolerance"), tolerance},
                       {QStringLiteral("converged"), converged},
                       {QStringLiteral("value"), step.best.x},
                       {QStringLiteral("measured"), step.best.q},
                       {QStringLiteral("rounds"), roundsJson}};
    if (step.kind == FitStep::Kind::Narrowed) {
        result[QStringLiteral("bracket")] = QJsonArray{step.lo, step.hi};
        result[QStringLiteral("estimate")] = step.estimate;
    }
    if (!step.message.isEmpty())
        result[QStringLiteral("message")] = step.message;
    writeFile(dir + QStringLiteral("/fit.json"),
              QJsonDocument(result).toJson(QJsonDocument::Indented));
    if (p.flag("json")) {
        std::cout << QJsonDocument(result).toJson(QJsonDocument::Indented).toStdString();
    } else if (converged) {
        std::cout << "fit: " << key.toStdString() << " = " << num(step.best.x).toStdString()
                  << " gives " << quantityName.toStdString() << " = "
                  << num(step.best.q).toStdString() << " (target " << num(target).toStdString()
                  << ", off by " << QString::number(off * 100, 'g', 3).toStdString() << " %) after "
                  << round << " round(s) of " << runs << " runs\n";
    } else {
        std::cout << "fit: no answer: "
                  << (step.message.isEmpty()
                          ? QStringLiteral("not within %1 % after %2 rounds; the nearest run, "
                                           "%3 = %4, gives %5 (bracket now [%6, %7])")
                                .arg(QString::number(tolerance * 100, 'g', 3))
                                .arg(rounds)
                                .arg(key, num(step.best.x), num(step.best.q), num(step.lo),
                                     num(step.hi))
                                .toStdString()
                          : step.message.toStdString())
                  << "\n";
    }
    return code;
}

} // namespace

namespace {
template <class F> int reportingBadInput(const char* cmd, F&& f) {
    try {
        return f();
    } catch (const SpecError& e) {
        std::cerr << "telar-cli " << cmd << ": " << e.what() << "\n";
        return kExitBadInput;
    } catch (const SchedulerError& e) {
        std::cerr << "telar-cli " << cmd << ": " << e.what() << "\n";
        return kExitBadInput;
    }
}
} // namespace

int runSweep(const std::vector<std::string>& args) {
    return reportingBadInput("sweep", [&] { return sweepCommand(args); });
}

int runFit(const std::vector<std::string>& args) {
    return reportingBadInput("fit", [&] { return fitCommand(args); });
}

std::string sweepHelpText() {
    std::ostringstream os;
    sweepHelp(os);
    return os.str();
}

std::string fitHelpText() {
    std::ostringstream os;
    fitHelp(os);
    return os.str();
}

} // namespace telar::cli
