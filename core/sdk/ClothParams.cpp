#include "ClothParams.h"

#include "sdk/FabricLibrary.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace telar::clothparams {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("ClothParams", s);
}

struct SpringKeys {
    SpringFamily kind;
    const char* stiffness;
    const char* damping;
};

constexpr SpringKeys kSpringKeys[] = {
    {SpringFamily::Structural, "structuralStiffness", "structuralDamping"},
    {SpringFamily::Bend, "bendStiffness", "bendDamping"},
    {SpringFamily::Shear, "shearStiffness", "shearDamping"},
};

/// The scene's custom-fabric keys, in the order of fabricValueKeys() (whose units and
/// factors to SI they use), with their form's range and step.
struct FabricKey {
    const char* key;
    double minimum, maximum, step;
    int decimals;
};

const FabricKey kFabricKeys[] = {
    {"fabricArealDensity", 1.0, 5000.0, 5.0, 1}, {"fabricTensileWarp", 1.0, 1e6, 100.0, 0},
    {"fabricTensileWeft", 1.0, 1e6, 100.0, 0},   {"fabricShear", 0.0, 1e5, 1.0, 1},
    {"fabricBendingWarp", 0.0, 1e5, 0.5, 2},     {"fabricBendingWeft", 0.0, 1e5, 0.5, 2},
    {"fabricDamping", 0.0, 100.0, 0.1, 2},       {"fabricThickness", 0.0, 50.0, 0.05, 3},
};

static_assert(std::size(kFabricKeys) == 8, "one custom key per value of fabricValueKeys()");

/// The library's description of the k-th custom key's value.
const FabricValueKey& valueOf(std::size_t k) {
    return fabricValueKeys()[k];
}

const char* const kFabricLabels[] = {
    QT_TRANSLATE_NOOP("ClothParams", "Areal density"),
    QT_TRANSLATE_NOOP("ClothParams", "Tensile stiffness, warp"),
    QT_TRANSLATE_NOOP("ClothParams", "Tensile stiffness, weft"),
    QT_TRANSLATE_NOOP("ClothParams", "Shear rigidity"),
    QT_TRANSLATE_NOOP("ClothParams", "Bending rigidity, warp"),
    QT_TRANSLATE_NOOP("ClothParams", "Bending rigidity, weft"),
    QT_TRANSLATE_NOOP("ClothParams", "Damping time"),
    QT_TRANSLATE_NOOP("ClothParams", "Thickness"),
};

const char* const kFabricTips[] = {
    QT_TRANSLATE_NOOP("ClothParams", "Mass per area of the fabric (its weight, g/m²)."),
    QT_TRANSLATE_NOOP("ClothParams", "Tension per unit width per unit strain along the warp "
                                     "(the cloth's width, u)."),
    QT_TRANSLATE_NOOP("ClothParams", "Tension per unit width per unit strain along the weft "
                                     "(the cloth's height, v)."),
    QT_TRANSLATE_NOOP("ClothParams", "In-plane shear force per unit width per radian."),
    QT_TRANSLATE_NOOP("ClothParams", "Moment per unit width per unit curvature for bending "
                                     "along the warp (KES-F B-1, FAST B-1)."),
    QT_TRANSLATE_NOOP("ClothParams", "Moment per unit width per unit curvature for bending "
                                     "along the weft (KES-F B-2, FAST B-2)."),
    QT_TRANSLATE_NOOP("ClothParams", "Stiffness-proportional damping: each spring's damping "
                                     "is this time × its stiffness."),
    QT_TRANSLATE_NOOP("ClothParams", "Thickness of the fabric (for contact)."),
};

} // namespace

namespace {
QList<EnumItem> fabricItems(bool custom) {
    const QString lang = QLocale().name();
    QList<EnumItem> items;
    items.append({QStringLiteral("springs"), tr("Springs (per-spring constants)")});
    for (const FabricPreset& p : FabricLibrary::builtIn().presets())
        items.append({p.id, p.displayName(lang)});
    if (custom)
        items.append({QStringLiteral("custom"), tr("Custom fabric")});
    return items;
}
} // namespace

void addFabricChoice(ParamSchema& s, const QString& group) {
    s.addEnum(QStringLiteral("fabric"), tr("Fabric"), group, fabricItems(false),
              QStringLiteral("springs"),
              tr("What the cloth is made of: a preset in physical units (its mass from the "
                 "fabric), or the per-spring constants and the mass above."));
}

