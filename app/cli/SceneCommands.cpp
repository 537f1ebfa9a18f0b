// plugins, schema, new, run: the scene side of telar-cli.
#include "ArgParser.h"
#include "ExitCodes.h"

#include "io/PrintableText.h"
#include "io/SafeFile.h"
#include "physics/ClothIntersections.h"
#include "physics/Parallel.h"
#include "plugin/PluginRegistry.h"
#include "recording/RunRecorder.h"
#include "runner/RunScene.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace telar::cli {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("telar-cli", s);
}

[[noreturn]] void usageError(const QString& msg) {
    throw UsageError(msg.toStdString());
}

void printJson(const QJsonObject& o) {
    std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
}

QJsonArray vec3Json(const physics::Vec3& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

std::string fmt(double v, int precision = 6) {
    return QString::number(v, 'g', precision).toStdString();
}

std::string vec3Text(const physics::Vec3& v) {
    return "(" + fmt(v.x(), 4) + ", " + fmt(v.y(), 4) + ", " + fmt(v.z(), 4) + ")";
}

/// ArgParser takes long options only; "-o FILE" is the conventional short form.
std::vector<std::string> expandShort(std::vector<std::string> args) {
    for (std::string& a : args)
        if (a == "-o")
            a = "--output";
        else if (a.rfind("-o=", 0) == 0)
            a = "--output=" + a.substr(3);
    return args;
}

void loadPlugins(PluginRegistry& reg) {
    reg.scanDefault();
}

/// " (N plugins failed to load: see telar-cli plugins)" when some did.
QString failureHint(const PluginRegistry& reg) {
    if (reg.failures().isEmpty())
        return {};
    return tr(" (%1 plugin file(s) failed to load: see telar-cli plugins)")
        .arg(reg.failures().size());
}

QJsonObject infoJson(const PluginInfo& i) {
    return QJsonObject{
        {QStringLiteral("id"), i.id},           {QStringLiteral("kind"), i.kind},
        {QStringLiteral("name"), i.name},       {QStringLiteral("description"), i.description},
        {QStringLiteral("version"), i.version}, {QStringLiteral("apiVersion"), i.apiVersion},
        {QStringLiteral("file"), i.file}};
}

QJsonObject simulationJson(const SimulationSettings& s) {
    QJsonObject o;
    for (const QString& k : simulationKeys()) {
        const QVariant v = simulationValue(s, k);
        o[k] = v.typeId() == QMetaType::ULongLong ? QJsonValue(static_cast<qint64>(v.toULongLong()))
                                                  : QJsonValue::fromVariant(v);
    }
    return o;
}

/// The simulation settings' schema with a scene's own defaults.
ParamSchema sceneSimulationSchema(const SimulationSettings& defaults) {
    const ParamSchema all = makeSimulationSchema();
    ParamSchema out;
    for (ParamSpec spec : all.specs()) {
        spec.defaultValue = simulationValue(defaults, spec.key);
        out.add(spec);
    }
    return out;
}

void printSchemaText(const ParamSchema& schema) {
    for (const ParamSpec& s : schema.specs()) {
        // A whole-number double (the seed, up to 2^53) reads as an integer with all its digits.
        const std::string type = s.integral ? "integer" : paramTypeName(s.type).toStdString();
        std::string line = "  " + s.key.toStdString() + "  " + type;
        QString def = QJsonDocument(QJsonArray{QJsonValue::fromVariant(s.defaultValue)})
                          .toJson(QJsonDocument::Compact);
        def = def.mid(1, def.size() - 2);
        line += "  default " + def.toStdString();
        if (s.type == ParamType::Double || s.type == ParamType::Int || s.type == ParamType::Vec3) {
            const auto bound = [&](double v) {
                return s.integral ? QString::number(v, 'f', 0).toStdString() : fmt(v);
            };
            if (s.hasRange())
                line += "  range " + bound(s.minimum) + " to " + bound(s.maximum);
        }
        if (!s.unit.isEmpty())
            line += "  " + s.unit.toStdString();
        if (s.type == ParamType::Enum) {
            QStringList ids;
            for (const EnumItem& it : s.enumItems)
                ids << it.id;
            line += "  one of " + ids.join(QStringLiteral(", ")).toStdString();
        }
        line += "  (" + applyModeName(s.apply).toStdString() + ")";
        if (!s.label.isEmpty())
            line += "  — " + s.label.toStdString();
        std::cout << line << "\n";
    }
}

} // namespace

