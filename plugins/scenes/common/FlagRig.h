#pragma once
// A flag on a pole, the model of the seed's §5.1 shared by the flag and flags scenes: a
// vertical pole standing on the ground and a cloth pinned at a few points along the
// pole edge, flying downwind (+x).
#include "params/ParamSchema.h"
#include "physics/ClothBuilder.h"
#include "physics/CylinderCollider.h"
#include "physics/World.h"
#include "plugin/SceneLook.h"
#include "plugin/ScenePlugin.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace telar::scenes {

struct FlagRig {
    std::string name = "flag";
    int columns = 20;       ///< particles along the flag's length (hoist → fly)
    double length = 1.5;    ///< m, hoist to fly
    double height = 1.0;    ///< m, along the pole (rounded to whole square cells)
    double mass = 0.2;      ///< kg (flag fabric ≈ 130 g/m²)
    int pins = 4;           ///< pinned points along the pole edge, top and bottom included
    double yawDegrees = 10; ///< initial angle of the cloth about the pole from +x (towards -z)
    physics::SpringParams structural, bend, shear;
    physics::Vec3 poleBase = physics::Vec3::Zero(); ///< m, on the ground
    double poleHeight = 3.0;                        ///< m
    double poleRadius = 0.035;                      ///< m
    QString poleColor = QStringLiteral("#d9d9d9");
    QString finialColor = QStringLiteral("#d4af37");

    static std::string metres(double m) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f m", m);
        return buf;
    }
    double spacing() const { return length / (columns - 1); }
    /// Rows of square cells closest to the height.
    int rows() const { return 1 + static_cast<int>(std::lround(height / spacing())); }
    /// Height of the flag's top edge above the pole base, m: just below the finial.
    double topHeight() const { return poleHeight - 3.0 * poleRadius; }

    /// Adds the cloth (pinned along its hoist edge, column 0) to w and the pole and its
    /// finial to look (and the pole as a collider to w); returns the cloth index. Throws
    /// std::invalid_argument with a readable message if the flag does not fit.
    int addTo(physics::World& w, SceneLook& look, int maxSide = 256) const {
        // Messages name the scene keys (the flag and flags scenes share them).
        const int r = rows();
        if (r < 2 || r > maxSide)
            throw std::invalid_argument(
                "scene.height: " + name + " would have " + std::to_string(r) +
                " rows (height / spacing), outside 2.." + std::to_string(maxSide) +
                "; change the height or the columns");
        if (pins > r)
            throw std::invalid_argument("scene.pins: " + std::to_string(pins) +
                                        " pins do not fit on the " + std::to_string(r) +
                                        " rows of " + name);
        const double drop = (r - 1) * spacing();
        if (drop > topHeight())
            throw std::invalid_argument("scene.height: " + name + " (" + metres(drop) +
                                        ") is taller than its pole allows (" + metres(topHeight()) +
                                        " up to its top edge)");
        physics::ClothBuilder b;
        b.name = name;
        b.width = columns;
        b.height = r;
        b.spacing = spacing();
        b.totalMass = mass;
        b.structural = structural;
        b.bend = bend;
        b.shear = shear;
        const double yaw = yawDegrees * std::numbers::pi / 180.0;
        b.u = physics::Vec3(std::cos(yaw), 0.0, -std::sin(yaw));
        b.v = physics::Vec3(0, -1, 0);
        b.origin = poleBase + physics::Vec3(0, topHeight(), 0) + poleRadius * b.u;
        for (int k = 0; k < pins; ++k)
            b.pins.emplace_back(
                0, pins == 1 ? 0 : static_cast<int>(std::lround(k * (r - 1.0) / (pins - 1))));
        const int cloth = b.addTo(w);
        // The pole is solid: a flag that drops in a lull hangs beside it, never through it.
        w.addCollider(std::make_unique<physics::CylinderCollider>(
            poleBase, poleBase + physics::Vec3(0, poleHeight, 0), poleRadius,
            0.0)); // frictionless: a hanging flag slides off the pole when the wind returns

        Prop pole;
        pole.kind = Prop::Kind::Cylinder;
        pole.a = poleBase;
        pole.b = poleBase + physics::Vec3(0, poleHeight, 0);
        pole.radius = poleRadius;
        pole.color = poleColor;
        look.props.push_back(pole);
        Prop finial;
        finial.kind = Prop::Kind::Sphere;
        finial.a = pole.b + physics::Vec3(0, poleRadius, 0);
        finial.radius = 1.8 * poleRadius;
        finial.color = finialColor;
        look.props.push_back(finial);
        return cloth;
    }
};

/// A grass floor at y = 0: a Plane prop and a floor collider, so that a flag that drops
/// far never sinks through the ground.
inline void addGround(physics::World& w, SceneLook& look, const QString& color,
                      double halfSize = 30.0) {
    auto floor = std::make_unique<physics::FloorCollider>();
    floor->y = 0.0;
    floor->friction = 0.5;
    w.addCollider(std::move(floor));
    Prop ground;
    ground.kind = Prop::Kind::Plane;
    ground.a = physics::Vec3::Zero();
    ground.b = physics::Vec3(halfSize, 0, halfSize);
    ground.color = color;
    look.props.push_back(ground);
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
                  {{QStringLiteral("velocity"), vec3ToVariant(physics::Vec3(7.0, 0.0, 0.0))},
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
