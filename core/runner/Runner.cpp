#include "Runner.h"

#include "RunScene.h"
#include "physics/Normals.h"
#include "physics/Random.h"
#include "plugin/PluginRegistry.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace telar {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("Runner", s);
}

bool setErr(QString* error, const QString& msg) {
    if (error)
        *error = msg;
    return false;
}

/// A force's own seed: the simulation seed mixed with its index, so that two wind
/// instances in one scene gust independently while the same file always gusts the same.
quint64 mixSeed(quint64 seed, int index) {
    physics::SplitMix64 r(seed ^ (0xD1B54A32D192ED03ull * static_cast<quint64>(index + 1)));
    return r.next();
}

/// Tolerance when comparing simulated times (sums of dt drift by a few ulps).
double timeEps(double dt) {
    return 1e-9 + dt * 1e-6;
}

struct Built {
    std::unique_ptr<physics::World> world;
    SceneLook look;
    std::unique_ptr<SceneController> controller;
    std::size_t baseForces = 0; ///< forces the scene itself put in the world
};

struct Scheduled {
    double time;
    QString id;
    bool on;
    bool fired = false;
};

QString forceList(const SceneDescription& d) {
    QStringList parts;
    for (int i = 0; i < d.forces.size(); ++i)
        parts << QStringLiteral("%1 %2").arg(i).arg(d.forces[i].id);
    return parts.isEmpty() ? tr("the scene has no forces")
                           : tr("the scene has %1: %2")
                                 .arg(d.forces.size())
                                 .arg(parts.join(QStringLiteral(", ")));
}

QString keyList(const ParamSchema& s, const QStringList& extra = {}) {
    QStringList keys = extra;
    for (const ParamSpec& p : s.specs())
        keys << p.key;
    return keys.join(QStringLiteral(", "));
}

} // namespace

struct Runner::Impl {
    explicit Impl(const PluginRegistry& r) : reg(r) {
        b.world = std::make_unique<physics::World>();
    }

    const PluginRegistry& reg;
    Built b;
    std::vector<Scheduled> schedule; // sorted by time
    std::vector<std::pair<QString, bool>> queue;
    std::map<QString, bool> actionStates;
    std::uint64_t steps = 0;
    double wall = 0.0; // s spent stepping
    double stepsPerSecond = 0.0;
    double secondsPerStep = 0.0; ///< moving average of wall seconds per physics step
    double runMaxStrain = 0.0;
    double runPeakStrain = 0.0; ///< largest structural strain after any physics step
    QStringList warnings;
    mutable std::vector<physics::Vec3> normals; // snapshot scratch

    std::unique_ptr<physics::Force> createForce(const SceneDescription& d, int i,
                                                QString* error) const {
        const ForceInstance& f = d.forces[i];
        const ForcePlugin* fp = reg.force(f.id);
        if (!fp) {
            setErr(error, tr("force.%1: unknown force \"%2\" (available: %3)")
                              .arg(i)
                              .arg(f.id, availableForces(reg)));
            return nullptr;
        }
        std::unique_ptr<physics::Force> force;
        try {
            force = fp->create(f.values, mixSeed(d.simulation.seed, i));
        } catch (const std::exception& e) {
            setErr(error, tr("force.%1 (%2): %3").arg(i).arg(f.id, QString::fromUtf8(e.what())));
            return nullptr;
        } catch (...) {
            setErr(error, tr("force.%1 (%2): the plugin failed").arg(i).arg(f.id));
            return nullptr;
        }
        if (!force)
            setErr(error, tr("force.%1 (%2): the plugin created no force").arg(i).arg(f.id));
        return force;
    }

    /// Creates every enabled force of d, in order.
    bool createForces(const SceneDescription& d, std::vector<std::unique_ptr<physics::Force>>* out,
                      QString* error) const {
        for (int i = 0; i < d.forces.size(); ++i) {
            if (!d.forces[i].enabled)
                continue;
            auto f = createForce(d, i, error);
            if (!f)
                return false;
            out->push_back(std::move(f));
        }
        return true;
    }