int runPlugins(const std::vector<std::string>& args) {
    ArgParser p(args, {}, {"json"});
    if (!p.positional().empty())
        throw UsageError("unexpected argument '" + p.positional()[0] + "'");
    PluginRegistry reg;
    loadPlugins(reg);
    if (p.flag("json")) {
        QJsonArray scenes, forces, failures, folders;
        for (const PluginInfo& i : reg.scenes())
            scenes.append(infoJson(i));
        for (const PluginInfo& i : reg.forces())
            forces.append(infoJson(i));
        QJsonArray models;
        for (const PluginInfo& i : reg.clothModels())
            models.append(infoJson(i));
        for (const PluginFailure& f : reg.failures())
            failures.append(QJsonObject{{QStringLiteral("file"), f.file},
                                        {QStringLiteral("reason"), f.reason}});
        for (const QString& f : PluginRegistry::defaultFolders())
            folders.append(f);
        printJson(QJsonObject{{QStringLiteral("scenes"), scenes},
                              {QStringLiteral("forces"), forces},
                              {QStringLiteral("models"), models},
                              {QStringLiteral("failures"), failures},
                              {QStringLiteral("folders"), folders}});
        return 0;
    }
    auto list = [](const char* title, const QList<PluginInfo>& infos) {
        std::cout << title << " (" << infos.size() << "):\n";
        for (const PluginInfo& i : infos)
            std::cout << "  " << i.id.toStdString() << "  " << i.version.toStdString() << "  "
                      << i.name.toStdString() << "  " << i.file.toStdString() << "\n";
    };
    list("scenes", reg.scenes());
    list("forces", reg.forces());
    list("cloth models", reg.clothModels());
    if (!reg.failures().isEmpty()) {
        std::cout << "failures (" << reg.failures().size() << "):\n";
        for (const PluginFailure& f : reg.failures())
            std::cout << "  " << f.file.toStdString() << ": " << f.reason.toStdString() << "\n";
    }
    if (reg.scenes().isEmpty() && reg.forces().isEmpty()) {
        std::cout << "no plugins found in:";
        for (const QString& f : PluginRegistry::defaultFolders())
            std::cout << " " << f.toStdString();
        std::cout << "\n";
    }
    return 0;
}

