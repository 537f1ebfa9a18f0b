#include "SimulationSchema.h"

#include "physics/Integrator.h"

#include <QCoreApplication>

#include <array>
#include <cmath>

namespace telar {

namespace {

// The messages keep the "SceneDescription" context they had when they lived there; the dock's
// labels keep "SimulationSchema" (written out, so that lupdate finds them).
QString tr(const char* s) {
    return QCoreApplication::translate("SceneDescription", s);
}

QString num(double v) {
    return QString::number(v, 'g', 10);
}

/// The language-free facts of one setting. The order is the scene file's and the dock's.
struct Def {
    const char* key;
    ParamType type;
    double lo, hi; ///< the accepted range (numbers)
    ApplyMode apply;
    const char* integrators; ///< comma-separated ids that use it; "" = every integrator
};

// Apply modes: dt, substeps and the health levels are read at every step, the strain limit
// and the unhealthy level are set on the world at once (Live); the seed seeds the forces
// (Forces); the integrator and its knobs are fixed when the solver is made (Solver). Cloth
// contact is switched on the world at once (Live), for every integrator.
constexpr std::array<Def, 13> kDefs{{
    {"integrator", ParamType::Enum, 0, 0, ApplyMode::Solver, ""},
    {"dt", ParamType::Double, kMinDt, kMaxDt, ApplyMode::Live, ""},
    {"substeps", ParamType::Int, 1, kMaxSubsteps, ApplyMode::Live, ""},
    {"seed", ParamType::Double, 0, kMaxSeed, ApplyMode::Forces, ""},
    {"solverSubsteps", ParamType::Int, 1, kMaxSolverSubsteps, ApplyMode::Solver, "xpbd"},
    {"solverIterations", ParamType::Int, 0, kMaxSolverIterations, ApplyMode::Solver,
     "xpbd,implicit"},
    {"longRange", ParamType::Bool, 0, 0, ApplyMode::Solver, "xpbd"},
    {"multilevel", ParamType::Bool, 0, 0, ApplyMode::Solver, "xpbd"},
    {"strainLimit", ParamType::Double, 0, kMaxStrainLimit, ApplyMode::Live, ""},
    {"selfCollision", ParamType::Bool, 0, 0, ApplyMode::Live, ""},
    {"clothCollision", ParamType::Bool, 0, 0, ApplyMode::Live, ""},
    {"warnStrain", ParamType::Double, kMinHealthStrain, kMaxHealthStrain, ApplyMode::Live, ""},
    {"unhealthyStrain", ParamType::Double, kMinHealthStrain, kMaxHealthStrain, ApplyMode::Live, ""},
}};

const Def* findDef(const QString& key) {
    for (const Def& d : kDefs)
        if (key == QLatin1String(d.key))
            return &d;
    return nullptr;
}

/// A whole number in the setting's range (the substeps and iteration counts).
Status wholeNumber(const QVariant& v, const QString& name, const Def& def, int* out) {
    const double d = v.toDouble();
    const QString lo = QString::number(static_cast<int>(def.lo));
    const QString hi = QString::number(static_cast<int>(def.hi));
    if (!isNumberValue(v) || !std::isfinite(d) || std::floor(d) != d)
        return Failure{
            tr("%1: %2 is not a whole number (%3 to %4)").arg(name, describeValue(v), lo, hi)};
    if (d < def.lo || d > def.hi)
        return Failure{tr("%1: %2 is out of range (%3 to %4)").arg(name, num(d), lo, hi)};
    *out = static_cast<int>(d);
    return Status::success();
}

/// A finite number in the setting's range; `what` describes the range for the message.
Status realNumber(const QVariant& v, const QString& name, const Def& def, const QString& what,
                  double* out) {
    if (!isNumberValue(v))
        return Failure{tr("%1: %2 is not a number (%3)").arg(name, describeValue(v), what)};
    const double d = v.toDouble();
    if (!std::isfinite(d) || d < def.lo || d > def.hi)
        return Failure{tr("%1: %2 is out of range (%3)").arg(name, num(d), what)};
    *out = d;
    return Status::success();
}

QString integratorLabel(const QString& id) {
    if (id == QLatin1String("euler"))
        return QCoreApplication::translate("SimulationSchema", "Explicit Euler");
    if (id == QLatin1String("symplectic"))
        return QCoreApplication::translate("SimulationSchema", "Semi-implicit Euler");
    if (id == QLatin1String("verlet"))
        return QCoreApplication::translate("SimulationSchema", "Velocity Verlet");
    if (id == QLatin1String("rk4"))
        return QCoreApplication::translate("SimulationSchema", "Runge–Kutta 4");
    if (id == QLatin1String("implicit"))
        return QCoreApplication::translate("SimulationSchema", "Implicit Euler (Baraff–Witkin)");
    if (id == QLatin1String("xpbd"))
        return QCoreApplication::translate("SimulationSchema", "XPBD (position based)");
    return id;
}

/// The translated label, group and tooltip of one setting, plus its display details.
void describeSpec(ParamSpec& s) {
    const QString solver = QCoreApplication::translate("SimulationSchema", "Solver");
    const QString health = QCoreApplication::translate("SimulationSchema", "Health");
    const QString contact = QCoreApplication::translate("SimulationSchema", "Cloth contact");
    s.group = solver;
    const QString k = s.key;
    if (k == QLatin1String("integrator")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Integrator");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema", "How each step advances positions and velocities (seed §3.7.1)");
    } else if (k == QLatin1String("dt")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Time step");
        s.unit = QCoreApplication::translate("SimulationSchema", "s");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema", "Simulated time per step; scene logic runs once per step");
        s.decimals = 6;
        s.step = 1e-4;
    } else if (k == QLatin1String("substeps")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Substeps");
        s.tooltip = QCoreApplication::translate("SimulationSchema",
                                                "Physics steps per time step (h = dt / substeps)");
    } else if (k == QLatin1String("seed")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Random seed");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "Seeds the random parts of forces (gusts); the same seed gives the same run");
        s.decimals = 0;
        s.step = 1;
    } else if (k == QLatin1String("solverSubsteps")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Solver substeps");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema", "XPBD only: substeps per physics step (Macklin et al. 2019); more "
                                "substeps make the cloth stiffer and the step slower");
    } else if (k == QLatin1String("solverIterations")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Solver iterations");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "XPBD: constraint sweeps per substep (0 = 1); implicit Euler: the most "
            "conjugate-gradient iterations per step (0 = 200)");
    } else if (k == QLatin1String("longRange")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Long-range attachments");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "XPBD only: each particle stays within reach of the pins, so a hanging "
            "cloth does not stretch under its weight (Kim et al. 2012)");
    } else if (k == QLatin1String("multilevel")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Coarse stretch limits");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "XPBD only: a cloth without pins may not stretch over long distances "
            "either, so it does not tear where it lands on an obstacle "
            "(docs/solvers.md)");
    } else if (k == QLatin1String("strainLimit")) {
        s.label = QCoreApplication::translate("SimulationSchema", "Strain limit");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "Every integrator: after each step, structural springs are shortened "
            "to at most (1 + limit) × their rest length (Provot 1995); 0 = off");
        s.step = 0.01;
    } else if (k == QLatin1String("selfCollision")) {
        s.group = contact;
        s.label = QCoreApplication::translate("SimulationSchema", "Self collision");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "Every integrator: each cloth is kept its thickness away from its own surface, "
            "so that a fold does not pass through itself. Experimental: slower (several times at "
            "16,000 particles), and a cloth piled on itself can over-stretch (docs/solvers.md)");
    } else if (k == QLatin1String("clothCollision")) {
        s.group = contact;
        s.label = QCoreApplication::translate("SimulationSchema", "Cloth on cloth");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "Every integrator: cloths are kept apart by their thicknesses (the mean of "
            "the two), so that one lies on another instead of passing through. Experimental: "
            "slower, see docs/solvers.md");
    } else if (k == QLatin1String("warnStrain")) {
        s.group = health;
        s.label = QCoreApplication::translate("SimulationSchema", "Strain warning");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema",
            "Above this largest spring strain (0.5 = stretched to 150 %) the status "
            "bar, the run summary and the recording's info warn that the cloth is "
            "over-stretched; the simulation goes on");
        s.step = 0.05;
    } else if (k == QLatin1String("unhealthyStrain")) {
        s.group = health;
        s.label = QCoreApplication::translate("SimulationSchema", "Unhealthy strain");
        s.tooltip = QCoreApplication::translate(
            "SimulationSchema", "At this largest spring strain (9 = ten times the rest length) the "
                                "simulation stops as unhealthy");
        s.step = 0.5;
    }
}

} // namespace

