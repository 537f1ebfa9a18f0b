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
    physics::SpringKind kind;
    const char* stiffness;
    const char* damping;
};

constexpr SpringKeys kSpringKeys[] = {
    {physics::SpringKind::Structural, "structuralStiffness", "structuralDamping"},
    {physics::SpringKind::Bend, "bendStiffness", "bendDamping"},
    {physics::SpringKind::Shear, "shearStiffness", "shearDamping"},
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
    const physics::SpringParams* defs[] = {&d.structural, &d.bend, &d.shear};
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

physics::SpringParams springs(const ParamValues& v, physics::SpringKind kind) {
    for (const SpringKeys& k : kSpringKeys)
        if (k.kind == kind)
            return {paramDouble(v, QString::fromLatin1(k.stiffness)),
                    paramDouble(v, QString::fromLatin1(k.damping))};
    return {};
}

void apply(const ParamValues& v, physics::ClothBuilder* b) {
    b->width = paramInt(v, QStringLiteral("columns"));
    b->height = paramInt(v, QStringLiteral("rows"));
    b->sizeAlongU(paramDouble(v, QStringLiteral("width")));
    b->totalMass = paramDouble(v, QStringLiteral("totalMass"));
    b->structural = springs(v, physics::SpringKind::Structural);
    b->bend = springs(v, physics::SpringKind::Bend);
    b->shear = springs(v, physics::SpringKind::Shear);
}

double height(const ParamValues& v) {
    return paramDouble(v, QStringLiteral("height"));
}

double spacingAlongV(const ParamValues& v) {
    return height(v) / std::max(1, paramInt(v, QStringLiteral("rows")) - 1);
}

int build(const ParamValues& v, const physics::ClothBuilder& b, physics::World& w) {
    physics::ClothBuilder rect = b;
    const double sv = spacingAlongV(v);
    // Square cells (to round-off) keep the builder's square grid.
    rect.spacingV = std::abs(sv - b.spacing) <= 1e-12 * b.spacing ? 0.0 : sv;
    return rect.addTo(w);
}

bool applyLive(physics::World& w, const QString& key, const QVariant& value) {
    if (key == QLatin1String("totalMass")) {
        bool ok = false;
        const double m = value.toDouble(&ok);
        if (!ok || !(m > 0.0))
            return false;
        auto& s = w.state();
        for (const physics::Cloth& c : w.cloths()) {
            const double invM = static_cast<double>(c.count()) / m;
            for (physics::Index k = 0; k < c.count(); ++k)
                if (s.invMass[c.first + k] != 0.0)
                    s.invMass[c.first + k] = invM;
        }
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
        // Keep the other half of the pair as it is now in the world.
        physics::SpringParams p;
        const physics::SpringSet& sp = w.springs();
        for (std::size_t s = 0; s < sp.size(); ++s)
            if (sp.kind(s) == k.kind) {
                p = {sp.stiffness(s), sp.damping(s)};
                break;
            }
        (isK ? p.stiffness : p.damping) = x;
        w.springs().setParams(k.kind, p);
        return true;
    }
    return false;
}

} // namespace telar::clothparams
