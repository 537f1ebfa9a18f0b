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

bool isNumber(const QVariant& v) {
    switch (v.typeId()) {
    case QMetaType::Double:
    case QMetaType::Float:
    case QMetaType::Int:
    case QMetaType::UInt:
    case QMetaType::LongLong:
    case QMetaType::ULongLong:
        return true;
    default:
        return false;
    }
}

QString describe(const QVariant& v) {
    if (v.typeId() == QMetaType::QString)
        return QStringLiteral("\"%1\"").arg(v.toString());
    if (v.typeId() == QMetaType::QVariantList)
        return tr("a list");
    if (v.typeId() == QMetaType::QVariantMap)
        return tr("an object");
    if (!v.isValid() || v.isNull())
        return QStringLiteral("null");
    return v.toString();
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

/// A whole number in [lo, hi] (the substeps and iteration counts).
bool wholeNumber(const QVariant& v, const QString& name, int lo, int hi, int* out, QString* error) {
    const double d = v.toDouble();
    if (!isNumber(v) || !std::isfinite(d) || std::floor(d) != d)
        return setErr(error, tr("%1: %2 is not a whole number (%3 to %4)")
                                 .arg(name, describe(v), QString::number(lo), QString::number(hi)));
    if (d < lo || d > hi)
        return setErr(error, tr("%1: %2 is out of range (%3 to %4)")
                                 .arg(name, num(d), QString::number(lo), QString::number(hi)));
    *out = static_cast<int>(d);
    return true;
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

QStringList simulationKeys() {
    return {QStringLiteral("integrator"),     QStringLiteral("dt"),
            QStringLiteral("substeps"),       QStringLiteral("seed"),
            QStringLiteral("solverSubsteps"), QStringLiteral("solverIterations"),
            QStringLiteral("longRange"),      QStringLiteral("multilevel"),
            QStringLiteral("strainLimit"),    QStringLiteral("warnStrain"),
            QStringLiteral("unhealthyStrain")};
}

QVariant simulationValue(const SimulationSettings& s, const QString& key) {
    if (key == QLatin1String("integrator"))
        return s.integrator;
    if (key == QLatin1String("dt"))
        return s.dt;
    if (key == QLatin1String("substeps"))
        return s.substeps;
    if (key == QLatin1String("seed"))
        return static_cast<qulonglong>(s.seed);
    if (key == QLatin1String("solverSubsteps"))
        return s.solverSubsteps;
    if (key == QLatin1String("solverIterations"))
        return s.solverIterations;
    if (key == QLatin1String("longRange"))
        return s.longRange;
    if (key == QLatin1String("multilevel"))
        return s.multilevel;
    if (key == QLatin1String("strainLimit"))
        return s.strainLimit;
    if (key == QLatin1String("warnStrain"))
        return s.warnStrain;
    if (key == QLatin1String("unhealthyStrain"))
        return s.unhealthyStrain;
    return {};
}

QVariantMap simulationValues(const SimulationSettings& s) {
    QVariantMap m;
    for (const QString& k : simulationKeys())
        m.insert(k, simulationValue(s, k));
    return m;
}

QStringList simulationKeyIntegrators(const QString& key) {
    if (key == QLatin1String("solverSubsteps") || key == QLatin1String("longRange") ||
        key == QLatin1String("multilevel"))
        return {QStringLiteral("xpbd")};
    if (key == QLatin1String("solverIterations"))
        return {QStringLiteral("xpbd"), QStringLiteral("implicit")};
    return {};
}

bool simulationKeyApplies(const QString& key, const QString& integrator) {
    const QStringList ids = simulationKeyIntegrators(key);
    return ids.isEmpty() || ids.contains(integrator);
}

physics::SolverSettings solverSettings(const SimulationSettings& s) {
    physics::SolverSettings p;
    p.substeps = s.solverSubsteps;
    p.iterations = s.solverIterations;
    p.longRange = s.longRange;
    p.multilevel = s.multilevel;
    return p;
}

QStringList knownIntegrators() {
    QStringList ids;
    for (const char* id : physics::integratorIds())
        ids << QString::fromUtf8(id);
    return ids;
}

bool validateSimulation(const SimulationSettings& s, QString* error, const QString& prefix) {
    SimulationSettings tmp = s;
    return setSimulationValue(&tmp, QStringLiteral("integrator"), s.integrator, error, prefix) &&
           setSimulationValue(&tmp, QStringLiteral("dt"), s.dt, error, prefix) &&
           setSimulationValue(&tmp, QStringLiteral("substeps"), s.substeps, error, prefix) &&
           setSimulationValue(&tmp, QStringLiteral("seed"), static_cast<qulonglong>(s.seed), error,
                              prefix) &&
           setSimulationValue(&tmp, QStringLiteral("solverSubsteps"), s.solverSubsteps, error,
                              prefix) &&
           setSimulationValue(&tmp, QStringLiteral("solverIterations"), s.solverIterations, error,
                              prefix) &&
           setSimulationValue(&tmp, QStringLiteral("longRange"), s.longRange, error, prefix) &&
           setSimulationValue(&tmp, QStringLiteral("multilevel"), s.multilevel, error, prefix) &&
           setSimulationValue(&tmp, QStringLiteral("strainLimit"), s.strainLimit, error, prefix) &&
           setSimulationValue(&tmp, QStringLiteral("warnStrain"), s.warnStrain, error, prefix) &&
           setSimulationValue(&tmp, QStringLiteral("unhealthyStrain"), s.unhealthyStrain, error,
                              prefix);
}

bool setSimulationValue(SimulationSettings* s, const QString& key, const QVariant& v,
                        QString* error, const QString& prefix) {
    const QString name = prefix + key;
    if (key == QLatin1String("integrator")) {
        if (v.typeId() != QMetaType::QString)
            return setErr(
                error, tr("%1: %2 is not a string (one of %3)")
                           .arg(name, describe(v), knownIntegrators().join(QStringLiteral(", "))));
        const QString id = v.toString();
        if (!physics::makeIntegrator(id.toStdString()))
            return setErr(error, tr("%1: unknown integrator \"%2\" (one of %3)")
                                     .arg(name, id, knownIntegrators().join(QStringLiteral(", "))));
        s->integrator = id;
        return true;
    }
    if (key == QLatin1String("dt")) {
        if (!isNumber(v))
            return setErr(error, tr("%1: %2 is not a number (seconds, > 0 and <= %3)")
                                     .arg(name, describe(v), num(kMaxDt)));
        const double dt = v.toDouble();
        if (!std::isfinite(dt) || dt <= 0.0 || dt > kMaxDt)
            return setErr(error, tr("%1: %2 is out of range (seconds, > 0 and <= %3)")
                                     .arg(name, num(dt), num(kMaxDt)));
        s->dt = dt;
        return true;
    }
    if (key == QLatin1String("substeps"))
        return wholeNumber(v, name, 1, kMaxSubsteps, &s->substeps, error);
    if (key == QLatin1String("solverSubsteps"))
        return wholeNumber(v, name, 1, kMaxSolverSubsteps, &s->solverSubsteps, error);
    if (key == QLatin1String("solverIterations"))
        return wholeNumber(v, name, 0, kMaxSolverIterations, &s->solverIterations, error);
    if (key == QLatin1String("longRange") || key == QLatin1String("multilevel")) {
        if (v.typeId() != QMetaType::Bool)
            return setErr(error, tr("%1: %2 is not true or false").arg(name, describe(v)));
        (key == QLatin1String("longRange") ? s->longRange : s->multilevel) = v.toBool();
        return true;
    }
    if (key == QLatin1String("strainLimit")) {
        if (!isNumber(v))
            return setErr(error, tr("%1: %2 is not a number (0 = off, up to %3)")
                                     .arg(name, describe(v), num(kMaxStrainLimit)));
        const double l = v.toDouble();
        if (!std::isfinite(l) || l < 0.0 || l > kMaxStrainLimit)
            return setErr(error, tr("%1: %2 is out of range (0 = off, up to %3)")
                                     .arg(name, num(l), num(kMaxStrainLimit)));
        s->strainLimit = l;
        return true;
    }
    if (key == QLatin1String("warnStrain") || key == QLatin1String("unhealthyStrain")) {
        if (!isNumber(v))
            return setErr(
                error, tr("%1: %2 is not a number (a strain, %3 to %4)")
                           .arg(name, describe(v), num(kMinHealthStrain), num(kMaxHealthStrain)));
        const double l = v.toDouble();
        if (!std::isfinite(l) || l < kMinHealthStrain || l > kMaxHealthStrain)
            return setErr(error,
                          tr("%1: %2 is out of range (a strain, %3 to %4)")
                              .arg(name, num(l), num(kMinHealthStrain), num(kMaxHealthStrain)));
        (key == QLatin1String("warnStrain") ? s->warnStrain : s->unhealthyStrain) = l;
        return true;
    }
    if (key == QLatin1String("seed")) {
        if (v.typeId() == QMetaType::ULongLong || v.typeId() == QMetaType::UInt) {
            const qulonglong u = v.toULongLong();
            if (static_cast<double>(u) > kMaxSeed)
                return setErr(error, tr("%1: %2 is out of range (0 to %3)")
                                         .arg(name, QString::number(u), num(kMaxSeed)));
            s->seed = u;
            return true;
        }
        const double d = v.toDouble();
        if (!isNumber(v) || !std::isfinite(d) || std::floor(d) != d)
            return setErr(
                error,
                tr("%1: %2 is not a whole number (0 to %3)").arg(name, describe(v), num(kMaxSeed)));
        if (d < 0 || d > kMaxSeed)
            return setErr(error,
                          tr("%1: %2 is out of range (0 to %3)").arg(name, num(d), num(kMaxSeed)));
        s->seed = v.typeId() == QMetaType::Double ? static_cast<quint64>(d)
                                                  : static_cast<quint64>(v.toLongLong());
        return true;
    }
    return setErr(error, tr("%1: unknown simulation setting (one of %2)")
                             .arg(name, simulationKeys().join(QStringLiteral(", "))));
}

bool parseSimulationValue(SimulationSettings* s, const QString& key, const QString& text,
                          QString* error, const QString& prefix) {
    const QString t = text.trimmed();
    if (key == QLatin1String("integrator"))
        return setSimulationValue(s, key, t, error, prefix);
    if (key == QLatin1String("seed")) {
        bool ok = false;
        const qulonglong u = t.toULongLong(&ok);
        if (ok)
            return setSimulationValue(s, key, u, error, prefix);
    }
    if (!simulationKeys().contains(key))
        return setSimulationValue(s, key, t, error, prefix);
    if (key == QLatin1String("longRange") || key == QLatin1String("multilevel")) {
        if (t == QLatin1String("true") || t == QLatin1String("on") || t == QLatin1String("1"))
            return setSimulationValue(s, key, true, error, prefix);
        if (t == QLatin1String("false") || t == QLatin1String("off") || t == QLatin1String("0"))
            return setSimulationValue(s, key, false, error, prefix);
        return setErr(error, tr("%1: \"%2\" is not true or false").arg(prefix + key, text));
    }
    bool ok = false;
    const double d = t.toDouble(&ok);
    if (!ok)
        return setErr(error, tr("%1: \"%2\" is not a number").arg(prefix + key, text));
    return setSimulationValue(s, key, d, error, prefix);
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