int runSchema(const std::vector<std::string>& args) {
    ArgParser p(args, {}, {"json"});
    if (p.positional().size() != 1)
        throw UsageError("expected one plugin id: telar-cli schema ID [--json]");
    const QString id = QString::fromStdString(p.positional()[0]);
    PluginRegistry reg;
    loadPlugins(reg);
    const ScenePlugin* sp = reg.scene(id);
    const ForcePlugin* fp = sp ? nullptr : reg.force(id);
    if (!sp && !fp)
        usageError(tr("unknown plugin \"%1\" (scenes: %2; forces: %3)%4")
                       .arg(id, availableScenes(reg), availableForces(reg), failureHint(reg)));
    const PluginInfo* info = reg.info(sp ? QStringLiteral("scene") : QStringLiteral("force"), id);
    const ParamSchema schema = sp ? sp->schema() : fp->schema();
    if (p.flag("json")) {
        QJsonObject o = schema.toJson();
        o[QStringLiteral("id")] = id;
        o[QStringLiteral("kind")] = info->kind;
        o[QStringLiteral("name")] = info->name;
        o[QStringLiteral("version")] = info->version;
        if (sp) {
            QJsonArray actions, forces;
            for (const SceneAction& a : sp->actions())
                actions.append(QJsonObject{{QStringLiteral("id"), a.id},
                                           {QStringLiteral("label"), a.label},
                                           {QStringLiteral("defaultKey"), a.defaultKey},
                                           {QStringLiteral("kind"), actionKindName(a.kind)}});
            for (const ForceRef& f : sp->defaultForces())
                forces.append(
                    QJsonObject{{QStringLiteral("id"), f.id},
                                {QStringLiteral("enabled"), f.enabled},
                                {QStringLiteral("values"), QJsonObject::fromVariantMap(f.values)}});
            o[QStringLiteral("actions")] = actions;
            o[QStringLiteral("defaultForces")] = forces;
            o[QStringLiteral("simulation")] = simulationJson(reg.defaultSimulation(sp));
            o[QStringLiteral("simulationSettings")] =
                sceneSimulationSchema(reg.defaultSimulation(sp)).toJson().value("parameters");
        }
        printJson(o);
        return 0;
    }
    std::cout << info->kind.toStdString() << " " << id.toStdString() << " "
              << info->version.toStdString() << ": " << info->name.toStdString() << "\n";
    if (!info->description.isEmpty())
        std::cout << info->description.toStdString() << "\n";
    std::cout << "parameters (" << (sp ? "scene." : "force.<index>.") << "<key>):\n";
    printSchemaText(schema);
    if (sp) {
        std::cout << "actions:\n";
        for (const SceneAction& a : sp->actions())
            std::cout << "  " << a.id.toStdString() << "  " << actionKindName(a.kind).toStdString()
                      << "  key " << a.defaultKey.toStdString() << "  — " << a.label.toStdString()
                      << "\n";
        std::cout << "default forces:\n";
        const QList<ForceRef> forces = sp->defaultForces();
        for (int i = 0; i < forces.size(); ++i) {
            std::cout << "  force." << i << "  " << forces[i].id.toStdString()
                      << (forces[i].enabled ? "" : "  (disabled)");
            if (!forces[i].values.isEmpty())
                std::cout << "  "
                          << QJsonDocument(QJsonObject::fromVariantMap(forces[i].values))
                                 .toJson(QJsonDocument::Compact)
                                 .toStdString();
            std::cout << "\n";
        }
        std::cout << "simulation settings (simulation.<key>, defaults of this scene):\n";
        printSchemaText(sceneSimulationSchema(reg.defaultSimulation(sp)));
    }
    return 0;
}

int runNew(const std::vector<std::string>& args) {
    ArgParser p(expandShort(args), {"output"}, {});
    if (p.positional().size() != 1)
        throw UsageError("expected one scene id: telar-cli new SCENE_ID -o FILE");
    if (!p.value("output"))
        throw UsageError("-o FILE is required: telar-cli new SCENE_ID -o FILE");
    const QString id = QString::fromStdString(p.positional()[0]);
    const QString out = QString::fromStdString(*p.value("output"));
    PluginRegistry reg;
    loadPlugins(reg);
    const Result<SceneDescription> made = makeDefaultDescription(reg, id);
    if (!made)
        usageError(made.error() + failureHint(reg));
    const SceneDescription& d = *made;
    if (const Status usable = SafeFile::checkDestination(out); !usable) {
        if (usable.ioError())
            throw IoError(usable.error().toStdString());
        usageError(usable.error());
    }
    if (const Status written = SceneFile::write(out, d, reg); !written)
        throw IoError(written.error().toStdString());
    std::cout << "wrote " << out.toStdString() << " (scene " << id.toStdString() << ", "
              << d.forces.size() << " forces)\n";
    return 0;
}

