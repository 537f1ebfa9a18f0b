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

bool setErr(QString* error, const QString& msg) {
    if (error)
        *error = msg;
    return false;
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
           (!hasCamera || camEq(camera, o.camera)) && unknown == o.unknown;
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

bool makeDefaultDescription(const PluginRegistry& reg, const QString& sceneId,
                            SceneDescription* out, QString* error) {
    const ScenePlugin* sp = reg.scene(sceneId);
    if (!sp)
        return setErr(
            error, tr("unknown scene \"%1\" (available: %2)").arg(sceneId, availableScenes(reg)));
    SceneDescription d;
    d.sceneId = sceneId;
    if (const PluginInfo* i = reg.info(QStringLiteral("scene"), sceneId))
        d.sceneVersion = i->version;
    d.values = sp->schema().defaults();
    const QList<ForceRef> refs = sp->defaultForces();
    for (const ForceRef& r : refs) {
        if (!reg.force(r.id))
            return setErr(error, tr("scene \"%1\" needs the force plugin \"%2\", which is not "
                                    "loaded (available: %3)")
                                     .arg(sceneId, r.id, availableForces(reg)));
        ForceInstance f;
        f.id = r.id;
        if (const PluginInfo* i = reg.info(QStringLiteral("force"), r.id))
            f.version = i->version;
        f.values = r.values;
        f.enabled = r.enabled;
        d.forces << f;
    }
    d.simulation = sp->defaultSimulation();
    QString e;
    if (!validateDescription(reg, &d, &e))
        return setErr(error, tr("scene \"%1\": its own defaults are invalid: %2").arg(sceneId, e));
    *out = d;
    return true;
}

bool validateDescription(const PluginRegistry& reg, SceneDescription* out, QString* error,
                         QStringList* warnings) {
    // Work on a copy: on error *out is left as it was.
    SceneDescription copy = *out;
    SceneDescription* d = &copy;
    const ScenePlugin* sp = reg.scene(d->sceneId);
    if (!sp)
        return setErr(error, tr("scene.id: unknown scene \"%1\" (available: %2)")
                                 .arg(d->sceneId, availableScenes(reg)));
    if (warnings) {
        const PluginInfo* i = reg.info(QStringLiteral("scene"), d->sceneId);
        if (i && !d->sceneVersion.isEmpty() && majorOf(d->sceneVersion) > majorOf(i->version))
            warnings->append(tr("scene.version: written by scene \"%1\" %2, loaded is %3: some "
                                "values may not apply")
                                 .arg(d->sceneId, d->sceneVersion, i->version));
    }
    const ParamSchema schema = sp->schema();
    ParamValues values;
    if (auto e = schema.validateAll(d->values, &values, QStringLiteral("scene.values.")))
        return setErr(error, *e);
    keepUnknown(d, d->values, schema, QStringLiteral("scene.values."), warnings);

    QList<ForceInstance> forces = d->forces;
    for (int i = 0; i < forces.size(); ++i) {
        ForceInstance& f = forces[i];
        const QString path = QStringLiteral("forces[%1].").arg(i);
        const ForcePlugin* fp = reg.force(f.id);
        if (!fp)
            return setErr(error, tr("%1id: unknown force \"%2\" (available: %3)")
                                     .arg(path, f.id, availableForces(reg)));
        if (warnings) {
            const PluginInfo* info = reg.info(QStringLiteral("force"), f.id);
            if (info && !f.version.isEmpty() && majorOf(f.version) > majorOf(info->version))
                warnings->append(tr("%1version: written by force \"%2\" %3, loaded is %4: some "
                                    "values may not apply")
                                     .arg(path, f.id, f.version, info->version));
        }
        const ParamSchema fs = fp->schema();
        ParamValues fv;
        if (auto e = fs.validateAll(f.values, &fv, path + QStringLiteral("values.")))
            return setErr(error, *e);
        keepUnknown(d, f.values, fs, path + QStringLiteral("values."), warnings);
        f.values = fv;
    }

    if (!validateSimulation(d->simulation, error))
        return false;
    if (d->hasCamera) {
        const CameraSpec& c = d->camera;
        if (!c.position.allFinite())
            return setErr(error, tr("camera.position: not finite"));
        if (!c.target.allFinite())
            return setErr(error, tr("camera.target: not finite"));
        if (!std::isfinite(c.fovDegrees) || c.fovDegrees <= 1.0 || c.fovDegrees >= 179.0)
            return setErr(error, tr("camera.fov: %1 is out of range (degrees, > 1 and < 179)")
                                     .arg(num(c.fovDegrees)));
    }
    d->values = values;
    d->forces = forces;
    *out = copy;
    return true;
}

} // namespace telar