    /// The scene's integrator with its knobs (solverSubsteps, solverIterations, longRange).
    static std::unique_ptr<physics::Integrator> makeIntegrator(const SimulationSettings& s) {
        return physics::makeIntegrator(s.integrator.toStdString(), solverSettings(s));
    }

    bool build(const SceneDescription& d, Built* out, QString* error) const {
        const ScenePlugin* sp = reg.scene(d.sceneId);
        if (!sp)
            return setErr(error, tr("scene.id: unknown scene \"%1\" (available: %2)")
                                     .arg(d.sceneId, availableScenes(reg)));
        SceneInstance inst;
        try {
            inst = sp->build(d.values);
        } catch (const std::exception& e) {
            return setErr(error,
                          tr("scene \"%1\": %2").arg(d.sceneId, QString::fromUtf8(e.what())));
        } catch (...) {
            return setErr(error, tr("scene \"%1\": the plugin failed to build it").arg(d.sceneId));
        }
        if (!inst.world)
            return setErr(error, tr("scene \"%1\": the plugin built no world").arg(d.sceneId));
        out->baseForces = inst.world->forces().size();
        std::vector<std::unique_ptr<physics::Force>> forces;
        if (!createForces(d, &forces, error))
            return false;
        for (auto& f : forces)
            inst.world->addForce(std::move(f));
        auto integ = makeIntegrator(d.simulation);
        if (!integ)
            return setErr(error, tr("simulation.integrator: unknown integrator \"%1\" (one of %2)")
                                     .arg(d.simulation.integrator,
                                          knownIntegrators().join(QStringLiteral(", "))));
        inst.world->setIntegrator(std::move(integ));
        inst.world->setStrainLimit(d.simulation.strainLimit);
        inst.world->healthLimits().maxStretchRatio = 1.0 + d.simulation.unhealthyStrain;
        inst.world->finalize();
        out->world = std::move(inst.world);
        out->look = std::move(inst.look);
        out->controller = std::move(inst.controller);
        return true;
    }

    void install(Built&& nb) {
        // The controller may point into the world: drop it first.
        b.controller.reset();
        b.world.reset();
        b = std::move(nb);
        steps = 0;
        wall = 0.0;
        stepsPerSecond = 0.0;
        secondsPerStep = 0.0;
        runMaxStrain = 0.0;
        runPeakStrain = 0.0;
        queue.clear();
        actionStates.clear();
        for (Scheduled& s : schedule)
            s.fired = false;
    }

    int slotOf(const SceneDescription& d, int index) const {
        if (index < 0 || index >= d.forces.size() || !d.forces[index].enabled)
            return -1;
        int slot = static_cast<int>(b.baseForces);
        for (int j = 0; j < index; ++j)
            if (d.forces[j].enabled)
                ++slot;
        return slot;
    }

    /// Replaces all description forces in the world by fresh ones made from nd.
    bool replaceForces(const SceneDescription& old, const SceneDescription& nd, QString* error) {
        std::vector<std::unique_ptr<physics::Force>> fresh;
        if (!createForces(nd, &fresh, error))
            return false;
        auto& list = b.world->forces();
        int oldCount = 0;
        for (const ForceInstance& f : old.forces)
            oldCount += f.enabled ? 1 : 0;
        const auto first = list.begin() + static_cast<std::ptrdiff_t>(b.baseForces);
        // Keep the on/off state a controller gave to a force that is still the same one.
        int k = 0;
        for (int i = 0; i < nd.forces.size(); ++i) {
            if (!nd.forces[i].enabled)
                continue;
            const int os = slotOf(old, i);
            if (os >= 0 && i < old.forces.size() && old.forces[i].id == nd.forces[i].id &&
                static_cast<std::size_t>(os) < list.size())
                fresh[k]->setActive(list[os]->isActive());
            ++k;
        }
        list.erase(first, first + std::min<std::ptrdiff_t>(oldCount, list.end() - first));
        list.insert(list.begin() + static_cast<std::ptrdiff_t>(b.baseForces),
                    std::make_move_iterator(fresh.begin()), std::make_move_iterator(fresh.end()));
        return true;
    }
};

