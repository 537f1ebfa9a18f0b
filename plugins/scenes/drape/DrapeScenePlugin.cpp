#include "DrapeScenePlugin.h"

#include "ResetClothController.h"
#include "TextileTest.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace telar {

namespace {
const QString kDefaultFabric = QStringLiteral("cotton-jersey");
constexpr double kMm = 1e-3;
constexpr double kSpecimenMm = 300.0; // ISO 9073-9
constexpr double kDiscMm = 180.0;
} // namespace

ParamSchema DrapeScenePlugin::schema() const {
    ParamSchema s;
    const QString specimen = tr("Specimen");
    s.addDouble(QStringLiteral("specimenDiameter"), tr("Specimen diameter"), specimen, kSpecimenMm,
                60.0, 1000.0, QStringLiteral("mm"),
                tr("The fabric disc (ISO 9073-9: 300 mm): the grid's cells whose centre lies "
                   "inside it."))
        .step = 10.0;
    s.addDouble(QStringLiteral("discDiameter"), tr("Pedestal diameter"), specimen, kDiscMm, 20.0,
                900.0, QStringLiteral("mm"),
                tr("The disc the specimen is held on (180 mm): its particles within it are "
                   "held. The specimen must reach beyond it by at least four spacings."))
        .step = 10.0;
    auto& h = s.addDouble(QStringLiteral("spacing"), tr("Spacing"), specimen, 7.5, 5.0, 20.0,
                          QStringLiteral("mm"),
                          tr("Distance between neighbouring particles of the square grid the "
                             "disc is cut from."));
    h.step = 0.5;
    h.decimals = 1;
    s.addDouble(QStringLiteral("pedestalHeight"), tr("Pedestal height"), specimen, 0.4, 0.1, 5.0,
                QStringLiteral("m"), tr("Height of the specimen above the floor."))
        .step = 0.05;
    scenes::addRequiredFabric(s, kDefaultFabric,
                              tr("The fabric the specimen is cut from: a preset in physical units "
                                 "(docs/fabrics.md) or the custom values below."));

    const QString look = tr("Look");
    s.addColor(QStringLiteral("specimenColor"), tr("Specimen colour"), look,
               QStringLiteral("#d9c27e"), {}, ApplyMode::Rebuild);
    s.addColor(QStringLiteral("pedestalColor"), tr("Pedestal colour"), look,
               QStringLiteral("#5d6a78"), {}, ApplyMode::Rebuild);
    s.addColor(QStringLiteral("floorColor"), tr("Floor colour"), look, QStringLiteral("#dcd8cf"),
               {}, ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> DrapeScenePlugin::actions() const {
    SceneAction reset;
    reset.id = QStringLiteral("reset-specimen");
    reset.label = tr("Lay flat again");
    reset.defaultKey = QStringLiteral("R");
    reset.tooltip = tr("Puts the specimen back flat and at rest, to drape again.");
    return {reset};
}

QList<ForceRef> DrapeScenePlugin::defaultForces() const {
    // The measurement's damping (core/physics/Drape.cpp): a mass-proportional drag of twice
    // the overhang's first bending mode (as a cantilever, of the softer direction) for the
    // default fabric, at least 2/s.
    const FabricDesc f = scenes::presetFabric(kDefaultFabric);
    const double omega =
        scenes::cantileverOmega(std::max(1e-9, std::min(f.bendingWarp, f.bendingWeft)),
                                f.arealDensity, 0.5 * (kSpecimenMm - kDiscMm) * kMm);
    return scenes::settlingForces(omega, 2.0);
}

SimulationSettings DrapeScenePlugin::defaultSimulation() const {
    // The measurement's solver: XPBD, 8 substeps of a 1/120 s step, no long-range
    // attachments (the particles outside the cut are held: no tethers to them) and no
    // coarse-grid limits.
    SimulationSettings s;
    s.integrator = QStringLiteral("xpbd");
    s.dt = 1.0 / 120.0;
    s.substeps = 1;
    s.solverSubsteps = 8;
    s.longRange = false;
    s.multilevel = false;
    return s;
}

bool DrapeScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {
    const std::optional<FabricDesc> fabric = clothparams::fabric(v);
    if (!fabric) {
        b.fail(QStringLiteral("scene.fabric: the drape test needs a fabric in physical units (a "
                              "preset or \"custom\")"));
        return false;
    }
    const double R = 0.5 * paramDouble(v, QStringLiteral("specimenDiameter")) * kMm;
    const double Rd = 0.5 * paramDouble(v, QStringLiteral("discDiameter")) * kMm;
    const double h = paramDouble(v, QStringLiteral("spacing")) * kMm;
    const double y0 = paramDouble(v, QStringLiteral("pedestalHeight"));
    if (!(2.0 * R > 2.0 * Rd + 4.0 * h)) {
        b.fail(QStringLiteral("scene.discDiameter: the specimen must reach beyond the pedestal "
                              "by at least four spacings"));
        return false;
    }
    // As core/physics/Drape: an even number of cells across, centred on the pedestal's axis,
    // so that the grid is symmetric about both axes.
    const int cellsAcross = 2 * static_cast<int>(std::ceil(R / h));
    const int n = cellsAcross + 1;
    if (n > 256) {
        b.fail(QStringLiteral("scene.spacing: %1 particles across are too many (at most 256); "
                              "make the spacing larger")
                   .arg(n));
        return false;
    }
    const double half = 0.5 * cellsAcross * h;
    ClothDesc d;
    d.name = QStringLiteral("specimen");
    d.columns = d.rows = n;
    d.spacing = h;
    d.origin = Vec3(-half, y0, -half);
    d.u = Vec3(1, 0, 0);
    d.v = Vec3(0, 0, 1);
    FabricClothOptions o;
    o.model = paramString(v, QStringLiteral("fabricModel"));
    o.keepCells.reserve(cellsAcross * cellsAcross);
    for (int j = 0; j < cellsAcross; ++j)
        for (int i = 0; i < cellsAcross; ++i) {
            const double cx = (i + 0.5) * h - half, cz = (j + 0.5) * h - half;
            o.keepCells.append(cx * cx + cz * cz <= R * R);
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double px = i * h - half, pz = j * h - half;
            if (px * px + pz * pz <= Rd * Rd)
                d.pins.push_back({i, j});
        }
    const ClothId cloth = b.addFabricClothWith(d, *fabric, o);
    if (cloth.isNull())
        return false;
    std::vector<Vec3> start(static_cast<std::size_t>(n * n));
    b.view().positions(cloth, start.data(), static_cast<int>(start.size()));
    ClothLook cl;
    cl.color = paramString(v, QStringLiteral("specimenColor"));
    b.addClothLook(cl);

    // The pedestal: the lower clamping disc just under the specimen (solid, so that a fold
    // never swings in under it) on a thin pillar.
    const QString pedestalColor = paramString(v, QStringLiteral("pedestalColor"));
    const double skin = std::max(0.5 * fabric->thickness, 5e-4);
    const double discThickness = 0.006;
    CylinderDesc disc;
    disc.a = Vec3(0.0, y0 - skin - discThickness, 0.0);
    disc.b = Vec3(0.0, y0 - skin, 0.0);
    disc.radius = Rd;
    b.addCylinder(disc);
    Prop discProp;
    discProp.kind = Prop::Kind::Cylinder;
    discProp.a = disc.a;
    discProp.b = disc.b;
    discProp.radius = Rd;
    discProp.color = pedestalColor;
    b.addProp(discProp);
    Prop pillar;
    pillar.kind = Prop::Kind::Cylinder;
    pillar.a = Vec3(0.0, 0.0, 0.0);
    pillar.b = disc.a;
    pillar.radius = std::min(0.02, 0.3 * Rd);
    pillar.color = pedestalColor;
    b.addProp(pillar);

    // The floor far below, the plane the shadow is measured on.
    const double floorHalf = std::max(1.0, 3.0 * R);
    FloorDesc floor;
    floor.y = 0.0;
    floor.xMin = floor.zMin = -floorHalf;
    floor.xMax = floor.zMax = floorHalf;
    b.addFloor(floor);
    Prop floorProp;
    floorProp.kind = Prop::Kind::Plane;
    floorProp.a = Vec3(0, 0, 0);
    floorProp.b = Vec3(floorHalf, 0, floorHalf);
    floorProp.color = paramString(v, QStringLiteral("floorColor"));
    b.addProp(floorProp);

    b.setSky(QStringLiteral("#9fb3c8"), QStringLiteral("#f2f4f6"));
    // From above at an angle, so that the folds show round the pedestal.
    b.setCamera({Vec3(0.0, y0 + 2.2 * R, 2.2 * R), Vec3(0.0, y0 - 0.25 * R, 0.0), 40.0});

    b.setController(new scenes::ResetClothController(v, cloth, std::move(start),
                                                     QStringLiteral("reset-specimen")));
    return true;
}

} // namespace telar