void addFabric(ParamSchema& s, const QString& defaultFabric) {
    const QString group = tr("Fabric");
    const QList<EnumItem> items = fabricItems(true);
    s.addEnum(QStringLiteral("fabric"), tr("Fabric"), group, items, defaultFabric,
              tr("What the cloth is made of. A fabric is in physical units and behaves the same "
                 "at every resolution; its values and their sources are in docs/fabrics.md and "
                 "`telar-cli fabrics`. \"Springs\" uses the per-spring constants and the total "
                 "mass; \"Custom fabric\" the values below."));
    s.addEnum(QStringLiteral("fabricModel"), tr("Internal forces"), group,
              {{QStringLiteral("springs"), tr("Springs and bending elements")},
               {QStringLiteral("energies"), tr("The study's energies (§2)")}},
              QStringLiteral("springs"),
              tr("How a fabric's internal forces are made: springs and bending elements for the "
                 "actual cells, or the study's particle energies (repel, stretch, bend, trellis; "
                 "Breen, House & Wozny 1994), which need an explicit integrator and a small time "
                 "step. Not used with \"Springs\" as the fabric."));
    const ParamValues defaults = fabricValues(QStringLiteral("cotton-plain"));
    const FabricDesc fallback;
    for (std::size_t k = 0; k < std::size(kFabricKeys); ++k) {
        const FabricKey& f = kFabricKeys[k];
        const FabricValueKey& val = valueOf(k);
        const QString key = QString::fromLatin1(f.key);
        const double def = defaults.contains(key) ? defaults.value(key).toDouble()
                                                  : fallback.*(val.field) / val.toSi;
        ParamSpec& spec = s.addDouble(key, tr(kFabricLabels[k]), group, def, f.minimum, f.maximum,
                                      QString::fromUtf8(val.unit),
                                      tr(kFabricTips[k]) + QLatin1Char(' ') +
                                          tr("Used when the fabric is \"Custom fabric\"."));
        spec.step = f.step;
        spec.decimals = f.decimals;
    }
}

std::optional<FabricDesc> fabric(const ParamValues& v) {
    const QString id = v.value(QStringLiteral("fabric")).toString();
    if (id.isEmpty() || id == QLatin1String("springs"))
        return std::nullopt;
    if (id == QLatin1String("custom")) {
        FabricDesc d;
        for (std::size_t k = 0; k < std::size(kFabricKeys); ++k) {
            const QString key = QString::fromLatin1(kFabricKeys[k].key);
            if (v.contains(key))
                d.*(valueOf(k).field) = paramDouble(v, key) * valueOf(k).toSi;
        }
        return d;
    }
    if (const FabricPreset* p = FabricLibrary::builtIn().find(id))
        return p->values;
    return std::nullopt;
}

ParamValues fabricValues(const QString& id) {
    ParamValues out;
    const FabricPreset* p = FabricLibrary::builtIn().find(id);
    if (!p)
        return out;
    for (std::size_t k = 0; k < std::size(kFabricKeys); ++k)
        out.insert(QString::fromLatin1(kFabricKeys[k].key),
                   p->values.*(valueOf(k).field) / valueOf(k).toSi);
    return out;
}

ClothId addCloth(SceneBuilder& b, const ClothDesc& d, const ParamValues& v) {
    const QString model = v.value(QStringLiteral("fabricModel")).toString();
    const bool ownModel = !model.isEmpty() && model != QLatin1String("springs");
    if (const std::optional<FabricDesc> f = fabric(v)) {
        if (!ownModel)
            return b.addFabricCloth(d, *f);
        FabricClothOptions o;
        o.model = model;
        return b.addFabricClothWith(d, *f, o);
    }
    if (ownModel) {
        b.fail(tr("fabricModel: \"%1\" needs a fabric in physical units (fabric is \"springs\")")
                   .arg(model));
        return {};
    }
    return b.addCloth(d);
}

void addTo(ParamSchema& s, const ClothParamDefaults& d, const QString& group,
           const QString& massLabel) {
    s.addInt(QStringLiteral("columns"), tr("Columns"), group, d.columns, 2, d.maxGrid,
             tr("particles"), tr("Particles along the cloth's width."));
    s.addInt(QStringLiteral("rows"), tr("Rows"), group, d.rows, 2, d.maxGrid, tr("particles"),
             tr("Particles along the cloth's height."));
    s.addDouble(QStringLiteral("width"), tr("Width"), group, d.width, 0.01, d.maxWidth,
                QStringLiteral("m"), tr("Rest width of the cloth."))
        .step = 0.05;
    s.addDouble(QStringLiteral("height"), tr("Height"), group, d.height, 0.01, d.maxWidth,
                QStringLiteral("m"),
                tr("Rest height of the cloth. Cells are best kept near square: width / "
                   "(columns − 1) ≈ height / (rows − 1)."))
        .step = 0.05;
    s.addDouble(QStringLiteral("totalMass"), massLabel.isEmpty() ? tr("Total mass") : massLabel,
                group, d.mass, 1e-4, 1000.0, QStringLiteral("kg"),
                tr("Mass of the cloth, spread evenly over its particles."), ApplyMode::Live)
        .step = 0.01;
    addSprings(s, {d.structural, d.bend, d.shear});
    addFabric(s);
}

