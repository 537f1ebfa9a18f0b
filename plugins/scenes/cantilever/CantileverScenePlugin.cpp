#include "CantileverScenePlugin.h"

#include "CantileverController.h"
#include "TextileTest.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace telar {

namespace {
const QString kDefaultFabric = QStringLiteral("wool-plain");
constexpr double kAngleDegrees = 41.5; // ASTM D1388's inclined plane
constexpr double kMm = 1e-3;

/// Peirce's overhang 2c = 2 (B / w)^(1/3) of the default fabric along its warp, mm: the
/// overhang the scene starts with, so that it opens at 41.5°.
double defaultOverhangMm() {
    const FabricDesc f = scenes::presetFabric(kDefaultFabric);
    return std::round(20000.0 * std::cbrt(f.bendingWarp / (f.arealDensity * 9.81))) / 10.0;
}
} // namespace

ParamSchema CantileverScenePlugin::schema() const {
    ParamSchema s;
    const QString strip = tr("Strip");
    s.addDouble(QStringLiteral("length"), tr("Length"), strip, 200.0, 50.0, 1000.0,
                QStringLiteral("mm"),
                tr("Of the whole strip, on the platform and over its edge; rounded to whole "
                   "cells."))
        .step = 10.0;
    s.addDouble(QStringLiteral("stripWidth"), tr("Width"), strip, 25.0, 5.0, 100.0,
                QStringLiteral("mm"), tr("ASTM D1388: 25 mm."))
        .step = 1.0;
    auto& h = s.addDouble(QStringLiteral("spacing"), tr("Spacing"), strip, 5.0, 1.0, 20.0,
                          QStringLiteral("mm"),
                          tr("Distance between neighbouring particles; along the strip it is "
                             "adjusted slightly so that the overhang is a whole number of cells "
                             "and a half."));
    h.step = 0.5;
    h.decimals = 1;
    auto& l = s.addDouble(QStringLiteral("overhang"), tr("Overhang"), strip, defaultOverhangMm(),
                          5.0, 1000.0, QStringLiteral("mm"),
                          tr("How far the strip reaches beyond the platform's edge (at most the "
                             "strip's length less a cell and a half). At twice the bending "
                             "length c = (B / w)^(1/3) its tip lies 41.5° below the edge; the "
                             "default is that of the default fabric along its warp."));
    l.step = 1.0;
    l.decimals = 1;
    s.addEnum(QStringLiteral("direction"), tr("Cut along"), strip,
              {{QStringLiteral("warp"), tr("Warp")}, {QStringLiteral("weft"), tr("Weft")}},
              QStringLiteral("warp"),
              tr("The strip's length along the fabric's warp (its bending rigidity B_warp) or "
                 "along its weft."));
    scenes::addRequiredFabric(s, kDefaultFabric,
                              tr("The fabric the strip is cut from: a preset in physical units "
                                 "(docs/fabrics.md) or the custom values below."));

    const QString look = tr("Look");
    s.addColor(QStringLiteral("stripColor"), tr("Strip colour"), look, QStringLiteral("#4b8b6e"),
               {}, ApplyMode::Rebuild);
    s.addColor(QStringLiteral("platformColor"), tr("Platform colour"), look,
               QStringLiteral("#9c7a54"), {}, ApplyMode::Rebuild);
    s.addColor(QStringLiteral("lineColor"), tr("41.5° line colour"), look,
               QStringLiteral("#1f4e9c"), {}, ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> CantileverScenePlugin::actions() const {
    SceneAction push;
    push.id = QStringLiteral("push-strip");
    push.label = tr("Push over the edge");
    push.defaultKey = QStringLiteral("Right");
    push.tooltip = tr("Slides the strip one cell further over the platform's edge (the grid's "
                      "spacing: the edge stays midway between the last two held columns).");
    SceneAction pull;
    pull.id = QStringLiteral("pull-strip");
    pull.label = tr("Pull back");
    pull.defaultKey = QStringLiteral("Left");
    pull.tooltip = tr("Slides the strip one cell back onto the platform.");
    SceneAction reset;
    reset.id = QStringLiteral("reset-strip");
    reset.label = tr("Lay flat again");
    reset.defaultKey = QStringLiteral("R");
    reset.tooltip = tr("Puts the strip back flat, at rest and at the overhang it was built "
                       "with, to bend down again.");
    return {push, pull, reset};
}

QList<ForceRef> CantileverScenePlugin::defaultForces() const {
    // The measurement's damping (core/physics/Cantilever.cpp): a mass-proportional drag of
    // twice the first bending mode's ω for the default fabric and overhang, near critical,
    // so that the strip settles in well under a second instead of swinging on.
    const FabricDesc f = scenes::presetFabric(kDefaultFabric);
    const double omega =
        scenes::cantileverOmega(f.bendingWarp, f.arealDensity, defaultOverhangMm() * kMm);
    return scenes::settlingForces(omega);
}

SimulationSettings CantileverScenePlugin::defaultSimulation() const {
    // XPBD with 8 substeps, as the measurement; a step of 1/240 s (the measurement's is
    // 1/135 s for the default fabric) keeps a fine strip's bending exact too.
    SimulationSettings s;
    s.integrator = QStringLiteral("xpbd");
    s.dt = 1.0 / 240.0;
    s.substeps = 1;
    s.solverSubsteps = 8;
    return s;
}

bool CantileverScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {
    std::optional<FabricDesc> fabric = clothparams::fabric(v);
    if (!fabric) {
        b.fail(QStringLiteral("scene.fabric: the cantilever test needs a fabric in physical "
                              "units (a preset or \"custom\")"));
        return false;
    }
    const bool weft = paramString(v, QStringLiteral("direction")) == QLatin1String("weft");
    if (weft)
        *fabric = scenes::alongWeft(*fabric);
    if (!(fabric->bendingWarp > 0.0)) {
        b.fail(QStringLiteral("scene.fabric: the cantilever test needs a bending rigidity > 0"));
        return false;
    }
    const double length = paramDouble(v, QStringLiteral("length")) * kMm;
    const double width = paramDouble(v, QStringLiteral("stripWidth")) * kMm;
    const double nominal = paramDouble(v, QStringLiteral("spacing")) * kMm;
    if (length < 4.0 * nominal) {
        b.fail(QStringLiteral("scene.length: the strip must be at least four spacings long"));
        return false;
    }
    const double overhang =
        std::min(paramDouble(v, QStringLiteral("overhang")) * kMm, length - 1.5 * nominal);
    // Free columns beyond the one at +h/2 (at least one), and h so that the tip lies at
    // (free + 1/2) h: core/physics/Cantilever's grid, with the strip's rest on the platform.
    const int free = std::max(1, static_cast<int>(std::lround(overhang / nominal - 0.5)));
    const double hu = overhang / (free + 0.5);
    const int columns = std::max(free + 2, static_cast<int>(std::lround(length / hu)) + 1);
    const int rows = std::max(2, static_cast<int>(std::lround(width / nominal)) + 1);
    if (columns > 1024 || rows > 256) {
        b.fail(QStringLiteral("scene.spacing: %1 × %2 particles are too many; make the spacing "
                              "larger")
                   .arg(columns)
                   .arg(rows));
        return false;
    }
    const int pinned = columns - free;

    ClothDesc d;
    d.name = QStringLiteral("strip");
    d.columns = columns;
    d.rows = rows;
    d.spacing = hu;
    d.spacingV = width / (rows - 1);
    d.origin = Vec3(0.5 * hu - (pinned - 1) * hu, 0.0, -0.5 * width);
    d.u = Vec3(1, 0, 0);
    d.v = Vec3(0, 0, 1);
    for (int i = 0; i < pinned; ++i)
        for (int j = 0; j < rows; ++j)
            d.pins.push_back({i, j});
    FabricClothOptions o;
    o.model = paramString(v, QStringLiteral("fabricModel"));
    const ClothId cloth = b.addFabricClothWith(d, *fabric, o);
    if (cloth.isNull())
        return false;
    scenes::CantileverController::Strip strip;
    strip.cloth = cloth;
    strip.columns = columns;
    strip.rows = rows;
    strip.pinnedColumns = pinned;
    strip.spacing = hu;
    strip.start.resize(static_cast<std::size_t>(columns * rows));
    b.view().positions(cloth, strip.start.data(), static_cast<int>(strip.start.size()));

    ClothLook cl;
    cl.color = paramString(v, QStringLiteral("stripColor"));
    b.addClothLook(cl);

    // The platform under the held part, its top just below the strip, its edge at x = 0.
    const double back = (pinned - 1) * hu + 0.01;
    const double skin = std::max(0.5 * fabric->thickness, 2e-4);
    const double depth = 0.012;
    const double side = 0.5 * width + 0.01;
    Prop platform;
    platform.kind = Prop::Kind::Box;
    platform.a = Vec3(-0.5 * back, -skin - 0.5 * depth, 0.0);
    platform.b = Vec3(0.5 * back, 0.5 * depth, side);
    platform.color = paramString(v, QStringLiteral("platformColor"));
    b.addProp(platform);
    // The inclined plane's reference: the 41.5° line from the edge on either side of the
    // strip, as the instrument's side plates carry it.
    const double a = kAngleDegrees * std::numbers::pi / 180.0;
    const double reach = std::max(1.4 * overhang, 0.03);
    const Vec3 dir(std::cos(a), -std::sin(a), 0.0);
    for (const double z : {-0.5 * width - 0.003, 0.5 * width + 0.003}) {
        Prop line;
        line.kind = Prop::Kind::Cylinder;
        line.a = Vec3(0.0, -skin, z);
        line.b = line.a + reach * dir;
        line.radius = std::max(3e-4, 0.01 * reach);
        line.color = paramString(v, QStringLiteral("lineColor"));
        b.addProp(line);
    }
    // The far side plate, light, so that the strip's curve shows against it.
    const double x0 = -std::min(back, reach), x1 = reach * std::cos(a) + 0.01;
    const double y0 = -reach * std::sin(a) - 0.01, y1 = 0.01;
    Prop plate;
    plate.kind = Prop::Kind::Box;
    plate.a = Vec3(0.5 * (x0 + x1), 0.5 * (y0 + y1), -side - 0.002);
    plate.b = Vec3(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.001);
    plate.color = QStringLiteral("#e9e4d8");
    b.addProp(plate);

    b.setSky(QStringLiteral("#b7c4d0"), QStringLiteral("#f3f1ec"));
    // Close in on the edge from the front, on the tip's side and a little above: the view
    // frames the whole strip, which then recedes behind the overhang.
    const double view = std::max(overhang, 0.02);
    const Vec3 target(0.35 * view, -0.35 * view, 0.0);
    b.setCamera({target + (2.5 * view + 0.02) * Vec3(0.62, 0.28, 0.73).normalized(), target, 40.0});

    b.setController(new scenes::CantileverController(v, std::move(strip)));
    return true;
}

} // namespace telar