namespace {

/// A progress line on a terminal (stderr), redrawn at most twice a second once a run has
/// taken more than a second; nothing when stderr is not a terminal (logs, pipes).
class RunProgress {
public:
    RunProgress(double start, double duration)
        : start_(start), duration_(duration), tty_(isatty(STDERR_FILENO) != 0) {
        clock_.start();
    }
    void update(double t) {
        if (!tty_ || clock_.elapsed() < 1000 || clock_.elapsed() - lastMs_ < 500)
            return;
        lastMs_ = clock_.elapsed();
        const double done = duration_ > 0 ? (t - start_) / duration_ : 1.0;
        const double wall = double(lastMs_) * 1e-3;
        const double left = done > 0 ? wall * (1.0 - done) / done : 0.0;
        std::fprintf(stderr, "\rrunning: %.3f of %.3f s simulated (%d%%), about %.0f s left   ",
                     t - start_, duration_, int(done * 100.0), left);
        std::fflush(stderr);
        shown_ = true;
    }
    void done() {
        if (shown_)
            std::fputc('\n', stderr);
    }

private:
    double start_, duration_;
    bool tty_;
    bool shown_ = false;
    QElapsedTimer clock_;
    qint64 lastMs_ = 0;
};

/// A scene id or a .telar file.
SceneDescription loadScene(const PluginRegistry& reg, const QString& what, QStringList* warnings) {
    const QFileInfo fi(what);
    const bool looksLikeFile =
        what.endsWith(QLatin1String(".telar")) || what.contains(QLatin1Char('/'));
    // A scene id wins over a file of the same name in the current folder.
    if (looksLikeFile || (fi.exists() && !reg.scene(what))) {
        const Result<SceneFile::Contents> r = SceneFile::read(what, reg);
        if (r.ioError())
            throw IoError(r.error().toStdString());
        if (!r)
            usageError(r.error() + (r.error().contains(QLatin1String("unknown")) ? failureHint(reg)
                                                                                 : QString()));
        *warnings << r->warnings;
        return r->description;
    }
    if (!reg.scene(what))
        usageError(tr("\"%1\" is neither a scene id (available: %2) nor a scene file%3")
                       .arg(what, availableScenes(reg), failureHint(reg)));
    const Result<SceneDescription> d = makeDefaultDescription(reg, what);
    if (!d)
        usageError(d.error());
    return *d;
}

struct PlannedAction {
    double time;
    QString id;
    std::optional<bool> on;
    QString text; ///< as given, for messages
};

PlannedAction parseAction(const std::string& text) {
    const QString t = QString::fromStdString(text);
    const QStringList parts = t.split(QLatin1Char(':'));
    if (parts.size() < 2 || parts.size() > 3 || parts[1].isEmpty())
        usageError(tr("--action %1: expected T:ID or T:ID:on|off (e.g. 2.5:cut-wind)").arg(t));
    const auto time = parseDouble(parts[0].toStdString());
    if (!time || *time < 0)
        usageError(tr("--action %1: \"%2\" is not a time in seconds >= 0").arg(t, parts[0]));
    PlannedAction a{*time, parts[1], std::nullopt, t};
    if (parts.size() == 3) {
        if (parts[2] == QLatin1String("on"))
            a.on = true;
        else if (parts[2] == QLatin1String("off"))
            a.on = false;
        else
            usageError(tr("--action %1: \"%2\" is not on or off").arg(t, parts[2]));
    }
    return a;
}

/// Applies every --set. A value may only be valid together with another one (a larger
/// grid with a smaller spacing...): values refused are retried after the others, so their
/// order on the command line does not matter; what is still refused names its --set.
void applySettings(const PluginRegistry& reg, const SceneDescription& d, Runner& runner,
                   const std::vector<std::string>& settings) {
    struct Pending {
        QString given, key, value;
    };
    std::vector<Pending> pending;
    for (const std::string& kv : settings) {
        const QString s = QString::fromStdString(kv);
        const int eq = s.indexOf(QLatin1Char('='));
        if (eq <= 0)
            usageError(tr("--set %1: expected KEY=VALUE (e.g. scene.columns=32, "
                          "simulation.dt=0.001, force.2.velocity=[8,0,0] for the flag's wind; "
                          "telar-cli schema SCENE lists a scene's keys and forces)")
                           .arg(s));
        QString key = s.left(eq).trimmed();
        // A bare scene parameter name is accepted as scene.<key>.
        if (!key.contains(QLatin1Char('.')) && reg.scene(d.sceneId)->schema().find(key))
            key = QStringLiteral("scene.") + key;
        pending.push_back({s, key, s.mid(eq + 1)});
    }
    while (!pending.empty()) {
        std::vector<Pending> refused;
        QString firstError;
        for (const Pending& v : pending) {
            if (const auto set = runner.setValueText(v.key, v.value); !set) {
                if (refused.empty())
                    firstError = tr("--set %1: %2").arg(v.given, set.error());
                refused.push_back(v);
            }
        }
        if (refused.size() == pending.size())
            usageError(firstError);
        pending = std::move(refused);
    }
}

/// Pairs of cloth triangles passing through each other (issue 15), counted every 1/60 s
/// of simulated time during a run and at its end; the counting time is kept apart so
/// that it can be taken out of the run's wall time.
struct IntersectionFigures {
    static constexpr double kEvery = 1.0 / 60.0; ///< s of simulated time between counts
    physics::IntersectionCount now;
    std::size_t peakTotal = 0;
    std::vector<std::size_t> peakPerPair;
    double next = -1.0; ///< simulated time of the next count; < 0 before the first
    double wall = 0.0;  ///< s spent counting

