#include "EditPlan.h"

#include "SceneAssembly.h"
#include "plugin/PluginRegistry.h"

#include <QCoreApplication>

namespace telar {

namespace {

// The messages keep the "Runner" context they had before the runner was split.
QString tr(const char* s) {
    return QCoreApplication::translate("Runner", s);
}

QString keyList(const ParamSchema& s, const QStringList& extra = {}) {
    QStringList keys = extra;
    for (const ParamSpec& p : s.specs())
        keys << p.key;
    return keys.join(QStringLiteral(", "));
}

Result<EditPlan> planScene(const PluginRegistry& reg, const SceneDescription& current,
                           const ParamPath& path, const QVariant& value) {
    using R = Result<EditPlan>;
    const QString& key = path.key();
    const ScenePlugin* sp = reg.scene(current.sceneId);
    if (!sp)
        return R::failure(
            tr("%1: scene \"%2\" is not loaded").arg(path.toString(), current.sceneId));
    const ParamSchema schema = sp->schema();
    const ParamSpec* spec = schema.find(key);
    if (!spec)
        return R::failure(tr("%1: unknown parameter of scene \"%2\" (known: %3)")
                              .arg(path.toString(), current.sceneId, keyList(schema)));
    const Result<QVariant> canon = schema.validate(key, value, path.prefix());
    if (!canon)
        return canon.failure();
    EditPlan plan{current, EditEffect::SceneRebuilt, {}};
    plan.next.values.insert(key, *canon);
    if (spec->apply == ApplyMode::Live) {
        plan.effect = EditEffect::Live;
        plan.liveSceneKey = key;
    }
    return plan;
}

Result<EditPlan> planForce(const PluginRegistry& reg, const SceneDescription& current,
                           const ParamPath& path, const QVariant& value) {
    using R = Result<EditPlan>;
    const int i = path.forceIndex();
    if (i < 0 || i >= current.forces.size())
        return R::failure(tr("force.%1: no such force (%2)").arg(i).arg(forceListText(current)));
    EditPlan plan{current, EditEffect::ForcesReplaced, {}};
    ForceInstance& f = plan.next.forces[i];
    if (path.isForceSwitch()) {
        if (value.typeId() != QMetaType::Bool)
            return R::failure(tr("%1: not true or false").arg(path.toString()));
        f.enabled = value.toBool();
        return plan;
    }
    const ForcePlugin* fp = reg.force(f.id);
    if (!fp)
        return R::failure(tr("force.%1: force plugin \"%2\" is not loaded").arg(i).arg(f.id));
    const ParamSchema schema = fp->schema();
    if (!schema.find(path.key()))
        return R::failure(
            tr("%1: unknown parameter of force \"%2\" (known: %3)")
                .arg(path.toString(), f.id, keyList(schema, {QStringLiteral("enabled")})));
    const Result<QVariant> canon = schema.validate(path.key(), value, path.prefix());
    if (!canon)
        return canon.failure();
    // Live or not, a force is cheap: a fresh one replaces it at the same place.
    f.values.insert(path.key(), *canon);
    return plan;
}

EditEffect effectOf(ApplyMode m) {
    switch (m) {
    case ApplyMode::Live:
        return EditEffect::Live;
    case ApplyMode::Forces:
        return EditEffect::ForcesReplaced;
    case ApplyMode::Solver:
        return EditEffect::SolverRebuilt;
    case ApplyMode::Rebuild:
        break;
    }
    return EditEffect::SceneRebuilt;
}

} // namespace

Result<EditPlan> planEdit(const PluginRegistry& reg, const SceneDescription& current,
                          const ParamPath& path, const QVariant& value) {
    using R = Result<EditPlan>;
    if (current.sceneId.isEmpty())
        return R::failure(tr("%1: no scene loaded").arg(path.toString()));
    switch (path.root()) {
    case ParamPath::Root::Scene:
        return planScene(reg, current, path, value);
    case ParamPath::Root::Force:
        return planForce(reg, current, path, value);
    case ParamPath::Root::Simulation:
        break;
    }
    EditPlan plan{current, effectOf(simulationApplyMode(path.key())), {}};
    if (Status set = setSimulationValue(&plan.next.simulation, path.key(), value, path.prefix());
        !set)
        return set.failure();
    return plan;
}

Result<EditPlan> planEditText(const PluginRegistry& reg, const SceneDescription& current,
                              const ParamPath& path, const QString& text) {
    using R = Result<EditPlan>;
    if (current.sceneId.isEmpty())
        return R::failure(tr("%1: no scene loaded").arg(path.toString()));
    switch (path.root()) {
    case ParamPath::Root::Scene: {
        const ScenePlugin* sp = reg.scene(current.sceneId);
        const ParamSchema schema = sp ? sp->schema() : ParamSchema();
        if (!schema.find(path.key()))
            return planEdit(reg, current, path, text); // names the known keys
        const Result<QVariant> v = schema.parse(path.key(), text, path.prefix());
        if (!v)
            return v.failure();
        return planEdit(reg, current, path, *v);
    }
    case ParamPath::Root::Force: {
        const int i = path.forceIndex();
        if (i < 0 || i >= current.forces.size())
            return planEdit(reg, current, path, text); // names the forces
        if (path.isForceSwitch()) {
            if (const std::optional<bool> on = parseBoolText(text))
                return planEdit(reg, current, path, *on);
            return R::failure(tr("%1: \"%2\" is not true or false").arg(path.toString(), text));
        }
        const ForcePlugin* fp = reg.force(current.forces[i].id);
        const ParamSchema schema = fp ? fp->schema() : ParamSchema();
        if (!schema.find(path.key()))
            return planEdit(reg, current, path, text);
        const Result<QVariant> v = schema.parse(path.key(), text, path.prefix());
        if (!v)
            return v.failure();
        return planEdit(reg, current, path, *v);
    }
    case ParamPath::Root::Simulation:
        break;
    }
    SimulationSettings s = current.simulation;
    if (Status parsed = parseSimulationValue(&s, path.key(), text, path.prefix()); !parsed)
        return parsed.failure();
    return planEdit(reg, current, path, simulationValue(s, path.key()));
}

EditEffect DescriptionChange::effect() const {
    if (rebuild)
        return EditEffect::SceneRebuilt;
    if (solver)
        return EditEffect::SolverRebuilt;
    if (forces)
        return EditEffect::ForcesReplaced;
    return EditEffect::Live;
}

DescriptionChange planDescriptionChange(const PluginRegistry& reg, const SceneDescription& old,
                                        const SceneDescription& next) {
    DescriptionChange c;
    if (old.sceneId != next.sceneId) {
        c.rebuild = true;
        return c;
    }
    if (const ScenePlugin* sp = reg.scene(next.sceneId)) {
        const ParamSchema schema = sp->schema();
        for (const ParamSpec& s : schema.specs()) {
            if (next.values.value(s.key) == old.values.value(s.key))
                continue;
            if (s.apply == ApplyMode::Live)
                c.liveScene << s.key;
            else
                c.rebuild = true;
        }
    } else {
        c.rebuild = true;
    }
    c.forces = next.forces != old.forces;
    c.pins = next.pins != old.pins;
    c.rebuild = c.rebuild || next.drags != old.drags; // scripted from time 0
    c.rebuild = c.rebuild || next.objects != old.objects;
    for (const QString& k : simulationKeys()) {
        if (simulationValue(next.simulation, k) == simulationValue(old.simulation, k))
            continue;
        const ApplyMode m = simulationApplyMode(k);
        c.forces = c.forces || m == ApplyMode::Forces;
        c.solver = c.solver || m == ApplyMode::Solver;
        c.rebuild = c.rebuild || m == ApplyMode::Rebuild;
    }
    return c;
}

} // namespace telar
