#include "FlagScenePlugin.h"

#include "FlagController.h"
#include "FlagRig.h"
#include "SpringSchema.h"

namespace telar {

namespace {
const QString kTexture = QStringLiteral(":/scenes/flag/flag.png");
} // namespace

ParamSchema FlagScenePlugin::schema() const {
    ParamSchema s;
    const QString cloth = tr("Flag");
    s.addInt(QStringLiteral("columns"), tr("Columns"), cloth, 20, 2, 256, {},
             tr("Particles along the flag's length; the rows follow from the height so that "
                "the cells are square (at most 256 per side)."));
    s.addDouble(QStringLiteral("length"), tr("Length"), cloth, 1.5, 0.1, 10.0, QStringLiteral("m"),
                tr("From the pole (hoist) to the free edge (fly)."))
        .step = 0.05;
    s.addDouble(QStringLiteral("height"), tr("Height"), cloth, 1.0, 0.1, 10.0, QStringLiteral("m"),
                tr("Along the pole; rounded to whole cells."))
        .step = 0.05;
    s.addDouble(QStringLiteral("totalMass"), tr("Mass"), cloth, 0.2, 0.001, 100.0,
                QStringLiteral("kg"),
                tr("Mass of the whole flag (flag fabric weighs about 130 g/m²)."), ApplyMode::Live)
        .step = 0.01;
    s.addInt(QStringLiteral("pins"), tr("Pinned points"), cloth, 4, 1, 256, {},
             tr("Points of the pole edge tied to the pole, top and bottom included (the seed "
                "uses four)."));
    s.addDouble(QStringLiteral("initialAngle"), tr("Initial angle"), cloth, 10.0, -90.0, 90.0,
                QStringLiteral("°"),
                tr("Angle of the still flag about the pole at the start, from the wind "
                   "direction (a little breaks the symmetry)."))
        .step = 5.0;
    clothparams::addSprings(s, scenes::flagSprings());
    clothparams::addFabric(s);

    const QString pole = tr("Pole");
    s.addDouble(QStringLiteral("poleHeight"), tr("Pole height"), pole, 3.0, 0.5, 30.0,
                QStringLiteral("m"), tr("The flag's top edge sits just below the pole's top."))
        .step = 0.1;
    s.addDouble(QStringLiteral("poleRadius"), tr("Pole radius"), pole, 0.035, 0.005, 0.5,
                QStringLiteral("m"))
        .step = 0.005;

    const QString look = tr("Look");
    s.addFile(QStringLiteral("texture"), tr("Texture"), look, kTexture,
              tr("Images (*.png *.jpg *.jpeg *.bmp)"),
              tr("Image on the flag: left edge at the pole, top edge at the top."));
    s.addColor(QStringLiteral("clothColor"), tr("Tint"), look, QStringLiteral("#ffffff"),
               tr("Multiplies the texture (the colour of the flag when there is none)."),
               ApplyMode::Rebuild);
    s.addColor(QStringLiteral("poleColor"), tr("Pole colour"), look, QStringLiteral("#d9d9d9"), {},
               ApplyMode::Rebuild);
    s.addColor(QStringLiteral("groundColor"), tr("Ground colour"), look, QStringLiteral("#6a8f4e"),
               {}, ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> FlagScenePlugin::actions() const {
    SceneAction cut;
    cut.id = QStringLiteral("cut-wind");
    cut.label = tr("Cut wind");
    cut.defaultKey = QStringLiteral("Space");
    cut.kind = SceneAction::Kind::Hold;
    cut.tooltip = tr("While held there is no wind and the flag drops; on release the wind "
                     "comes back at once.");
    return {cut};
}

QList<ForceRef> FlagScenePlugin::defaultForces() const {
    // A lull every ~4 s (seed §5.1).
    return scenes::flagDefaultForces(4.0);
}

SimulationSettings FlagScenePlugin::defaultSimulation() const {
    return scenes::flagDefaultSimulation();
}

bool FlagScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {

    scenes::FlagRig rig;
    rig.name = QStringLiteral("flag");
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
    if (rig.addTo(b).isNull())
        return false;
    scenes::addGround(b, paramString(v, QStringLiteral("groundColor")));

    ClothLook cl;
    cl.texture = paramString(v, QStringLiteral("texture"));
    cl.color = paramString(v, QStringLiteral("clothColor"));
    b.addClothLook(cl);
    b.setSky(QStringLiteral("#4f8fd0"), QStringLiteral("#dcebf7"));
    // Three-quarter view from the front and a little downwind: the whole flying flag and
    // the top of the pole in frame, the ground below.
    const double top = rig.topHeight();
    b.setCamera({Vec3(1.2 * rig.length, top - 0.9 * rig.height, 1.2 + 2.0 * rig.length),
                 Vec3(0.55 * rig.length, top - 0.6 * rig.height, 0.0), 45.0});

    b.setController(new scenes::FlagController(v));
    return true;
}

} // namespace telar