    void count(const Runner& r) {
        QElapsedTimer t;
        t.start();
        now = physics::countIntersections(r.world().cloths(), r.world().state().x);
        peakTotal = std::max(peakTotal, now.total);
        peakPerPair.resize(now.perPair.size(), 0);
        for (std::size_t k = 0; k < now.perPair.size(); ++k)
            peakPerPair[k] = std::max(peakPerPair[k], now.perPair[k]);
        wall += static_cast<double>(t.nsecsElapsed()) * 1e-9;
    }
    void sample(const Runner& r) {
        if (r.time() + 1e-12 < next)
            return;
        count(r);
        next = r.time() + kEvery;
    }
    void finish(const Runner& r) { count(r); }
    /// intersections, peakIntersections, and per pair of cloths (a cloth with itself too).
    void addTo(QJsonObject& o, const Runner& r) const {
        o[QStringLiteral("intersections")] = static_cast<qint64>(now.total);
        o[QStringLiteral("peakIntersections")] = static_cast<qint64>(peakTotal);
        const auto& cloths = r.world().cloths();
        const std::size_t n = cloths.size();
        QJsonArray pairs;
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = a; b < n; ++b) {
                const std::size_t k = a * n + b;
                pairs.append(QJsonObject{
                    {QStringLiteral("a"), QString::fromStdString(cloths[a].name)},
                    {QStringLiteral("b"), QString::fromStdString(cloths[b].name)},
                    {QStringLiteral("intersections"),
                     static_cast<qint64>(k < now.perPair.size() ? now.perPair[k] : 0)},
                    {QStringLiteral("peakIntersections"),
                     static_cast<qint64>(k < peakPerPair.size() ? peakPerPair[k] : 0)}});
            }
        o[QStringLiteral("clothPairs")] = pairs;
    }
};

