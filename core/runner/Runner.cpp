#include "Runner.h"

#include "ActionSchedule.h"
#include "ManualInput.h"
#include "RunScene.h"
#include "plugin/PluginRegistry.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <map>

namespace telar {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("Runner", s);
}

/// Tolerance when comparing simulated times (sums of dt drift by a few ulps).
double timeEps(double dt) {
    return 1e-9 + dt * 1e-6;
}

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

/// The text path as a ParamPath; a malformed force path names the scene's forces.
Result<ParamPath> parsePath(const QString& path, const SceneDescription& d) {
    Result<ParamPath> p = ParamPath::parse(path);
    if (!p && path.startsWith(QLatin1String("force.")))
        return Result<ParamPath>::failure(
            tr("%1: expected force.<index>.<key> (%2)").arg(path, forceListText(d)));
    return p;
}

} // namespace

struct Runner::Impl {
    explicit Impl(const PluginRegistry& r) : reg(r), assembly(r) {
        scene.world = std::make_unique<physics::World>();
    }

    const PluginRegistry& reg;
    SceneAssembly assembly;
    BuiltScene scene;
    SceneDescription desc;
    QList<SceneAction> actions;
    std::optional<physics::HealthIssue> issue;
    std::vector<ActionEvent> log;
    ActionSchedule schedule;
    ManualInput manual;
    std::map<QString, bool> actionStates;
    RunCounters counters;
    double secondsPerStep = 0.0; ///< moving average of wall seconds per physics step
    QStringList warnings;
    mutable std::vector<physics::Vec3> normals; // snapshot scratch
};

Runner::Runner(const PluginRegistry& registry) : d_(std::make_unique<Impl>(registry)) {}

Runner::~Runner() {
    if (d_)
        d_->scene.clear();
}

void Runner::install(BuiltScene&& b) {
    d_->scene.clear(); // the controller first, the world last
    d_->scene = std::move(b);
    d_->counters = RunCounters{};
    d_->secondsPerStep = 0.0;
    d_->actionStates.clear();
    d_->schedule.rearm();
    d_->issue.reset();
    d_->log.clear();
}

Result<EditEffect> Runner::rebuild(const SceneDescription& next) {
    Result<BuiltScene> b = d_->assembly.build(next);
    if (!b)
        return b.failure();
    if (Status hand = ManualInput::check(next, *b.value().world); !hand)
        return hand.failure();
    install(std::move(b.value()));
    d_->desc = next;
    d_->manual.install(*d_->scene.world, *d_->scene.context, next);
    return EditEffect::SceneRebuilt;
}

Status Runner::load(const SceneDescription& d) {
    SceneDescription v = d;
    QStringList warnings;
    if (Status valid = validateDescription(d_->reg, &v, &warnings); !valid)
        return valid;
    Result<BuiltScene> b = d_->assembly.build(v);
    if (!b)
        return b.failure();
    if (Status hand = ManualInput::check(v, *b.value().world); !hand)
        return hand;
    d_->schedule.clear();
    d_->manual = ManualInput{};
    install(std::move(b.value()));
    d_->desc = v;
    d_->manual.install(*d_->scene.world, *d_->scene.context, v);
    d_->actions = d_->reg.scene(v.sceneId)->actions();
    d_->warnings = warnings;
    return Status::success();
}

Status Runner::reset() {
    if (d_->desc.sceneId.isEmpty())
        return Failure{tr("no scene loaded")};
    if (Result<EditEffect> r = rebuild(d_->desc); !r)
        return r.failure();
    return Status::success();
}

const SceneDescription& Runner::description() const {
    return d_->desc;
}
physics::World& Runner::world() {
    return *d_->scene.world;
}
const physics::World& Runner::world() const {
    return *d_->scene.world;
}
const SceneLook& Runner::look() const {
    return d_->scene.look;
}
const QList<SceneAction>& Runner::actions() const {
    return d_->actions;
}
double Runner::time() const {
    return d_->scene.world->time();
}
bool Runner::healthy() const {
    return !d_->issue.has_value();
}
const std::optional<physics::HealthIssue>& Runner::issue() const {
    return d_->issue;
}
const std::vector<Runner::ActionEvent>& Runner::actionLog() const {
    return d_->log;
}
SceneController* Runner::controller() {
    return d_->scene.controller.get();
}
SceneContext* Runner::context() {
    return d_->scene.context.get();
}
bool Runner::actionState(const QString& id) const {
    if (const SceneController* c = d_->scene.controller.get())
        if (const std::optional<bool> state = c->toggleState(id))
            return *state;
    auto it = d_->actionStates.find(id);
    return it != d_->actionStates.end() && it->second;
}
std::uint64_t Runner::steps() const {
    return d_->counters.steps;
}
const QStringList& Runner::warnings() const {
    return d_->warnings;
}
int Runner::worldForceSlot(int index) const {
    return SceneAssembly::forceSlot(d_->desc, index);
}