Runner::Runner(const PluginRegistry& registry) : d_(std::make_unique<Impl>(registry)) {}

Runner::~Runner() {
    if (d_) {
        d_->b.controller.reset();
        d_->b.world.reset();
    }
}

bool Runner::load(const SceneDescription& d, QString* error) {
    SceneDescription v = d;
    QStringList warnings;
    if (!validateDescription(d_->reg, &v, error, &warnings))
        return false;
    Built nb;
    if (!d_->build(v, &nb, error))
        return false;
    d_->schedule.clear();
    d_->install(std::move(nb));
    desc_ = v;
    actions_ = d_->reg.scene(v.sceneId)->actions();
    issue_.reset();
    log_.clear();
    d_->warnings = warnings;
    return true;
}

bool Runner::reset(QString* error) {
    if (desc_.sceneId.isEmpty())
        return setErr(error, tr("no scene loaded"));
    Built nb;
    if (!d_->build(desc_, &nb, error))
        return false;
    d_->install(std::move(nb));
    issue_.reset();
    log_.clear();
    return true;
}

physics::World& Runner::world() {
    return *d_->b.world;
}
const physics::World& Runner::world() const {
    return *d_->b.world;
}
const SceneLook& Runner::look() const {
    return d_->b.look;
}
double Runner::time() const {
    return d_->b.world->time();
}
SceneController* Runner::controller() {
    return d_->b.controller.get();
}
bool Runner::actionState(const QString& id) const {
    if (const SceneController* c = d_->b.controller.get())
        if (const std::optional<bool> state = c->toggleState(id))
            return *state;
    auto it = d_->actionStates.find(id);
    return it != d_->actionStates.end() && it->second;
}
std::uint64_t Runner::steps() const {
    return d_->steps;
}
const QStringList& Runner::warnings() const {
    return d_->warnings;
}
int Runner::worldForceSlot(int index) const {
    return d_->slotOf(desc_, index);
}

std::optional<physics::HealthIssue> Runner::step() {
    if (issue_)
        return issue_;
    if (desc_.sceneId.isEmpty())
        return std::nullopt;
    physics::World& w = *d_->b.world;
    SceneController* c = d_->b.controller.get();
    const double t = w.time();
    const double dt = desc_.simulation.dt;
    const int n = std::max(1, desc_.simulation.substeps);

    for (Scheduled& s : d_->schedule)
        if (!s.fired && s.time <= t + timeEps(dt)) {
            s.fired = true;
            d_->queue.emplace_back(s.id, s.on);
        }
    for (const auto& [id, on] : d_->queue) {
        if (c)
            c->action(w, id, on);
        d_->actionStates[id] = on;
        log_.push_back(ActionEvent{t, id, on});
    }
    d_->queue.clear();

    QElapsedTimer timer;
    timer.start();
    if (c)
        c->update(w, t, dt);
    const double h = dt / n;
    int done = 0;
    for (; done < n; ++done) {
        if (auto bad = w.step(h)) {
            issue_ = bad;
            break;
        }
        // The health check measured it: free, and it sees the peaks between dt steps.
        d_->runPeakStrain = std::max(d_->runPeakStrain, w.lastMaxStrain());
    }
    const double secs = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    d_->wall += secs;
    if (secs > 0.0 && done > 0) {
        // Average the time per step, not the rate: a mean of instantaneous rates is
        // dominated by the fast steps and overstates the rate when the thread is preempted.
        const double perStep = secs / done;
        d_->secondsPerStep =
            d_->secondsPerStep == 0.0 ? perStep : 0.9 * d_->secondsPerStep + 0.1 * perStep;
        d_->stepsPerSecond = 1.0 / d_->secondsPerStep;
    }
    if (issue_)
        return issue_;
    ++d_->steps;
    d_->runMaxStrain = std::max(d_->runMaxStrain, w.maxStrain());
    return std::nullopt;
}

