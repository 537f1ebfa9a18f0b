#include "DropScenePlugin.h"

#include "ResetClothController.h"
#include "SpringSchema.h"

#include <cmath>
#include <vector>

namespace telar {

namespace {
QString sphereKey(int k, const char* what) {
    return QStringLiteral("sphere%1%2").arg(k + 1).arg(QLatin1String(what));
}

struct SphereDefault {
    Vec3 center;
    double radius;
    const char* color;
};
// Three spheres at different heights under the cloth (seed §5.2: "a distintas alturas"),
// placed so that the cloth meets them one after the other and drapes down between them.
const SphereDefault kSphereDefaults[DropScenePlugin::kSpheres] = {
    {Vec3(-0.35, 0.85, -0.2), 0.35, "#3b6fb6"},
    {Vec3(0.5, 0.5, 0.35), 0.3, "#e0a526"},
    {Vec3(0.3, 0.26, -0.6), 0.25, "#3f9b5a"},
};
} // namespace

ParamSchema DropScenePlugin::schema() const {
    ParamSchema s;
    const QString cloth = tr("Cloth");
    s.addInt(QStringLiteral("columns"), tr("Columns"), cloth, 25, 2, 256, {},
             tr("Particles along x; the rows follow from the depth so that the cells are square "
                "(at most 256 per side)."));
    s.addDouble(QStringLiteral("sizeX"), tr("Width"), cloth, 2.0, 0.1, 20.0, QStringLiteral("m"),
                tr("Along x."))
        .step = 0.1;
    s.addDouble(QStringLiteral("sizeZ"), tr("Depth"), cloth, 2.0, 0.1, 20.0, QStringLiteral("m"),
                tr("Along z; rounded to whole cells."))
        .step = 0.1;
    s.addDouble(QStringLiteral("totalMass"), tr("Mass"), cloth, 0.5, 0.001, 100.0,
                QStringLiteral("kg"), tr("Mass of the whole cloth (a tablecloth: ~125 g/m²)."),
                ApplyMode::Live)
        .step = 0.05;
    s.addDouble(QStringLiteral("dropHeight"), tr("Drop height"), cloth, 1.6, 0.0, 50.0,
                QStringLiteral("m"), tr("Height of the flat cloth when it is released."))
        .step = 0.1;
    s.addDouble(QStringLiteral("tilt"), tr("Tilt"), cloth, 0.0, -60.0, 60.0, QStringLiteral("°"),
                tr("Initial tilt of the cloth about the x axis (0 = horizontal, as in the "
                   "seed)."))
        .step = 5.0;
    // Soft bending so that the cloth folds into draping curtains between the spheres.
    // (values found by trial, not measured)
    clothparams::addSprings(s, {{600.0, 0.08}, {6.0, 0.002}, {200.0, 0.03}});
    clothparams::addFabric(s);

    const QString spheres = tr("Spheres");
    for (int k = 0; k < kSpheres; ++k) {
        const SphereDefault& d = kSphereDefaults[k];
        s.addBool(sphereKey(k, "Enabled"), tr("Sphere %1").arg(k + 1), spheres, true);
        s.addVec3(sphereKey(k, "Center"), tr("Sphere %1 centre").arg(k + 1), spheres, d.center,
                  -50.0, 50.0, QStringLiteral("m"));
        s.addDouble(sphereKey(k, "Radius"), tr("Sphere %1 radius").arg(k + 1), spheres, d.radius,
                    0.02, 10.0, QStringLiteral("m"))
            .step = 0.05;
        s.addColor(sphereKey(k, "Color"), tr("Sphere %1 colour").arg(k + 1), spheres,
                   QString::fromLatin1(d.color), {}, ApplyMode::Rebuild);
    }
    s.addDouble(QStringLiteral("sphereFriction"), tr("Sphere friction"), spheres, 0.5, 0.0, 2.0, {},
                tr("Coulomb friction of the cloth on the spheres: 0 lets the cloth slide off "
                   "(the seed's frictionless spheres), higher keeps it draped."))
        .step = 0.05;

    const QString floor = tr("Floor");
    s.addDouble(QStringLiteral("floorHeight"), tr("Floor height"), floor, 0.0, -50.0, 50.0,
                QStringLiteral("m"))
        .step = 0.1;
    s.addDouble(QStringLiteral("floorSize"), tr("Floor size"), floor, 8.0, 0.1, 200.0,
                QStringLiteral("m"), tr("Side of the square floor; the cloth falls off its edges."))
        .step = 0.5;
    s.addDouble(QStringLiteral("floorFriction"), tr("Floor friction"), floor, 0.6, 0.0, 2.0, {})
        .step = 0.05;

    const QString look = tr("Look");
    s.addFile(QStringLiteral("clothTexture"), tr("Cloth texture"), look,
              QStringLiteral(":/scenes/drop/cloth.png"), tr("Images (*.png *.jpg *.jpeg *.bmp)"));
    s.addColor(QStringLiteral("clothColor"), tr("Cloth tint"), look, QStringLiteral("#ffffff"), {},
               ApplyMode::Rebuild);
    s.addColor(QStringLiteral("floorColor"), tr("Floor colour"), look, QStringLiteral("#b9ad9a"),
               {}, ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> DropScenePlugin::actions() const {
    SceneAction reset;
    reset.id = QStringLiteral("reset-drop");
    reset.label = tr("Drop again");
    reset.defaultKey = QStringLiteral("R");
    reset.kind = SceneAction::Kind::Press;
    reset.tooltip = tr("Puts the cloth back up, flat and at rest, and lets it fall again.");
    return {reset};
}

QList<ForceRef> DropScenePlugin::defaultForces() const {
    ForceRef gravity{QStringLiteral("gravity"), {}, true};
    ForceRef drag{
        QStringLiteral("drag"),
        {{QStringLiteral("coefficient"), 0.05}, {QStringLiteral("massProportional"), true}},
        true};
    // Still air: the wind force with no wind resists the cloth's motion through its normals,
    // so the cloth falls like fabric (terminal speed ~3 m/s) and its edges flutter.
    ForceRef air{QStringLiteral("wind"),
                 {{QStringLiteral("velocity"), vec3ToVariant(Vec3::Zero())},
                  {QStringLiteral("normalCoeff"), 0.15},
                  {QStringLiteral("tangentCoeff"), 0.01},
                  {QStringLiteral("rampTime"), 0.0},
                  {QStringLiteral("turbulence"), 0.0},
                  {QStringLiteral("gusts"), false}},
                 true};
    return {gravity, drag, air};
}

SimulationSettings DropScenePlugin::defaultSimulation() const {
    // XPBD with substeps of 1/1920 s rests on the spheres as RK4 at 1/1200 s does, 1.5 times
    // faster; with 1/960 s substeps the cloth slides off the spheres to the floor
    // (docs/solvers.md, "Default solver per scene").
    SimulationSettings s;
    s.integrator = QStringLiteral("xpbd");
    s.dt = 1.0 / 240.0;
    s.substeps = 1;
    s.solverSubsteps = 8;
    return s;
}

bool DropScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {

    ClothDesc d;
    d.name = QStringLiteral("cloth");
    const double sx = paramDouble(v, QStringLiteral("sizeX"));
    const double sz = paramDouble(v, QStringLiteral("sizeZ"));
    d.columns = paramInt(v, QStringLiteral("columns"));
    d.spacing = sx / (d.columns - 1);
    d.rows = 1 + static_cast<int>(std::lround(sz / d.spacing));
    if (d.rows < 2 || d.rows > 256) {
        b.fail(QStringLiteral("scene.sizeZ: %1 rows (depth / spacing) are outside 2..256; change "
                              "the depth or the columns")
                   .arg(d.rows));
        return false;
    }
    d.totalMass = paramDouble(v, QStringLiteral("totalMass"));
    d.structural = clothparams::springs(v, SpringFamily::Structural);
    d.bend = clothparams::springs(v, SpringFamily::Bend);
    d.shear = clothparams::springs(v, SpringFamily::Shear);
    const double tilt = paramDouble(v, QStringLiteral("tilt")) * std::acos(-1.0) / 180.0;
    const double h = paramDouble(v, QStringLiteral("dropHeight"));
    const double depth = (d.rows - 1) * d.spacing;
    d.u = Vec3(1, 0, 0);
    d.v = Vec3(0, -std::sin(tilt), std::cos(tilt));
    d.origin = Vec3(-0.5 * sx, h, 0.0) - 0.5 * depth * d.v;
    const ClothId cloth = clothparams::addCloth(b, d, v);
    if (cloth.isNull())
        return false;
    std::vector<Vec3> start(static_cast<std::size_t>(d.columns * d.rows));
    b.view().positions(cloth, start.data(), static_cast<int>(start.size()));

    const double floorY = paramDouble(v, QStringLiteral("floorHeight"));
    if (floorY >= h) {
        b.fail(QStringLiteral("scene.floorHeight: the floor must be below the drop height"));
        return false;
    }
    const double friction = paramDouble(v, QStringLiteral("sphereFriction"));
    const std::optional<FabricDesc> fabric = clothparams::fabric(v);
    for (int k = 0; k < kSpheres; ++k) {
        if (!paramBool(v, sphereKey(k, "Enabled")))
            continue;
        SphereBodyDesc body;
        body.name = QStringLiteral("sphere%1").arg(k + 1);
        body.center = paramVec3(v, sphereKey(k, "Center"));
        body.radius = paramDouble(v, sphereKey(k, "Radius"));
        body.fixed = true;
        // Keeps the drawn cloth outside the drawn sphere. A fabric keeps half its thickness and
        // how far a flat triangle of a cell with its corners on the sphere dips into it (its
        // circumradius ρ = half the cell's diagonal: ρ² / (2 r) = h² / (4 r)), which vanishes as
        // the grid is refined; the per-spring model keeps its half spacing (its look).
        body.clothMargin =
            fabric ? 0.5 * fabric->thickness + d.spacing * d.spacing / (4.0 * body.radius)
                   : 0.5 * d.spacing;
        body.clothFriction = friction;
        // A cloth particle starting inside a sphere would be thrown out violently.
        for (const Vec3& x : start)
            if ((x - body.center).norm() < body.radius + body.clothMargin) {
                b.fail(QStringLiteral("scene.sphere%1Center: sphere %1 reaches into the cloth's "
                                      "starting position; lower it or raise the drop height")
                           .arg(k + 1));
                return false;
            }
        b.addSphereBody(body);
        BodyLook bl;
        bl.color = paramString(v, sphereKey(k, "Color"));
        b.addBodyLook(bl);
    }

    const double half = 0.5 * paramDouble(v, QStringLiteral("floorSize"));
    FloorDesc floor;
    floor.y = floorY;
    floor.xMin = floor.zMin = -half;
    floor.xMax = floor.zMax = half;
    floor.friction = paramDouble(v, QStringLiteral("floorFriction"));
    b.addFloor(floor);
    Prop floorProp;
    floorProp.kind = Prop::Kind::Plane;
    floorProp.a = Vec3(0, floorY, 0);
    floorProp.b = Vec3(half, 0, half);
    floorProp.color = paramString(v, QStringLiteral("floorColor"));
    b.addProp(floorProp);

    ClothLook cl;
    cl.texture = paramString(v, QStringLiteral("clothTexture"));
    cl.color = paramString(v, QStringLiteral("clothColor"));
    b.addClothLook(cl);
    b.setSky(QStringLiteral("#8fa9c4"), QStringLiteral("#eef2f6"));
    const double reach = std::max(sx, sz);
    b.setCamera({Vec3(1.1 * reach, floorY + 0.8 * h + 0.4, 1.45 * reach),
                 Vec3(0.0, floorY + 0.35 * h, 0.0), 45.0});

    b.setController(
        new scenes::ResetClothController(v, cloth, std::move(start), QStringLiteral("reset-drop")));
    return true;
}

} // namespace telar
