#include "SceneDescription.h"

#include "physics/Integrator.h"
#include "plugin/PluginRegistry.h"

#include <QCoreApplication>

#include <cmath>

namespace telar {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("SceneDescription", s);
}

QString num(double v) {
    return QString::number(v, 'g', 10);
}

/// Moves unknown value keys into d->unknown under their JSON path, with a warning each.
void keepUnknown(SceneDescription* d, const ParamValues& values, const ParamSchema& schema,
                 const QString& path, QStringList* warnings) {
    for (auto it = values.begin(); it != values.end(); ++it) {
        if (schema.find(it.key()))
            continue;
        const QString p = path + jsonPathKey(it.key());
        d->unknown.insert(p, it.value());
        if (warnings)
            warnings->append(tr("%1: unknown key (kept, not used)").arg(p));
    }
}

int majorOf(const QString& version) {
    bool ok = false;
    const int m = version.section(QLatin1Char('.'), 0, 0).toInt(&ok);
    return ok ? m : -1;
}

} // namespace

QString jsonPathKey(const QString& key) {
    QString out;
    out.reserve(key.size());
    for (const QChar c : key) {
        if (c == QLatin1Char('\\') || c == QLatin1Char('.') || c == QLatin1Char('[') ||
            c == QLatin1Char(']'))
            out += QLatin1Char('\\');
        out += c;
    }
    return out;
}

bool SceneDescription::operator==(const SceneDescription& o) const {
    auto camEq = [](const CameraSpec& a, const CameraSpec& b) {
        return a.position == b.position && a.target == b.target && a.fovDegrees == b.fovDegrees;
    };
    return sceneId == o.sceneId && sceneVersion == o.sceneVersion && values == o.values &&
           forces == o.forces && simulation == o.simulation && hasCamera == o.hasCamera &&
           (!hasCamera || camEq(camera, o.camera)) && pins == o.pins && drags == o.drags &&
           objects == o.objects && unknown == o.unknown;
}

QString availableScenes(const PluginRegistry& reg) {
    QStringList ids;
    for (const PluginInfo& i : reg.scenes())
        ids << i.id;
    return ids.isEmpty() ? tr("none loaded") : ids.join(QStringLiteral(", "));
}

QString availableForces(const PluginRegistry& reg) {
    QStringList ids;
    for (const PluginInfo& i : reg.forces())
        ids << i.id;
    return ids.isEmpty() ? tr("none loaded") : ids.join(QStringLiteral(", "));
}

Result<SceneDescription> makeDefaultDescription(const PluginRegistry& reg, const QString& sceneId) {
    const ScenePlugin* sp = reg.scene(sceneId);
    if (!sp)
        return Failure{
            tr("unknown scene \"%1\" (available: %2)").arg(sceneId, availableScenes(reg))};
    SceneDescription d;
    d.sceneId = sceneId;
    if (const PluginInfo* i = reg.info(QStringLiteral("scene"), sceneId))
        d.sceneVersion = i->version;
    d.values = sp->schema().defaults();
    const QList<ForceRef> refs = sp->defaultForces();
    for (const ForceRef& r : refs) {
        if (!reg.force(r.id))
            return Failure{tr("scene \"%1\" needs the force plugin \"%2\", which is not "
                              "loaded (available: %3)")
                               .arg(sceneId, r.id, availableForces(reg))};
        ForceInstance f;
        f.id = r.id;
        if (const PluginInfo* i = reg.info(QStringLiteral("force"), r.id))
            f.version = i->version;
        f.values = r.values;
        f.enabled = r.enabled;
        d.forces << f;
    }
    d.simulation = reg.defaultSimulation(sp);
    if (Status valid = validateDescription(reg, &d); !valid)
        return Failure{
            tr("scene \"%1\": its own defaults are invalid: %2").arg(sceneId, valid.error())};
    return d;
}

Status validateDescription(const PluginRegistry& reg, SceneDescription* out,
                           QStringList* warnings) {
    // Work on a copy: on error *out is left as it was.
    SceneDescription copy = *out;
    SceneDescription* d = &copy;
    const ScenePlugin* sp = reg.scene(d->sceneId);
    if (!sp)
        return Failure{tr("scene.id: unknown scene \"%1\" (available: %2)")
                           .arg(d->sceneId, availableScenes(reg))};
    if (warnings) {
        const PluginInfo* i = reg.info(QStringLiteral("scene"), d->sceneId);
        if (i && !d->sceneVersion.isEmpty() && majorOf(d->sceneVersion) > majorOf(i->version))
            warnings->append(tr("scene.version: written by scene \"%1\" %2, loaded is %3: some "
                                "values may not apply")
                                 .arg(d->sceneId, d->sceneVersion, i->version));
    }
    const ParamSchema schema = sp->schema();
    Result<ParamValues> values = schema.validateAll(d->values, QStringLiteral("scene.values."));
    if (!values)
        return values.failure();
    keepUnknown(d, d->values, schema, QStringLiteral("scene.values."), warnings);

    QList<ForceInstance> forces = d->forces;
    for (int i = 0; i < forces.size(); ++i) {
        ForceInstance& f = forces[i];
        const QString path = QStringLiteral("forces[%1].").arg(i);
        const ForcePlugin* fp = reg.force(f.id);
        if (!fp)
            return Failure{tr("%1id: unknown force \"%2\" (available: %3)")
                               .arg(path, f.id, availableForces(reg))};
        if (const PluginInfo* info = reg.info(QStringLiteral("force"), f.id);
            info && info->clothModel)
            return Failure{tr("%1id: \"%2\" is an internal-force model, chosen per cloth "
                              "(scene.fabricModel), not a force of the scene's list")
                               .arg(path, f.id)};
        if (warnings) {
            const PluginInfo* info = reg.info(QStringLiteral("force"), f.id);
            if (info && !f.version.isEmpty() && majorOf(f.version) > majorOf(info->version))
                warnings->append(tr("%1version: written by force \"%2\" %3, loaded is %4: some "
                                    "values may not apply")
                                     .arg(path, f.id, f.version, info->version));
        }
        const ParamSchema fs = fp->schema();
        Result<ParamValues> fv = fs.validateAll(f.values, path + QStringLiteral("values."));
        if (!fv)
            return fv.failure();
        keepUnknown(d, f.values, fs, path + QStringLiteral("values."), warnings);
        f.values = std::move(fv).value();
    }

    if (Status valid = validateSimulation(d->simulation); !valid)
        return valid;
    if (d->hasCamera) {
        const CameraSpec& c = d->camera;
        if (!c.position.allFinite())
            return Failure{tr("camera.position: not finite")};
        if (!c.target.allFinite())
            return Failure{tr("camera.target: not finite")};
        if (!std::isfinite(c.fovDegrees) || c.fovDegrees <= 1.0 || c.fovDegrees >= 179.0)
            return Failure{tr("camera.fov: %1 is out of range (degrees, > 1 and < 179)")
                               .arg(num(c.fovDegrees))};
    }
    d->values = std::move(values).value();
    d->forces = forces;
    *out = copy;
    return Status::success();
}

} // namespace telar
