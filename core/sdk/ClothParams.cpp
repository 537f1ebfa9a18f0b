#include "ClothParams.h"

#include <QCoreApplication>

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

} // namespace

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