QJsonObject summaryJson(const QString& scene, const Runner& r, const RunSummary& s, double wall,
                        const QStringList& warnings) {
    QJsonArray cloths, bodies, warn;
    for (const auto& c : s.cloths)
        cloths.append(QJsonObject{{QStringLiteral("name"), c.name},
                                  {QStringLiteral("centroid"), vec3Json(c.centroid)},
                                  {QStringLiteral("boxMin"), vec3Json(c.boxMin)},
                                  {QStringLiteral("boxMax"), vec3Json(c.boxMax)}});
    for (std::size_t i = 0; i < s.bodies.size(); ++i)
        bodies.append(QJsonObject{
            {QStringLiteral("name"), i < r.world().bodies().size()
                                         ? QString::fromStdString(r.world().bodies()[i].name)
                                         : QString()},
            {QStringLiteral("position"), vec3Json(s.bodies[i])}});
    for (const QString& w : warnings)
        warn.append(w);
    // What the user added, pinned and dragged: the scene file's own entries.
    QJsonArray objects, pins, drags;
    for (const SceneObject& obj : r.description().objects)
        objects.append(objectJson(obj));
    for (const PinEdit& p : r.description().pins)
        pins.append(QJsonObject{{QStringLiteral("cloth"), p.cloth},
                                {QStringLiteral("column"), p.column},
                                {QStringLiteral("row"), p.row},
                                {QStringLiteral("pinned"), p.pinned}});
    for (const DragEvent& e : r.description().drags)
        drags.append(dragEventJson(e));
    const double physicsSteps = static_cast<double>(s.steps) * r.description().simulation.substeps;
    QJsonObject o{{QStringLiteral("scene"), scene},
                  {QStringLiteral("particles"), static_cast<qint64>(s.particles)},
                  {QStringLiteral("steps"), static_cast<qint64>(s.steps)},
                  {QStringLiteral("physicsSteps"), physicsSteps},
                  {QStringLiteral("simulated"), s.simulated},
                  {QStringLiteral("wall"), wall},
                  {QStringLiteral("stepsPerSecond"), wall > 0 ? physicsSteps / wall : 0.0},
                  {QStringLiteral("lowestY"), s.lowestY},
                  {QStringLiteral("highestY"), s.highestY},
                  {QStringLiteral("maxStrain"), s.maxStrain},
                  {QStringLiteral("peakStrain"), s.peakStrain},
                  {QStringLiteral("warnStrain"), s.warnStrain},
                  {QStringLiteral("strainWarning"), s.strainWarning},
                  {QStringLiteral("kineticEnergy"), s.kineticEnergy},
                  {QStringLiteral("maxPenetration"), s.maxPenetration},
                  {QStringLiteral("healthy"), s.healthy},
                  {QStringLiteral("cloths"), cloths},
                  {QStringLiteral("bodies"), bodies},
                  {QStringLiteral("objects"), objects},
                  {QStringLiteral("pins"), pins},
                  {QStringLiteral("drags"), drags},
                  {QStringLiteral("warnings"), warn}};
    if (!s.healthy)
        o[QStringLiteral("issue")] = s.issue;
    return o;
}

void printSummaryText(const QString& scene, const Runner& r, const RunSummary& s, double wall) {
    const double physicsSteps = static_cast<double>(s.steps) * r.description().simulation.substeps;
    std::cout << "scene                " << scene.toStdString() << "\n"
              << "particles            " << s.particles << "\n"
              << "steps                " << s.steps << " (" << fmt(physicsSteps, 12)
              << " physics steps)\n"
              << "simulated            " << fmt(s.simulated) << " s\n"
              << "wall                 " << fmt(wall, 4) << " s\n"
              << "steps/s              " << fmt(wall > 0 ? physicsSteps / wall : 0.0, 4)
              << " (physics steps per wall second)\n"
              << "lowest y             " << fmt(s.lowestY) << " m\n"
              << "highest y            " << fmt(s.highestY) << " m\n"
              << "peak strain          " << fmt(s.peakStrain, 4) << " (after any physics step)\n"
              << "largest strain       " << fmt(s.maxStrain, 4)
              << (s.strainWarning ? "  WARNING: above the warning level " + fmt(s.warnStrain, 4) +
                                        " (simulation.warnStrain); real cloth tears long before"
                                  : std::string())
              << "\n"
              << "kinetic energy       " << fmt(s.kineticEnergy, 4) << " J\n"
              << "deepest penetration  " << fmt(s.maxPenetration, 4) << " m\n"
              << "healthy              " << (s.healthy ? "yes" : "no") << "\n";
    for (const auto& c : s.cloths)
        std::cout << "cloth '" << c.name.toStdString() << "'  centroid " << vec3Text(c.centroid)
                  << "  box " << vec3Text(c.boxMin) << " to " << vec3Text(c.boxMax) << "\n";
    for (std::size_t i = 0; i < s.bodies.size(); ++i)
        std::cout << "body '"
                  << (i < r.world().bodies().size() ? r.world().bodies()[i].name : std::string())
                  << "'  position " << vec3Text(s.bodies[i]) << "\n";
}

} // namespace