QStringList simulationKeys() {
    QStringList keys;
    for (const Def& d : kDefs)
        keys << QString::fromLatin1(d.key);
    return keys;
}

ParamSchema makeSimulationSchema() {
    const SimulationSettings defaults;
    ParamSchema schema;
    for (const Def& d : kDefs) {
        ParamSpec s;
        s.key = QString::fromLatin1(d.key);
        s.type = d.type;
        s.apply = d.apply;
        s.defaultValue = simulationValue(defaults, s.key);
        if (d.type == ParamType::Double || d.type == ParamType::Int) {
            s.minimum = d.lo;
            s.maximum = d.hi;
        }
        if (s.key == QLatin1String("seed")) {
            s.integral = true;
            s.defaultValue = static_cast<double>(defaults.seed);
        }
        if (d.type == ParamType::Enum)
            for (const QString& id : knownIntegrators())
                s.enumItems.append({id, integratorLabel(id)});
        describeSpec(s);
        schema.add(s);
    }
    return schema;
}

ApplyMode simulationApplyMode(const QString& key) {
    const Def* d = findDef(key);
    return d ? d->apply : ApplyMode::Rebuild;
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
    if (key == QLatin1String("selfCollision"))
        return s.selfCollision;
    if (key == QLatin1String("clothCollision"))
        return s.clothCollision;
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
    const Def* d = findDef(key);
    if (!d || !*d->integrators)
        return {};
    return QString::fromLatin1(d->integrators).split(QLatin1Char(','));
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

Status validateSimulation(const SimulationSettings& s, const QString& prefix) {
    SimulationSettings tmp = s;
    for (const QString& k : simulationKeys())
        if (Status set = setSimulationValue(&tmp, k, simulationValue(s, k), prefix); !set)
            return set;
    return Status::success();
}

Status setSimulationValue(SimulationSettings* s, const QString& key, const QVariant& v,
                          const QString& prefix) {
    const QString name = prefix + key;
    const Def* def = findDef(key);
    if (!def)
        return Failure{tr("%1: unknown simulation setting (one of %2)")
                           .arg(name, simulationKeys().join(QStringLiteral(", ")))};
    if (key == QLatin1String("integrator")) {
        if (v.typeId() != QMetaType::QString)
            return Failure{
                tr("%1: %2 is not a string (one of %3)")
                    .arg(name, describeValue(v), knownIntegrators().join(QStringLiteral(", ")))};
        const QString id = v.toString();
        if (!knownIntegrators().contains(id))
            return Failure{tr("%1: unknown integrator \"%2\" (one of %3)")
                               .arg(name, id, knownIntegrators().join(QStringLiteral(", ")))};
        s->integrator = id;
        return Status::success();
    }
    if (key == QLatin1String("dt"))
        return realNumber(v, name, *def, tr("seconds, %1 to %2").arg(num(def->lo), num(def->hi)),
                          &s->dt);
    if (key == QLatin1String("substeps"))
        return wholeNumber(v, name, *def, &s->substeps);
    if (key == QLatin1String("solverSubsteps"))
        return wholeNumber(v, name, *def, &s->solverSubsteps);
    if (key == QLatin1String("solverIterations"))
        return wholeNumber(v, name, *def, &s->solverIterations);
    if (def->type == ParamType::Bool) {
        if (v.typeId() != QMetaType::Bool)
            return Failure{tr("%1: %2 is not true or false").arg(name, describeValue(v))};
        bool* flag = &s->multilevel;
        if (key == QLatin1String("longRange"))
            flag = &s->longRange;
        else if (key == QLatin1String("selfCollision"))
            flag = &s->selfCollision;
        else if (key == QLatin1String("clothCollision"))
            flag = &s->clothCollision;
        *flag = v.toBool();
        return Status::success();
    }
    if (key == QLatin1String("strainLimit"))
        return realNumber(v, name, *def, tr("0 = off, up to %1").arg(num(def->hi)),
                          &s->strainLimit);
    if (key == QLatin1String("warnStrain") || key == QLatin1String("unhealthyStrain"))
        return realNumber(v, name, *def, tr("a strain, %1 to %2").arg(num(def->lo), num(def->hi)),
                          key == QLatin1String("warnStrain") ? &s->warnStrain
                                                             : &s->unhealthyStrain);
    // The seed: a whole number up to 2^53 (exact in a JSON number and in a double).
    const QString maxSeed = QString::number(static_cast<qulonglong>(def->hi));
    if (v.typeId() == QMetaType::ULongLong || v.typeId() == QMetaType::UInt) {
        const qulonglong u = v.toULongLong();
        if (static_cast<double>(u) > def->hi)
            return Failure{
                tr("%1: %2 is out of range (0 to %3)").arg(name, QString::number(u), maxSeed)};
        s->seed = u;
        return Status::success();
    }
    const double d = v.toDouble();
    if (!isNumberValue(v) || !std::isfinite(d) || std::floor(d) != d)
        return Failure{
            tr("%1: %2 is not a whole number (0 to %3)").arg(name, describeValue(v), maxSeed)};
    if (d < def->lo || d > def->hi)
        return Failure{tr("%1: %2 is out of range (0 to %3)").arg(name, num(d), maxSeed)};
    s->seed = v.typeId() == QMetaType::Double ? static_cast<quint64>(d)
                                              : static_cast<quint64>(v.toLongLong());
    return Status::success();
}

Status parseSimulationValue(SimulationSettings* s, const QString& key, const QString& text,
                            const QString& prefix) {
    const QString t = text.trimmed();
    const Def* def = findDef(key);
    if (!def || def->type == ParamType::Enum)
        return setSimulationValue(s, key, t, prefix);
    if (key == QLatin1String("seed")) {
        bool ok = false;
        const qulonglong u = t.toULongLong(&ok);
        if (ok)
            return setSimulationValue(s, key, u, prefix);
    }
    if (def->type == ParamType::Bool) {
        if (const std::optional<bool> b = parseBoolText(t))
            return setSimulationValue(s, key, *b, prefix);
        return Failure{tr("%1: \"%2\" is not true or false").arg(prefix + key, text)};
    }
    bool ok = false;
    const double d = t.toDouble(&ok);
    if (!ok)
        return Failure{tr("%1: \"%2\" is not a number").arg(prefix + key, text)};
    return setSimulationValue(s, key, d, prefix);
}

} // namespace telar