std::optional<physics::HealthIssue> Runner::advanceTo(double t) {
    if (desc_.sceneId.isEmpty() || !std::isfinite(t))
        return issue_;
    const double eps = timeEps(desc_.simulation.dt);
    while (!issue_ && time() < t - eps)
        if (auto bad = step())
            return bad;
    return issue_;
}

namespace {
const SceneAction* findAction(const QList<SceneAction>& actions, const QString& id) {
    for (const SceneAction& a : actions)
        if (a.id == id)
            return &a;
    return nullptr;
}
QString actionList(const QList<SceneAction>& actions) {
    QStringList ids;
    for (const SceneAction& a : actions)
        ids << a.id;
    return ids.join(QStringLiteral(", "));
}
} // namespace

bool Runner::action(const QString& id, bool on, QString* error) {
    if (!findAction(actions_, id))
        return setErr(
            error,
            actions_.isEmpty()
                ? tr("unknown action \"%1\" (scene \"%2\" has no actions)").arg(id, desc_.sceneId)
                : tr("unknown action \"%1\" (scene \"%2\" has: %3)")
                      .arg(id, desc_.sceneId, actionList(actions_)));
    d_->queue.emplace_back(id, on);
    return true;
}

bool Runner::scheduleAction(double t, const QString& id, bool on, QString* error) {
    if (!findAction(actions_, id))
        return action(id, on, error); // same message
    if (!std::isfinite(t) || t < 0.0)
        return setErr(
            error, tr("action \"%1\": time %2 is not a time >= 0 s").arg(id, QString::number(t)));
    auto& s = d_->schedule;
    auto pos = std::upper_bound(s.begin(), s.end(), t,
                                [](double v, const Scheduled& e) { return v < e.time; });
    s.insert(pos, Scheduled{t, id, on});
    return true;
}

namespace {
const QString kPathHelp =
    QStringLiteral("use scene.<key>, force.<index>.<key>, force.<index>.enabled or "
                   "simulation.integrator|dt|substeps|seed|solverSubsteps|solverIterations|"
                   "longRange|multilevel|strainLimit");

/// Splits "force.<i>.<key>" into index and key; false + message if malformed.
bool splitForcePath(const QString& path, const SceneDescription& d, int* index, QString* key,
                    QString* error) {
    const QString rest = path.mid(6);
    const int dot = rest.indexOf(QLatin1Char('.'));
    const QString idx = dot < 0 ? rest : rest.left(dot);
    bool ok = false;
    const int i = idx.toInt(&ok);
    if (!ok || dot < 0 || rest.mid(dot + 1).isEmpty())
        return setErr(error, tr("%1: expected force.<index>.<key> (%2)").arg(path, forceList(d)));
    if (i < 0 || i >= d.forces.size())
        return setErr(error, tr("force.%1: no such force (%2)").arg(idx, forceList(d)));
    *index = i;
    *key = rest.mid(dot + 1);
    return true;
}
} // namespace

