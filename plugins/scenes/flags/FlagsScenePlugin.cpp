#include "FlagsScenePlugin.h"

#include "FlagRig.h"
#include "FlagsController.h"
#include "SpringSchema.h"

namespace telar {

namespace {
QString textureKey(int k) {
    return QStringLiteral("texture%1").arg(k + 1);
}
} // namespace

ParamSchema FlagsScenePlugin::schema() const {
    ParamSchema s;
    const QString flags = tr("Flags");
    s.addInt(QStringLiteral("flagCount"), tr("Flags"), flags, kMaxFlags, 1, kMaxFlags, {},
             tr("How many poles stand in the row."));
    s.addInt(QStringLiteral("columns"), tr("Columns"), flags, 16, 2, 256, {},
             tr("Particles along each flag's length; the rows follow from the height so that "
                "the cells are square (at most 256 per side)."));
    s.addDouble(QStringLiteral("length"), tr("Length"), flags, 1.35, 0.1, 10.0, QStringLiteral("m"),
                tr("From the pole (hoist) to the free edge (fly)."))
        .step = 0.05;
    s.addDouble(QStringLiteral("height"), tr("Height"), flags, 0.9, 0.1, 10.0, QStringLiteral("m"),
                tr("Along the pole; rounded to whole cells."))
        .step = 0.05;
    s.addDouble(QStringLiteral("totalMass"), tr("Mass of each flag"), flags, 0.16, 0.001, 100.0,
                QStringLiteral("kg"), tr("Flag fabric weighs about 130 g/m²."), ApplyMode::Live)
        .step = 0.01;
    s.addInt(QStringLiteral("pins"), tr("Pinned points"), flags, 4, 1, 256, {},
             tr("Points of each pole edge tied to the pole, top and bottom included."));
    s.addDouble(QStringLiteral("initialAngle"), tr("Initial angle"), flags, 10.0, -90.0, 90.0,
                QStringLiteral("°"),
                tr("Angle of the still flags about their poles at the start, from the wind "
                   "direction."))
        .step = 5.0;
    clothparams::addSprings(s, scenes::flagSprings());
    clothparams::addFabric(s);

    const QString poles = tr("Poles");
    s.addDouble(QStringLiteral("poleHeight"), tr("Pole height"), poles, 3.2, 0.5, 30.0,
                QStringLiteral("m"))
        .step = 0.1;
    s.addDouble(QStringLiteral("poleRadius"), tr("Pole radius"), poles, 0.03, 0.005, 0.5,
                QStringLiteral("m"))
        .step = 0.005;
    s.addDouble(QStringLiteral("poleSpacing"), tr("Pole spacing"), poles, 2.2, 0.2, 20.0,
                QStringLiteral("m"),
                tr("Distance between neighbouring poles, along the wind; more than a flag's "
                   "length keeps the flags apart."))
        .step = 0.1;

    s.addBool(QStringLiteral("windAtStart"), tr("Wind at start"), tr("Wind"), false,
              tr("Whether the wind blows from the start; \"toggle-wind\" (W) switches it. The "
                 "seed starts calm and lets the user call the wind."));

    const QString look = tr("Look");
    for (int k = 0; k < kMaxFlags; ++k)
        s.addFile(textureKey(k), tr("Flag %1 texture").arg(k + 1), look,
                  QStringLiteral(":/scenes/flags/flag%1.png").arg(k + 1),
                  tr("Images (*.png *.jpg *.jpeg *.bmp)"),
                  tr("Image on the flag: left edge at the pole, top edge at the top."));
    s.addColor(QStringLiteral("poleColor"), tr("Pole colour"), look, QStringLiteral("#e6e6e6"), {},
               ApplyMode::Rebuild);
    s.addColor(QStringLiteral("groundColor"), tr("Ground colour"), look, QStringLiteral("#8a8f84"),
               tr("The square the poles stand on."), ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> FlagsScenePlugin::actions() const {
    SceneAction t;
    t.id = QStringLiteral("toggle-wind");
    t.label = tr("Wind on/off");
    t.defaultKey = QStringLiteral("W");
    t.kind = SceneAction::Kind::Toggle;
    t.tooltip = tr("Switches the wind on all the flags off, or on again: it then grows from "
                   "calm over its ramp-up time.");
    return {t};
}

QList<ForceRef> FlagsScenePlugin::defaultForces() const {
    // Same wind for all; the per-cloth gust schedules make each flag its own (§5.1.2).
    return scenes::flagDefaultForces(3.5);
}

SimulationSettings FlagsScenePlugin::defaultSimulation() const {
    return scenes::flagDefaultSimulation();
}

bool FlagsScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {

    const int n = paramInt(v, QStringLiteral("flagCount"));
    const double spacing = paramDouble(v, QStringLiteral("poleSpacing"));
    scenes::FlagRig rig;
    rig.columns = paramInt(v, QStringLiteral("columns"));
    rig.length = paramDouble(v, QStringLiteral("length"));
    rig.height = paramDouble(v, QStringLiteral("height"));
    rig.mass = paramDouble(v, QStringLiteral("totalMass"));
    rig.pins = paramInt(v, QStringLiteral("pins"));
    rig.yawDegrees = paramDouble(v, QStringLiteral("initialAngle"));
    rig.structural = clothparams::springs(v, SpringFamily::Structural);
    rig.bend = clothparams::springs(v, SpringFamily::Bend);
    rig.shear = clothparams::springs(v, SpringFamily::Shear);
    rig.fabric = clothparams::fabric(v);
    rig.model = v.value(QStringLiteral("fabricModel")).toString();
    rig.poleHeight = paramDouble(v, QStringLiteral("poleHeight"));
    rig.poleRadius = paramDouble(v, QStringLiteral("poleRadius"));
    rig.poleColor = paramString(v, QStringLiteral("poleColor"));
    for (int k = 0; k < n; ++k) {
        rig.name = QStringLiteral("flag%1").arg(k + 1);
        rig.poleBase = Vec3((k - 0.5 * (n - 1)) * spacing, 0.0, 0.0);
        if (rig.addTo(b).isNull())
            return false;
        ClothLook cl;
        cl.texture = paramString(v, textureKey(k));
        cl.color = QStringLiteral("#ffffff");
        b.addClothLook(cl);
    }
    // A paved square rather than grass: the ceremonial setting of the seed's §5.1.2.
    scenes::addGround(b, paramString(v, QStringLiteral("groundColor")));
    b.setSky(QStringLiteral("#5b95cf"), QStringLiteral("#e4eef8"));
    // From the front, slightly downwind and above: the whole row in frame.
    const double rowHalf = 0.5 * (n - 1) * spacing + rig.length;
    const double top = rig.topHeight();
    b.setCamera({Vec3(0.5 * rig.length + 0.5, top - 0.5, 1.5 + 1.6 * rowHalf),
                 Vec3(0.5 * rig.length, top - 0.7 * rig.height, 0.0), 40.0});

    b.setController(new scenes::FlagsController(v, paramBool(v, QStringLiteral("windAtStart"))));
    return true;
}

} // namespace telar