void addSprings(ParamSchema& s, const SpringDefaults& d) {
    const QString group = tr("Springs");
    const SpringValues* defs[] = {&d.structural, &d.bend, &d.shear};
    const char* names[] = {QT_TRANSLATE_NOOP("ClothParams", "Structural"),
                           QT_TRANSLATE_NOOP("ClothParams", "Bend"),
                           QT_TRANSLATE_NOOP("ClothParams", "Shear")};
    const char* tips[] = {
        QT_TRANSLATE_NOOP("ClothParams",
                          "springs to the four neighbours: stretching (seed §3.2.1)"),
        QT_TRANSLATE_NOOP("ClothParams", "springs two particles apart: bending (seed §3.2.2)"),
        QT_TRANSLATE_NOOP("ClothParams", "diagonal springs: trellising (seed §3.2.3)")};
    for (int k = 0; k < 3; ++k) {
        const QString name = tr(names[k]);
        ParamSpec& stiff = s.addDouble(
            QString::fromLatin1(kSpringKeys[k].stiffness), tr("%1 stiffness").arg(name), group,
            defs[k]->stiffness, 0.0, 1e6, QStringLiteral("N/m"),
            tr("Hooke constant k of the %1. Per spring: a finer grid needs stiffer springs for "
               "the same fabric, and a smaller time step.")
                .arg(tr(tips[k])),
            ApplyMode::Live);
        stiff.step = 10.0;
        stiff.decimals = 2;
        ParamSpec& damp = s.addDouble(
            QString::fromLatin1(kSpringKeys[k].damping), tr("%1 damping").arg(name), group,
            defs[k]->damping, 0.0, 1e3, QStringLiteral("N·s/m"),
            tr("Damping along the spring axis of the %1: takes out vibration.").arg(tr(tips[k])),
            ApplyMode::Live);
        damp.step = 0.005;
        damp.decimals = 4;
    }
}

SpringValues springs(const ParamValues& v, SpringFamily kind) {
    for (const SpringKeys& k : kSpringKeys)
        if (k.kind == kind)
            return {paramDouble(v, QString::fromLatin1(k.stiffness)),
                    paramDouble(v, QString::fromLatin1(k.damping))};
    return {};
}

double height(const ParamValues& v) {
    return paramDouble(v, QStringLiteral("height"));
}

double spacingAlongV(const ParamValues& v) {
    return height(v) / std::max(1, paramInt(v, QStringLiteral("rows")) - 1);
}

ClothDesc clothDesc(const ParamValues& v, ClothDesc d) {
    d.columns = paramInt(v, QStringLiteral("columns"));
    d.rows = paramInt(v, QStringLiteral("rows"));
    d.spacing = paramDouble(v, QStringLiteral("width")) / (d.columns - 1);
    d.totalMass = paramDouble(v, QStringLiteral("totalMass"));
    d.structural = springs(v, SpringFamily::Structural);
    d.bend = springs(v, SpringFamily::Bend);
    d.shear = springs(v, SpringFamily::Shear);
    const double sv = spacingAlongV(v);
    // Square cells (to round-off) keep a square grid.
    d.spacingV = std::abs(sv - d.spacing) <= 1e-12 * d.spacing ? 0.0 : sv;
    return d;
}

bool applyLive(SceneContext& s, const QString& key, const QVariant& value) {
    if (key == QLatin1String("totalMass")) {
        bool ok = false;
        const double m = value.toDouble(&ok);
        if (!ok || !(m > 0.0))
            return false;
        for (int c = 0; c < s.clothCount(); ++c)
            s.setClothMass(s.cloth(c), m);
        return true;
    }
    for (const SpringKeys& k : kSpringKeys) {
        const bool isK = key == QLatin1String(k.stiffness);
        const bool isC = key == QLatin1String(k.damping);
        if (!isK && !isC)
            continue;
        bool ok = false;
        const double x = value.toDouble(&ok);
        if (!ok || !(x >= 0.0))
            return false;
        if (isK)
            s.setSpringStiffness(k.kind, x);
        else
            s.setSpringDamping(k.kind, x);
        return true;
    }
    return false;
}

} // namespace telar::clothparams