bool Runner::setValue(const QString& path, const QVariant& value, QString* error) {
    if (desc_.sceneId.isEmpty())
        return setErr(error, tr("%1: no scene loaded").arg(path));
    const PluginRegistry& reg = d_->reg;
    physics::World& w = *d_->b.world;

    if (path.startsWith(QLatin1String("scene."))) {
        const QString key = path.mid(6);
        const ParamSchema schema = reg.scene(desc_.sceneId)->schema();
        const ParamSpec* spec = schema.find(key);
        if (!spec)
            return setErr(error, tr("%1: unknown parameter of scene \"%2\" (known: %3)")
                                     .arg(path, desc_.sceneId, keyList(schema)));
        QVariant canon;
        if (auto e = schema.validate(key, value, &canon, QStringLiteral("scene.")))
            return setErr(error, *e);
        if (spec->apply == ApplyMode::Live && d_->b.controller &&
            d_->b.controller->applyLive(w, key, canon)) {
            desc_.values.insert(key, canon);
            return true;
        }
        SceneDescription nd = desc_;
        nd.values.insert(key, canon);
        Built nb;
        if (!d_->build(nd, &nb, error))
            return false;
        d_->install(std::move(nb));
        desc_ = nd;
        issue_.reset();
        log_.clear();
        return true;
    }

    if (path.startsWith(QLatin1String("force."))) {
        int i = 0;
        QString key;
        if (!splitForcePath(path, desc_, &i, &key, error))
            return false;
        SceneDescription nd = desc_;
        ForceInstance& f = nd.forces[i];
        if (key == QLatin1String("enabled")) {
            if (value.typeId() != QMetaType::Bool)
                return setErr(error, tr("%1: not true or false").arg(path));
            f.enabled = value.toBool();
        } else {
            const ForcePlugin* fp = reg.force(f.id);
            if (!fp)
                return setErr(error,
                              tr("force.%1: force plugin \"%2\" is not loaded").arg(i).arg(f.id));
            const ParamSchema schema = fp->schema();
            if (!schema.find(key))
                return setErr(error,
                              tr("%1: unknown parameter of force \"%2\" (known: %3)")
                                  .arg(path, f.id, keyList(schema, {QStringLiteral("enabled")})));
            QVariant canon;
            if (auto e = schema.validate(key, value, &canon, QStringLiteral("force.%1.").arg(i)))
                return setErr(error, *e);
            f.values.insert(key, canon);
        }
        // Live or not, a force is cheap: a fresh one replaces it at the same place.
        if (!d_->replaceForces(desc_, nd, error))
            return false;
        desc_ = nd;
        return true;
    }

    if (path.startsWith(QLatin1String("simulation."))) {
        const QString key = path.mid(11);
        SimulationSettings s = desc_.simulation;
        if (!setSimulationValue(&s, key, value, error))
            return false;
        SceneDescription nd = desc_;
        nd.simulation = s;
        if (key == QLatin1String("integrator") || key == QLatin1String("solverSubsteps") ||
            key == QLatin1String("solverIterations") || key == QLatin1String("longRange") ||
            key == QLatin1String("multilevel")) {
            // A knob is fixed when the solver is made: make it again. World holds positions
            // and velocities; a solver only keeps caches it rebuilds (XPBD's colouring, the
            // implicit solver's warm start), so a live edit runs like a load with the knob
            // (Runner.SolverKnobsChangeTheRun).
            w.setIntegrator(Impl::makeIntegrator(s));
        } else if (key == QLatin1String("strainLimit")) {
            w.setStrainLimit(s.strainLimit);
        } else if (key == QLatin1String("unhealthyStrain")) {
            w.healthLimits().maxStretchRatio = 1.0 + s.unhealthyStrain;
        } else if (key == QLatin1String("seed")) {
            if (!d_->replaceForces(desc_, nd, error))
                return false;
        }
        desc_ = nd;
        return true;
    }
    return setErr(error, tr("%1: unknown setting (%2)").arg(path, kPathHelp));
}

bool Runner::setValueText(const QString& path, const QString& text, QString* error) {
    if (desc_.sceneId.isEmpty())
        return setErr(error, tr("%1: no scene loaded").arg(path));
    const PluginRegistry& reg = d_->reg;
    if (path.startsWith(QLatin1String("scene."))) {
        const QString key = path.mid(6);
        const ParamSchema schema = reg.scene(desc_.sceneId)->schema();
        if (!schema.find(key))
            return setValue(path, text, error); // names the known keys
        QVariant v;
        if (auto e = schema.parse(key, text, &v, QStringLiteral("scene.")))
            return setErr(error, *e);
        return setValue(path, v, error);
    }
    if (path.startsWith(QLatin1String("force."))) {
        int i = 0;
        QString key;
        if (!splitForcePath(path, desc_, &i, &key, error))
            return false;
        if (key == QLatin1String("enabled")) {
            const QString t = text.trimmed();
            if (t == QLatin1String("true") || t == QLatin1String("on") || t == QLatin1String("1"))
                return setValue(path, true, error);
            if (t == QLatin1String("false") || t == QLatin1String("off") || t == QLatin1String("0"))
                return setValue(path, false, error);
            return setErr(error, tr("%1: \"%2\" is not true or false").arg(path, text));
        }
        const ForcePlugin* fp = reg.force(desc_.forces[i].id);
        const ParamSchema schema = fp ? fp->schema() : ParamSchema();
        if (!schema.find(key))
            return setValue(path, text, error);
        QVariant v;
        if (auto e = schema.parse(key, text, &v, QStringLiteral("force.%1.").arg(i)))
            return setErr(error, *e);
        return setValue(path, v, error);
    }
    if (path.startsWith(QLatin1String("simulation."))) {
        const QString key = path.mid(11);
        SimulationSettings s = desc_.simulation;
        if (!parseSimulationValue(&s, key, text, error))
            return false;
        return setValue(path, simulationValue(s, key), error);
    }
    return setValue(path, text, error);
}

