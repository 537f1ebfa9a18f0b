#include "CurtainScenePlugin.h"

#include "CurtainController.h"
#include "sdk/ClothParams.h"

#include <cmath>

namespace telar {

namespace {

QString key(const char* k) {
    return QString::fromLatin1(k);
}

} // namespace

ParamSchema CurtainScenePlugin::schema() const {
    ParamSchema s;
    // A light cotton curtain, 2.4 m wide and 2.1 m tall (0.16 kg/m²).
    ClothParamDefaults cloth;
    cloth.columns = 32;
    cloth.rows = 28;
    cloth.width = 2.4;
    cloth.height = 2.1;
    cloth.mass = 0.8;
    cloth.structural = {300.0, 0.04};
    cloth.bend = {6.0, 0.004};
    cloth.shear = {60.0, 0.01};
    clothparams::addTo(s, cloth, tr("Curtain"));

    const QString curtain = tr("Curtain");
    s.addDouble(key("railHeight"), tr("Rail height"), curtain, 2.3, 0.2, 20.0, QStringLiteral("m"),
                tr("Height of the curtain rail; the curtain hangs from it."))
        .step = 0.05;
    s.addInt(key("hooks"), tr("Hooks"), curtain, 9, 2, 256, {},
             tr("Number of top particles fixed to the rail, evenly spaced from edge to edge "
                "(seed §5.3: \"fijamos varias de sus partículas superiores\"). Between hooks "
                "the top edge sags a little."));
    s.addColor(key("curtainColor"), tr("Colour"), curtain, QStringLiteral("#ffffff"),
               tr("The curtain's colour, or the tint over its texture."), ApplyMode::Rebuild);
    s.addFile(key("curtainTexture"), tr("Texture"), curtain,
              QStringLiteral(":/scenes/curtain/textures/linen.png"),
              tr("Images (*.png *.jpg *.jpeg)"),
              tr("An image stretched over the curtain; empty "
                 "for a plain colour."));

    const QString sphere = tr("Sphere");
    s.addDouble(key("sphereRadius"), tr("Radius"), sphere, 0.3, 0.02, 5.0, QStringLiteral("m"))
        .step = 0.01;
    s.addDouble(key("sphereMass"), tr("Mass"), sphere, 2.0, 0.01, 1000.0, QStringLiteral("kg"))
        .step = 0.1;
    s.addDouble(key("sphereDrag"), tr("Air drag"), sphere, 4.0, 0.0, 1000.0,
                QStringLiteral("N·s/m"),
                tr("Friction with the medium, f = −c v (seed §3.5.1: the sphere feels gravity and "
                   "the medium like a particle). Sets the top speed: push force / drag."),
                ApplyMode::Live)
        .step = 0.1;
    s.addVec3(key("sphereStart"), tr("Start position"), sphere, Vec3(0.0, 0.3, 1.4), -50.0, 50.0,
              QStringLiteral("m"),
              tr("Where the sphere starts (the curtain hangs in the plane z = 0, the sphere in "
                 "front of it at z > 0)."));
    s.addDouble(key("pushForce"), tr("Push force"), sphere, 12.0, 0.0, 10000.0, QStringLiteral("N"),
                tr("Horizontal force while an arrow key is held."), ApplyMode::Live)
        .step = 1.0;
    s.addDouble(key("liftForce"), tr("Lift force"), sphere, 30.0, 0.0, 10000.0, QStringLiteral("N"),
                tr("Upward force while Page Up is held; above mass · g the sphere rises."),
                ApplyMode::Live)
        .step = 1.0;
    s.addDouble(key("sphereFriction"), tr("Friction with the cloth"), sphere, 0.15, 0.0, 2.0, {},
                tr("Coulomb coefficient between the sphere and the cloth sliding over it."))
        .step = 0.05;
    s.addColor(key("sphereColor"), tr("Colour"), sphere, QStringLiteral("#c0392b"), {},
               ApplyMode::Rebuild);

    const QString floor = tr("Floor");
    s.addDouble(key("floorSize"), tr("Size"), floor, 8.0, 1.0, 200.0, QStringLiteral("m"),
                tr("Side of the square floor."))
        .step = 0.5;
    s.addDouble(key("floorFriction"), tr("Friction"), floor, 0.4, 0.0, 2.0, {},
                tr("Coulomb coefficient of the floor, for the sphere and the curtain's hem."),
                ApplyMode::Live)
        .step = 0.05;
    s.addColor(key("floorColor"), tr("Colour"), floor, QStringLiteral("#8a6a4a"), {},
               ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> CurtainScenePlugin::actions() const {
    using K = SceneAction::Kind;
    return {
        {key("forward"), tr("Forward"), QStringLiteral("Up"), K::Hold,
         tr("Push the sphere towards the curtain.")},
        {key("back"), tr("Back"), QStringLiteral("Down"), K::Hold,
         tr("Push the sphere away from the curtain.")},
        {key("left"), tr("Left"), QStringLiteral("Left"), K::Hold, tr("Push the sphere left.")},
        {key("right"), tr("Right"), QStringLiteral("Right"), K::Hold, tr("Push the sphere right.")},
        {key("up"), tr("Up"), QStringLiteral("PgUp"), K::Hold,
         tr("Lift the sphere against gravity.")},
        {key("reset-sphere"), tr("Reset sphere"), QStringLiteral("Home"), K::Press,
         tr("Put the sphere back at its start position, at rest.")},
    };
}

QList<ForceRef> CurtainScenePlugin::defaultForces() const {
    // A light breeze through an open window behind the curtain: it billows the curtain
    // into the room, towards the sphere, and its lulls make it breathe (seed §5.3:
    // "afectada por la fuerza del viento").
    ForceRef wind{key("wind"),
                  {{key("velocity"), vec3ToVariant(Vec3(0.2, 0.0, 0.9))},
                   {key("rampTime"), 3.0},
                   {key("turbulence"), 0.3},
                   {key("gusts"), true},
                   {key("gustMeanInterval"), 4.0},
                   {key("gustDuration"), 1.5},
                   {key("gustFloor"), 0.2}},
                  true};
    return {{key("gravity"), {}, true}, {key("drag"), {{key("coefficient"), 0.1}}, true}, wind};
}

SimulationSettings CurtainScenePlugin::defaultSimulation() const {
    // XPBD at 1/60 s (8 substeps): since its tethers and stretch limits take their lengths from
    // the rest positions (issue 13), it hangs within 1 cm of RK4 at 1/1200 s (0.2 % strain
    // where RK4 stretches 5.5 % under the weight), and when the sphere hits it the cloth
    // stretches 5 % where implicit Euler at 1/60 s stretched 82 % (docs/solvers.md, "Default
    // solver per scene", issue 13).
    SimulationSettings s;
    s.integrator = QStringLiteral("xpbd");
    s.dt = 1.0 / 60.0;
    s.substeps = 1;
    return s;
}

bool CurtainScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {
    ClothDesc cd;
    cd.name = QStringLiteral("curtain");
    cd = clothparams::clothDesc(v, cd);
    const double width = paramDouble(v, key("width"));
    const double rail = paramDouble(v, key("railHeight"));
    const double height = clothparams::height(v);
    // The top row hangs just under the rail; the curtain spans x in [−width/2, width/2].
    cd.origin = Vec3(-0.5 * width, rail - 0.03, 0.0);
    cd.u = Vec3(1, 0, 0);
    cd.v = Vec3(0, -1, 0);
    const int hooks = std::min(paramInt(v, key("hooks")), cd.columns);
    for (int k = 0; k < hooks; ++k) {
        const int i = static_cast<int>(std::lround(k * (cd.columns - 1.0) / (hooks - 1)));
        cd.pins.push_back({i, 0});
    }
    if (rail - 0.03 - height < -0.5) {
        b.fail(tr("scene.railHeight: the curtain (%1 m tall) does not fit under a rail %2 m high")
                   .arg(height, 0, 'f', 2)
                   .arg(rail, 0, 'f', 2));
        return false;
    }
    if (clothparams::addCloth(b, cd, v).isNull())
        return false;

    // The floor catches the sphere and the curtain's hem.
    const double half = 0.5 * paramDouble(v, key("floorSize"));
    FloorDesc floor;
    floor.y = 0.0;
    floor.xMin = floor.zMin = -half;
    floor.xMax = floor.zMax = half;
    floor.friction = paramDouble(v, key("floorFriction"));
    floor.skin = 0.005;
    const ColliderId floorId = b.addFloor(floor);

    SphereBodyDesc sphere;
    sphere.name = QStringLiteral("sphere");
    sphere.radius = paramDouble(v, key("sphereRadius"));
    sphere.mass = paramDouble(v, key("sphereMass"));
    sphere.drag = paramDouble(v, key("sphereDrag"));
    sphere.fixed = false;
    sphere.gravity = true;
    sphere.clothMargin = 0.5 * cd.spacing; // keeps the drawn cloth outside the drawn sphere
    sphere.center = paramVec3(v, key("sphereStart"));
    sphere.center.y() = std::max(sphere.center.y(), sphere.radius); // never inside the floor
    sphere.clothFriction = paramDouble(v, key("sphereFriction"));
    const BodyId body = b.addSphereBody(sphere);
    if (body.isNull())
        return false;

    b.addClothLook(
        {paramString(v, key("curtainTexture")), paramString(v, key("curtainColor")), true});
    b.addBodyLook({paramString(v, key("sphereColor")), QString()});
    // The rail with a finial at each end.
    Prop rod;
    rod.kind = Prop::Kind::Cylinder;
    rod.a = Vec3(-0.5 * width - 0.15, rail, 0.0);
    rod.b = Vec3(0.5 * width + 0.15, rail, 0.0);
    rod.radius = 0.02;
    rod.color = QStringLiteral("#b08d57");
    b.addProp(rod);
    for (double sx : {-1.0, 1.0}) {
        Prop knob;
        knob.kind = Prop::Kind::Sphere;
        knob.a = Vec3(sx * (0.5 * width + 0.17), rail, 0.0);
        knob.radius = 0.04;
        knob.color = rod.color;
        b.addProp(knob);
    }
    Prop ground;
    ground.kind = Prop::Kind::Plane;
    ground.a = Vec3::Zero();
    ground.b = Vec3(half, 0.0, half);
    ground.color = paramString(v, key("floorColor"));
    b.addProp(ground);
    b.setSky(QStringLiteral("#7fb2e5"), QStringLiteral("#f2f5f8"));
    // Three-quarter view from the sphere's side: the sphere, the curtain and the dent.
    b.setCamera({Vec3(3.0, 1.9, 3.9), Vec3(0.0, 1.0, 0.3), 45.0});

    CurtainController::Settings cs;
    cs.body = body;
    cs.floor = floorId;
    cs.pushForce = paramDouble(v, key("pushForce"));
    cs.liftForce = paramDouble(v, key("liftForce"));
    cs.start = sphere.center;
    b.setController(new CurtainController(cs));
    return true;
}

} // namespace telar