std::optional<physics::HealthIssue> Runner::step() {
    Impl& d = *d_;
    if (d.issue)
        return d.issue;
    if (d.desc.sceneId.isEmpty())
        return std::nullopt;
    physics::World& w = *d.scene.world;
    SceneContext& ctx = *d.scene.context;
    SceneController* c = d.scene.controller.get();
    const double t = w.time();
    const double dt = d.desc.simulation.dt;
    const int n = std::max(1, d.desc.simulation.substeps);

    for (const ActionSchedule::Action& a : d.schedule.take(t, timeEps(dt))) {
        if (c)
            c->action(ctx, a.id, a.on);
        d.actionStates[a.id] = a.on;
        d.log.push_back(ActionEvent{t, a.id, a.on});
    }
    d.manual.beforeStep(w, t, dt, timeEps(dt));

    QElapsedTimer timer;
    timer.start();
    if (c)
        c->update(ctx, t, dt);
    const double h = dt / n;
    int done = 0;
    for (; done < n; ++done) {
        if (auto bad = w.step(h)) {
            d.issue = bad;
            break;
        }
        // The health check measured it: free, and it sees the peaks between dt steps.
        d.counters.peakStrain = std::max(d.counters.peakStrain, w.lastMaxStrain());
    }
    const double secs = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    d.counters.wall += secs;
    if (secs > 0.0 && done > 0) {
        // Average the time per step, not the rate: a mean of instantaneous rates is
        // dominated by the fast steps and overstates the rate when the thread is preempted.
        const double perStep = secs / done;
        d.secondsPerStep =
            d.secondsPerStep == 0.0 ? perStep : 0.9 * d.secondsPerStep + 0.1 * perStep;
        d.counters.stepsPerSecond = 1.0 / d.secondsPerStep;
    }
    if (d.issue)
        return d.issue;
    ++d.counters.steps;
    d.counters.maxStrain = std::max(d.counters.maxStrain, w.maxStrain());
    return std::nullopt;
}

std::optional<physics::HealthIssue> Runner::advanceTo(double t) {
    if (d_->desc.sceneId.isEmpty() || !std::isfinite(t))
        return d_->issue;
    const double eps = timeEps(d_->desc.simulation.dt);
    while (!d_->issue && time() < t - eps)
        if (auto bad = step())
            return bad;
    return d_->issue;
}

Status Runner::action(const QString& id, bool on) {
    const QList<SceneAction>& actions = d_->actions;
    if (!findAction(actions, id))
        return Failure{actions.isEmpty() ? tr("unknown action \"%1\" (scene \"%2\" has no actions)")
                                               .arg(id, d_->desc.sceneId)
                                         : tr("unknown action \"%1\" (scene \"%2\" has: %3)")
                                               .arg(id, d_->desc.sceneId, actionList(actions))};
    d_->schedule.now(id, on);
    return Status::success();
}

Status Runner::scheduleAction(double t, const QString& id, bool on) {
    if (!findAction(d_->actions, id))
        return action(id, on); // same message
    if (!std::isfinite(t) || t < 0.0)
        return Failure{
            tr("action \"%1\": time %2 is not a time >= 0 s").arg(id, QString::number(t))};
    d_->schedule.at(t, id, on);
    return Status::success();
}

Result<EditEffect> Runner::edit(const ParamPath& path, const QVariant& value) {
    return carryOut(planEdit(d_->reg, d_->desc, path, value));
}

Result<EditEffect> Runner::editText(const ParamPath& path, const QString& text) {
    return carryOut(planEditText(d_->reg, d_->desc, path, text));
}

Result<EditEffect> Runner::carryOut(const Result<EditPlan>& planned) {
    if (!planned)
        return planned.failure();
    const EditPlan& plan = *planned;
    physics::World& w = *d_->scene.world;
    SceneController* c = d_->scene.controller.get();
    switch (plan.effect) {
    case EditEffect::Live:
        if (!plan.liveSceneKey.isEmpty()) {
            if (!c || !c->applyLive(*d_->scene.context, plan.liveSceneKey,
                                    plan.next.values.value(plan.liveSceneKey)))
                return rebuild(plan.next); // the controller cannot take it live
            break;
        }
        SceneAssembly::applyWorldSettings(w, plan.next.simulation);
        break;
    case EditEffect::ForcesReplaced:
        if (const Status st = d_->assembly.replaceForces(d_->scene, d_->desc, plan.next); !st)
            return st.failure();
        break;
    case EditEffect::SolverRebuilt:
        // A knob is fixed when the solver is made: make it again. World holds positions
        // and velocities; a solver only keeps caches it rebuilds (XPBD's colouring, the
        // implicit solver's warm start), so a live edit runs like a load with the knob
        // (Runner.SolverKnobsChangeTheRun).
        if (const Status ok = SceneAssembly::checkIntegrator(w, plan.next.simulation); !ok)
            return ok.failure();
        w.setIntegrator(SceneAssembly::makeIntegrator(plan.next.simulation));
        break;
    case EditEffect::SceneRebuilt:
        return rebuild(plan.next);
    }
    d_->desc = plan.next;
    return plan.effect;
}