bool Runner::applyDescription(const SceneDescription& d, QString* error) {
    SceneDescription nd = d;
    QStringList warnings;
    if (!validateDescription(d_->reg, &nd, error, &warnings))
        return false;
    if (desc_.sceneId.isEmpty() || nd.sceneId != desc_.sceneId)
        return load(nd, error);

    const ParamSchema schema = d_->reg.scene(nd.sceneId)->schema();
    bool rebuild = false;
    QStringList live;
    for (const ParamSpec& s : schema.specs()) {
        if (nd.values.value(s.key) == desc_.values.value(s.key))
            continue;
        if (s.apply == ApplyMode::Live && d_->b.controller)
            live << s.key;
        else
            rebuild = true;
    }
    if (!rebuild)
        for (const QString& k : live)
            if (!d_->b.controller->applyLive(*d_->b.world, k, nd.values.value(k))) {
                rebuild = true;
                break;
            }
    if (rebuild) {
        Built nb;
        if (!d_->build(nd, &nb, error))
            return false;
        d_->install(std::move(nb));
        desc_ = nd;
        issue_.reset();
        log_.clear();
        d_->warnings = warnings;
        return true;
    }
    if (nd.forces != desc_.forces || nd.simulation.seed != desc_.simulation.seed)
        if (!d_->replaceForces(desc_, nd, error))
            return false;
    const SimulationSettings& ns = nd.simulation;
    const SimulationSettings& os = desc_.simulation;
    if (ns.integrator != os.integrator || ns.solverSubsteps != os.solverSubsteps ||
        ns.solverIterations != os.solverIterations || ns.longRange != os.longRange ||
        ns.multilevel != os.multilevel)
        d_->b.world->setIntegrator(Impl::makeIntegrator(ns));
    if (ns.strainLimit != os.strainLimit)
        d_->b.world->setStrainLimit(ns.strainLimit);
    d_->b.world->healthLimits().maxStretchRatio = 1.0 + ns.unhealthyStrain;
    desc_ = nd;
    d_->warnings = warnings;
    return true;
}

FrameSnapshot Runner::snapshot() const {
    const physics::World& w = *d_->b.world;
    FrameSnapshot s;
    s.time = w.time();
    s.step = d_->steps;
    const auto& x = w.state().x;
    for (const physics::Cloth& c : w.cloths()) {
        FrameSnapshot::ClothFrame f;
        const std::size_t n = c.count();
        f.positions.resize(3 * n);
        f.normals.resize(3 * n);
        d_->normals.assign(n, physics::Vec3::Zero());
        if (c.first + n <= x.size()) {
            physics::computeNormals(c, x, d_->normals);
            for (std::size_t k = 0; k < n; ++k) {
                const physics::Vec3& p = x[c.first + k];
                const physics::Vec3& nn = d_->normals[k];
                for (int a = 0; a < 3; ++a) {
                    f.positions[3 * k + a] = static_cast<float>(p[a]);
                    f.normals[3 * k + a] = static_cast<float>(nn[a]);
                }
            }
        }
        s.cloths.push_back(std::move(f));
    }
    for (const physics::Body& b : w.bodies())
        s.bodies.push_back(FrameSnapshot::BodyFrame{b.x, b.radius});
    s.kineticEnergy = w.kineticEnergy();
    s.maxStrain = w.maxStrain();
    s.stepsPerSecond = d_->stepsPerSecond;
    s.healthy = !issue_.has_value();
    if (issue_)
        s.issue = QString::fromStdString(issue_->message());
    return s;
}