int runRun(const std::vector<std::string>& args) {
    ArgParser p(args, {"duration", "fps", "record", "set", "action", "threads"}, {"json"},
                {"set", "action"});
    if (p.positional().size() != 1)
        throw UsageError("expected one scene id or file: telar-cli run SCENE_ID|FILE [options]");
    const double duration = p.number("duration", 5.0, 0.0, 3600.0, true);
    // Results do not depend on it (every parallel loop is deterministic), only the speed.
    physics::setThreadCount(p.integer("threads", 1, 1, 64));
    const double fps = p.number("fps", 30.0, 0.0, 1000.0, true);
    const std::string recordPath = p.string("record", "");
    if (p.value("record") && recordPath.empty())
        throw UsageError("--record needs a file name (OUT.telarrec)");

    PluginRegistry reg;
    loadPlugins(reg);
    const QString what = QString::fromStdString(p.positional()[0]);
    QStringList warnings;
    const SceneDescription d = loadScene(reg, what, &warnings);
    Runner runner(reg);
    if (const Status loaded = runner.load(d); !loaded)
        usageError(loaded.error());
    for (const QString& w : runner.warnings())
        if (!warnings.contains(w) && !std::any_of(warnings.begin(), warnings.end(),
                                                  [&](const QString& x) { return x.endsWith(w); }))
            warnings << w;

    applySettings(reg, d, runner, p.values("set"));

    // Actions in time order; a toggle without :on|off flips the state it had before (at
    // first the scene's own, e.g. the flags' wind as the scene starts).
    std::vector<PlannedAction> planned;
    for (const std::string& a : p.values("action"))
        planned.push_back(parseAction(a));
    std::stable_sort(
        planned.begin(), planned.end(),
        [](const PlannedAction& a, const PlannedAction& b) { return a.time < b.time; });
    const double endTime = runner.time() + duration;
    // An action fires before the first step that starts at or after its time; the last step
    // starts one dt before the end, so an action after that start never happens.
    const double dt = runner.description().simulation.dt;
    const double steps = std::max(1.0, std::ceil(duration / dt - 1e-9));
    const double lastStart = runner.time() + (steps - 1.0) * dt;
    std::map<QString, bool> toggles;
    for (const PlannedAction& a : planned) {
        if (a.time > lastStart + 1e-9 + dt * 1e-6)
            usageError(tr("--action %1: at %2 s, after the last step of the run starts (%3 s: "
                          "--duration %4 s ends at %5 s, in steps of simulation.dt = %6 s); it "
                          "would never happen")
                           .arg(a.text)
                           .arg(a.time)
                           .arg(lastStart, 0, 'g', 10)
                           .arg(duration)
                           .arg(endTime)
                           .arg(dt, 0, 'g', 6));
        bool on = a.on.value_or(true);
        if (!toggles.count(a.id))
            toggles[a.id] = runner.actionState(a.id);
        for (const SceneAction& sa : runner.actions())
            if (sa.id == a.id && sa.kind == SceneAction::Kind::Toggle && !a.on)
                on = !toggles[a.id];
        toggles[a.id] = on;
        if (const Status s = runner.scheduleAction(a.time, a.id, on); !s)
            usageError(QStringLiteral("--action %1: ").arg(a.text) + s.error());
    }

    for (const QString& w : warnings)
        std::cerr << "telar-cli run: warning: " << printable(w).toStdString() << "\n";

    // Bounded work: a tiny dt would otherwise run for days without a word.
    if (const QString bad = runLengthProblem(runner.description().simulation, duration);
        !bad.isEmpty())
        usageError(bad);
    // One frame per step at most: an --fps above 1/dt would label the file wrongly.
    const double recordFps = RunRecorder::recordableFps(fps, runner.description().simulation.dt);
    if (!recordPath.empty() && recordFps < fps)
        std::cerr << "telar-cli run: warning: --fps " << fps << " is above one frame per step "
                  << "(1/dt = " << fmt(recordFps) << " fps): recording at " << fmt(recordFps)
                  << " fps\n";

    // The loop is runScene(): a recorder adds its per-step callback there.
    QElapsedTimer timer;
    timer.start();
    RunRecorder recorder;
    if (!recordPath.empty()) {
        const Status started =
            recorder.start(runner, reg, QString::fromStdString(recordPath), recordFps);
        if (!started) {
            std::cerr << "telar-cli run: --record " << printable(started.error()).toStdString()
                      << "\n";
            return recorder.ioError() ? kExitIo : kExitBadInput;
        }
    }
    RunProgress progress(runner.time(), duration);
    bool recordFailed = false;
    IntersectionFigures crossings;
    const auto issue = runSceneWhile(runner, duration, [&](const Runner& r) {
        progress.update(r.time());
        crossings.sample(r);
        // Stop at the first failed write: the rest of the run could not be kept.
        if (!recordPath.empty() && !recorder.afterStep(r)) {
            recordFailed = true;
            return false;
        }
        return true;
    });
    progress.done();
    if (recordFailed) {
        std::cerr << "telar-cli run: --record stopped at t = " << fmt(runner.time())
                  << " s: " << printable(recorder.error()).toStdString() << "\n";
        recorder.abort();
        return recorder.ioError() ? kExitIo : kExitBadInput;
    }
    // An unhealthy run still keeps the frames recorded up to the last healthy step.
    if (!recordPath.empty())
        if (const Status finished = recorder.finish(runner); !finished) {
            std::cerr << "telar-cli run: --record " << printable(finished.error()).toStdString()
                      << "\n";
            return recorder.ioError() ? kExitIo : kExitBadInput;
        }
    crossings.finish(runner);
    const double wall = static_cast<double>(timer.nsecsElapsed()) * 1e-9 - crossings.wall;
    const RunSummary s = runner.summary();
    const QString scene = d.sceneId;
    if (s.strainWarning) {
        const QString w = tr("the cloth stretched to %1 % strain, above the warning level of %2 % "
                             "(simulation.warnStrain): the result is not a believable cloth")
                              .arg(s.maxStrain * 100.0, 0, 'g', 3)
                              .arg(s.warnStrain * 100.0, 0, 'g', 3);
        warnings << w;
        std::cerr << "telar-cli run: warning: " << w.toStdString() << "\n";
    }
    if (p.flag("json")) {
        QJsonObject o = summaryJson(scene, runner, s, wall, warnings);
        crossings.addTo(o, runner);
        if (!recordPath.empty())
            o[QStringLiteral("recording")] =
                QJsonObject{{QStringLiteral("file"), QString::fromStdString(recordPath)},
                            {QStringLiteral("frames"), double(recorder.writer().frameCount())},
                            {QStringLiteral("fps"), recordFps},
                            {QStringLiteral("bytes"),
                             double(QFileInfo(QString::fromStdString(recordPath)).size())}};
        printJson(o);
    } else {
        printSummaryText(scene, runner, s, wall);
        std::cout << "intersections        " << crossings.now.total << " at the end, "
                  << crossings.peakTotal << " at most (triangle pairs passing through each "
                  << "other, every 1/60 s)\n";
        if (!recordPath.empty())
            std::cout << "recorded " << recorder.writer().frameCount() << " frames at " << recordFps
                      << " fps to " << recordPath << " ("
                      << QFileInfo(QString::fromStdString(recordPath)).size() << " bytes)\n";
    }
    if (issue) {
        std::cerr << "telar-cli run: "
                  << printable(QString::fromStdString(issue->message())).toStdString() << "\n";
        return kExitUnhealthy;
    }
    return kExitOk;
}

} // namespace telar::cli