Result<EditEffect> Runner::setValue(const QString& path, const QVariant& value) {
    if (d_->desc.sceneId.isEmpty())
        return Failure{tr("%1: no scene loaded").arg(path)};
    const Result<ParamPath> p = parsePath(path, d_->desc);
    if (!p)
        return p.failure();
    return edit(*p, value);
}

Result<EditEffect> Runner::setValueText(const QString& path, const QString& text) {
    if (d_->desc.sceneId.isEmpty())
        return Failure{tr("%1: no scene loaded").arg(path)};
    const Result<ParamPath> p = parsePath(path, d_->desc);
    if (!p)
        return p.failure();
    return editText(*p, text);
}

Result<EditEffect> Runner::apply(const SceneDescription& d) {
    using R = Result<EditEffect>;
    SceneDescription nd = d;
    QStringList warnings;
    if (Status valid = validateDescription(d_->reg, &nd, &warnings); !valid)
        return valid.failure();
    if (d_->desc.sceneId.isEmpty() || nd.sceneId != d_->desc.sceneId) {
        if (Status loaded = load(nd); !loaded)
            return loaded.failure();
        return EditEffect::SceneRebuilt;
    }
    DescriptionChange change = planDescriptionChange(d_->reg, d_->desc, nd);
    SceneController* c = d_->scene.controller.get();
    if (!change.rebuild && !change.liveScene.isEmpty()) {
        if (!c)
            change.rebuild = true;
        else
            for (const QString& k : change.liveScene)
                if (!c->applyLive(*d_->scene.context, k, nd.values.value(k))) {
                    change.rebuild = true;
                    break;
                }
    }
    if (change.rebuild) {
        const R r = rebuild(nd);
        if (r)
            d_->warnings = warnings;
        return r;
    }
    if (change.pins) {
        if (Status hand = ManualInput::check(nd, *d_->scene.world); !hand)
            return hand.failure();
    }
    if (change.solver)
        if (const Status ok = SceneAssembly::checkIntegrator(*d_->scene.world, nd.simulation); !ok)
            return ok.failure();
    if (change.forces)
        if (const Status st = d_->assembly.replaceForces(d_->scene, d_->desc, nd); !st)
            return st.failure();
    if (change.pins)
        d_->manual.applyPins(*d_->scene.world, *d_->scene.context, nd.pins);
    if (change.solver)
        d_->scene.world->setIntegrator(SceneAssembly::makeIntegrator(nd.simulation));
    SceneAssembly::applyWorldSettings(*d_->scene.world, nd.simulation);
    d_->desc = nd;
    d_->warnings = warnings;
    return change.effect();
}

Status Runner::grab(int cloth, int column, int row, const physics::Vec3& target) {
    if (d_->desc.sceneId.isEmpty())
        return Failure{tr("no scene loaded")};
    DragEvent e;
    e.kind = DragEvent::Kind::Grab;
    e.cloth = cloth;
    e.column = column;
    e.row = row;
    e.target = target;
    if (!target.allFinite())
        return Failure{tr("grab: the target is not a finite point")};
    if (Status s = ManualInput::checkGrab(e, *d_->scene.world, QStringLiteral("grab")); !s)
        return s;
    d_->manual.queue(e);
    return Status::success();
}

Status Runner::moveGrab(const physics::Vec3& target) {
    if (!target.allFinite())
        return Failure{tr("drag: the target is not a finite point")};
    DragEvent e;
    e.kind = DragEvent::Kind::Move;
    e.target = target;
    d_->manual.queue(e);
    return Status::success();
}

void Runner::release() {
    DragEvent e;
    e.kind = DragEvent::Kind::Release;
    d_->manual.queue(e);
}

bool Runner::holding() const {
    return d_->manual.holding();
}

long Runner::heldParticle() const {
    return d_->manual.heldParticle();
}

Status Runner::scheduleDrag(const DragEvent& e) {
    if (!std::isfinite(e.time) || e.time < 0.0)
        return Failure{tr("drag: time %1 is not a time >= 0 s").arg(e.time)};
    if (e.kind != DragEvent::Kind::Release && !e.target.allFinite())
        return Failure{tr("drag: the target is not a finite point")};
    if (!d_->desc.sceneId.isEmpty())
        if (Status s = ManualInput::checkGrab(e, *d_->scene.world, QStringLiteral("drag")); !s)
            return s;
    d_->manual.schedule(e);
    return Status::success();
}

const std::vector<DragEvent>& Runner::dragLog() const {
    return d_->manual.log();
}

FrameSnapshot Runner::snapshot() const {
    return takeSnapshot(*d_->scene.world, d_->counters, d_->issue, d_->normals);
}

RunSummary Runner::summary() const {
    return summarize(*d_->scene.world, d_->counters, d_->issue, d_->desc.simulation.warnStrain);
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