RunSummary Runner::summary() const {
    const physics::World& w = *d_->b.world;
    RunSummary r;
    const auto& x = w.state().x;
    r.particles = x.size();
    r.steps = d_->steps;
    r.simulated = w.time();
    r.wall = d_->wall;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const physics::Vec3& p : x) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
    }
    r.lowestY = x.empty() ? 0.0 : lo;
    r.highestY = x.empty() ? 0.0 : hi;
    r.maxStrain = std::max(d_->runMaxStrain, w.maxStrain());
    r.peakStrain = std::max(d_->runPeakStrain, r.maxStrain);
    r.warnStrain = desc_.simulation.warnStrain;
    r.strainWarning = r.maxStrain > r.warnStrain;
    r.kineticEnergy = w.kineticEnergy();
    r.maxPenetration = std::max(w.collisionStats().maxPenetrationAfter, w.maxPenetration());
    r.healthy = !issue_.has_value();
    if (issue_)
        r.issue = QString::fromStdString(issue_->message());
    for (const physics::Cloth& c : w.cloths()) {
        RunSummary::ClothSummary cs;
        cs.name = QString::fromStdString(c.name);
        cs.centroid = physics::Vec3::Zero();
        cs.boxMin = physics::Vec3::Constant(std::numeric_limits<double>::infinity());
        cs.boxMax = -cs.boxMin;
        const std::size_t n = c.count();
        for (std::size_t k = 0; k < n && c.first + k < x.size(); ++k) {
            const physics::Vec3& p = x[c.first + k];
            cs.centroid += p;
            cs.boxMin = cs.boxMin.cwiseMin(p);
            cs.boxMax = cs.boxMax.cwiseMax(p);
        }
        if (n > 0)
            cs.centroid /= static_cast<double>(n);
        else
            cs.boxMin = cs.boxMax = physics::Vec3::Zero();
        r.cloths.push_back(cs);
    }
    for (const physics::Body& b : w.bodies())
        r.bodies.push_back(b.x);
    return r;
}

std::optional<physics::HealthIssue> runScene(Runner& runner, double duration,
                                             const std::function<void(const Runner&)>& perStep) {
    return runSceneWhile(runner, duration, [&](const Runner& r) {
        if (perStep)
            perStep(r);
        return true;
    });
}

std::optional<physics::HealthIssue>
runSceneWhile(Runner& runner, double duration, const std::function<bool(const Runner&)>& perStep) {
    if (runner.description().sceneId.isEmpty() || !std::isfinite(duration))
        return runner.issue();
    const double end = runner.time() + duration;
    const double eps = timeEps(runner.description().simulation.dt);
    while (runner.healthy() && runner.time() < end - eps) {
        if (auto bad = runner.step())
            return bad;
        if (perStep && !perStep(runner))
            break;
    }
    return runner.issue();
}

QString runLengthProblem(const SimulationSettings& s, double duration) {
    if (!(duration >= 0.0))
        return tr("--duration %1: not a duration").arg(duration);
    const double steps = std::ceil(duration / s.dt - 1e-9);
    const double physicsSteps = steps * std::max(1, s.substeps);
    if (std::isfinite(physicsSteps) && physicsSteps <= kMaxRunPhysicsSteps)
        return {};
    return tr("simulation.dt=%1 s with %2 substeps for %3 s would take %4 physics steps; a run "
              "may take at most %5 (raise simulation.dt, lower simulation.substeps or shorten "
              "--duration)")
        .arg(s.dt, 0, 'g', 6)
        .arg(s.substeps)
        .arg(duration, 0, 'g', 6)
        .arg(physicsSteps, 0, 'g', 3)
        .arg(kMaxRunPhysicsSteps, 0, 'g', 3);
}

} // namespace telar
