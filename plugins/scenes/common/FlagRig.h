#pragma once
// A flag on a pole, the model of the seed's §5.1 shared by the flag and flags scenes: a
// vertical pole standing on the ground and a cloth pinned at a few points along the
// pole edge, flying downwind (+x).
#include "params/ParamSchema.h"
#include "sdk/ScenePlugin.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

namespace telar::scenes {

struct FlagRig {
    QString name = QStringLiteral("flag");
    int columns = 20;       ///< particles along the flag's length (hoist → fly)
    double length = 1.5;    ///< m, hoist to fly
    double height = 1.0;    ///< m, along the pole (rounded to whole square cells)
    double mass = 0.2;      ///< kg (flag fabric ≈ 130 g/m²)
    int pins = 4;           ///< pinned points along the pole edge, top and bottom included
    double yawDegrees = 10; ///< initial angle of the cloth about the pole from +x (towards -z)
    SpringValues structural, bend, shear;
    std::optional<FabricDesc> fabric;          ///< instead of the springs and the mass, when set
    QString model = QStringLiteral("springs"); ///< a fabric's internal-force model
    Vec3 poleBase = Vec3::Zero();              ///< m, on the ground
    double poleHeight = 3.0;                   ///< m
    double poleRadius = 0.035;                 ///< m
    QString poleColor = QStringLiteral("#d9d9d9");
    QString finialColor = QStringLiteral("#d4af37");

    static QString metres(double m) { return QString::number(m, 'f', 2) + QStringLiteral(" m"); }
    double spacing() const { return length / (columns - 1); }
    /// Rows of square cells closest to the height.
    int rows() const { return 1 + static_cast<int>(std::lround(height / spacing())); }
    /// Height of the flag's top edge above the pole base, m: just below the finial.
    double topHeight() const { return poleHeight - 3.0 * poleRadius; }

    /// Adds the cloth (pinned along its hoist edge, column 0), the pole as a collider, and the
    /// pole and its finial to the look; returns the cloth, or null after b.fail() with a
    /// readable message if the flag does not fit.
    ClothId addTo(SceneBuilder& b, int maxSide = 256) const {
        // Messages name the scene keys (the flag and flags scenes share them).
        const int r = rows();
        if (r < 2 || r > maxSide) {
            b.fail(QStringLiteral("scene.height: %1 would have %2 rows (height / spacing), outside "
                                  "2..%3; change the height or the columns")
                       .arg(name)
                       .arg(r)
                       .arg(maxSide));
            return {};
        }
        if (pins > r) {
            b.fail(QStringLiteral("scene.pins: %1 pins do not fit on the %2 rows of %3")
                       .arg(pins)
                       .arg(r)
                       .arg(name));
            return {};
        }
        const double drop = (r - 1) * spacing();
        if (drop > topHeight()) {
            b.fail(QStringLiteral("scene.height: %1 (%2) is taller than its pole allows (%3 up to "
                                  "its top edge)")
                       .arg(name, metres(drop), metres(topHeight())));
            return {};
        }
        ClothDesc d;
        d.name = name;
        d.columns = columns;
        d.rows = r;
        d.spacing = spacing();
        d.totalMass = mass;
        d.structural = structural;
        d.bend = bend;
        d.shear = shear;
        const double yaw = yawDegrees * std::numbers::pi / 180.0;
        d.u = Vec3(std::cos(yaw), 0.0, -std::sin(yaw));
        d.v = Vec3(0, -1, 0);
        d.origin = poleBase + Vec3(0, topHeight(), 0) + poleRadius * d.u;
        for (int k = 0; k < pins; ++k)
            d.pins.push_back(
                {0, pins == 1 ? 0 : static_cast<int>(std::lround(k * (r - 1.0) / (pins - 1)))});
        FabricClothOptions options;
        options.model = model.isEmpty() ? QStringLiteral("springs") : model;
        const ClothId cloth = fabric ? b.addFabricClothWith(d, *fabric, options) : b.addCloth(d);
        // The pole is solid: a flag that drops in a lull hangs beside it, never through it.
        CylinderDesc pole;
        pole.a = poleBase;
        pole.b = poleBase + Vec3(0, poleHeight, 0);
        pole.radius = poleRadius;
        pole.friction =
            0.0; // frictionless: a hanging flag slides off the pole when the wind returns
        b.addCylinder(pole);

        Prop poleProp;
        poleProp.kind = Prop::Kind::Cylinder;
        poleProp.a = pole.a;
        poleProp.b = pole.b;
        poleProp.radius = poleRadius;
        poleProp.color = poleColor;
        b.addProp(poleProp);
        Prop finial;
        finial.kind = Prop::Kind::Sphere;
        finial.a = pole.b + Vec3(0, poleRadius, 0);
        finial.radius = 1.8 * poleRadius;
        finial.color = finialColor;
        b.addProp(finial);
        return cloth;
    }
};

/// A grass floor at y = 0: a Plane prop and a floor collider, so that a flag that drops
/// far never sinks through the ground.
inline void addGround(SceneBuilder& b, const QString& color, double halfSize = 30.0) {
    FloorDesc floor;
    floor.y = 0.0;
    floor.friction = 0.5;
    b.addFloor(floor);
    Prop ground;
    ground.kind = Prop::Kind::Plane;
    ground.a = Vec3::Zero();
    ground.b = Vec3(halfSize, 0, halfSize);
    ground.color = color;
    b.addProp(ground);
}

/// The forces a flag scene starts with: gravity, light mass-proportional drag, and a fresh
/// breeze (7 m/s) reached over 3 s with a lull every `gustMeanInterval` seconds (§5.1).
inline QList<ForceRef> flagDefaultForces(double gustMeanInterval) {
    ForceRef gravity{QStringLiteral("gravity"), {}, true};
    ForceRef drag{
        QStringLiteral("drag"),
        {{QStringLiteral("coefficient"), 0.02}, {QStringLiteral("massProportional"), true}},
        true};
    ForceRef wind{QStringLiteral("wind"),
                  {{QStringLiteral("velocity"), vec3ToVariant(Vec3(7.0, 0.0, 0.0))},
                   {QStringLiteral("normalCoeff"), 0.6},
                   {QStringLiteral("tangentCoeff"), 0.02},
                   {QStringLiteral("rampTime"), 3.0},
                   {QStringLiteral("turbulence"), 0.2},
                   {QStringLiteral("gusts"), true},
                   {QStringLiteral("gustMeanInterval"), gustMeanInterval},
                   {QStringLiteral("gustDuration"), 1.2},
                   {QStringLiteral("gustFloor"), 0.15}},
                  true};
    return {gravity, drag, wind};
}

/// XPBD at 1/60 s with 24 substeps: the flag flies as with RK4 at 1/600 s × 2 substeps
/// (docs/solvers.md, "Default solver per scene"). 8 substeps flew the same in calm gusts
/// (6 % peak strain over 10 s) but stretched 23 % when the wind came back after a cut
/// (RK4: 14 %); 24 hold it to 6 % through the cut (issue 13: at most 10 % over 10 s with the
/// scene's actions), at 0.1 wall s per simulated s for the flag and 0.25 for the five.
inline SimulationSettings flagDefaultSimulation() {
    SimulationSettings s;
    s.integrator = QStringLiteral("xpbd");
    s.dt = 1.0 / 60.0;
    s.substeps = 1;
    s.solverSubsteps = 24;
    return s;
}

} // namespace telar::scenes
