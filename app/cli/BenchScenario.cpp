#include "BenchScenario.h"

#include "physics/ClothBuilder.h"
#include "physics/StandardForces.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace telar::bench {

using namespace telar::physics;

namespace {
/// Implicit Euler is stable at any step; 1/60 s keeps its damping and its CG cost modest.
constexpr double kImplicitTimeStep = 1.0 / 60.0;
/// XPBD: a 60 Hz frame, cut into SolverSettings::substeps substeps.
constexpr double kXpbdTimeStep = 1.0 / 60.0;

ClothBuilder clothFor(const BenchConfig& c) {
    ClothBuilder b;
    b.name = c.scenario;
    b.width = b.height = c.grid;
    b.spacing = 1.0 / (c.grid - 1);
    b.totalMass = 1.0;
    const double m = 1.0 / (static_cast<double>(c.grid) * c.grid);
    // Damping as a fraction of each spring's critical damping 2√(k m): resolution
    // independent, so every grid settles alike.
    auto params = [m](double k, double zeta) {
        return SpringParams{k, zeta * 2.0 * std::sqrt(k * m)};
    };
    b.structural = params(c.stiffness, 0.1);
    b.shear = params(0.5 * c.stiffness, 0.1);
    b.bend = params(0.05 * c.stiffness, 0.05);
    return b;
}
/// A 10 m × 10 m floor at height y, μ = 0.5 (drop and fold).
void addFloor(World& w, double y) {
    auto floor = std::make_unique<FloorCollider>();
    floor->y = y;
    floor->xMin = floor->zMin = -5.0;
    floor->xMax = floor->zMax = 5.0;
    floor->friction = 0.5;
    w.addCollider(std::move(floor));
}
/// Both scenarios are mirror-symmetric about x = 0 (drop also about z = 0), but the
/// builder's origin + i·spacing rounds differently on the two halves (by ~1e-16 m).
/// Copying one half onto the other makes the start exactly symmetric, so the asymmetry
/// measured at the end is the solver's own and not amplified round-off of the set-up.
void makeMirrorExact(World& w, bool alsoZ) {
    const Cloth& c = w.cloths().front();
    auto& x = w.state().x;
    for (int j = 0; j < c.height; ++j)
        for (int i = 0; i < c.width / 2; ++i) {
            const Vec3& a = x[c.global(i, j)];
            x[c.global(c.width - 1 - i, j)] = Vec3(-a.x(), a.y(), a.z());
        }
    if (c.width % 2 == 1)
        for (int j = 0; j < c.height; ++j)
            x[c.global(c.width / 2, j)].x() = 0.0;
    if (!alsoZ)
        return;
    for (int j = 0; j < c.height / 2; ++j)
        for (int i = 0; i < c.width; ++i) {
            const Vec3& a = x[c.global(i, j)];
            x[c.global(i, c.height - 1 - j)] = Vec3(a.x(), a.y(), -a.z());
        }
    if (c.height % 2 == 1)
        for (int i = 0; i < c.width; ++i)
            x[c.global(i, c.height / 2)].z() = 0.0;
}
} // namespace

double defaultTimeStep(const BenchConfig& c) {
    if (c.integrator == "implicit")
        return kImplicitTimeStep;
    if (c.integrator == "xpbd")
        return kXpbdTimeStep;
    const double m = 1.0 / (static_cast<double>(c.grid) * c.grid);
    // Every particle has up to 4 structural, 4 shear and 4 bend springs: the effective
    // stiffness along one axis is about 2k + 2·0.5k·(1/2)·2 + 2·0.05k ≈ 3.1k.
    const double omega = 2.0 * std::sqrt(3.1 * c.stiffness / m);
    const double limit = 2.0 / omega; // explicit Euler-like limit
    double factor = 0.5;
    if (c.integrator == "rk4")
        factor = 1.2; // RK4's real-axis stability limit is 2.78/ω
    else if (c.integrator == "euler")
        factor = 0.05;
    return factor * limit;
}

bool isScenario(const std::string& name) {
    return name == "hang" || name == "drop" || name == "swing" || name == "fold";
}

std::unique_ptr<World> buildScenario(const BenchConfig& c) {
    if (!isScenario(c.scenario))
        throw std::invalid_argument("--scenario: unknown '" + c.scenario +
                                    "' (hang, drop, swing, fold)");
    auto w = std::make_unique<World>();
    ClothBuilder b = clothFor(c);
    if (c.scenario == "hang") {
        b.origin = Vec3(-0.5, 0.0, 0.0);
        b.u = Vec3(1, 0, 0);
        b.v = Vec3(0, -1, 0);
        b.pins = {{0, 0}, {c.grid - 1, 0}};
    } else if (c.scenario == "swing") {
        b.origin = Vec3(-0.5, 0.0, -0.5);
        b.u = Vec3(1, 0, 0);
        b.v = Vec3(0, 0, 1);
        b.pins = {{0, 0}, {c.grid - 1, 0}};
    } else if (c.scenario == "fold") {
        const double tilt = 30.0 * std::numbers::pi / 180.0;
        b.u = Vec3(1, 0, 0);
        b.v = Vec3(0, -std::sin(tilt), std::cos(tilt));
        b.origin = Vec3(-0.5, 1.0, 0.0) - 0.5 * b.v;
        addFloor(*w, 0.0);
    } else {
        b.origin = Vec3(-0.5, 1.0, -0.5);
        b.u = Vec3(1, 0, 0);
        b.v = Vec3(0, 0, 1);
        auto sphere = std::make_unique<SphereCollider>(Vec3::Zero(), 0.3);
        w->addCollider(std::move(sphere));
        addFloor(*w, -0.5);
    }
    b.addTo(*w);
    makeMirrorExact(*w, c.scenario == "drop");
    w->setClothContact({c.selfCollision, false, ClothContactSettings{}.friction});
    w->addForce(std::make_unique<GravityForce>(Vec3(0, -9.81, 0)));
    auto integ = makeIntegrator(c.integrator, c.solver);
    if (!integ)
        throw std::invalid_argument("--integrator: unknown '" + c.integrator + "'");
    w->setIntegrator(std::move(integ));
    w->setStrainLimit(c.strainLimit);
    w->finalize();
    return w;
}

double mirrorAsymmetry(const World& w) {
    const Cloth& c = w.cloths().front();
    const auto& x = w.state().x;
    double worst = 0;
    for (int j = 0; j < c.height; ++j)
        for (int i = 0; i < c.width / 2; ++i) {
            const Vec3& a = x[c.global(i, j)];
            const Vec3& b = x[c.global(c.width - 1 - i, j)];
            worst = std::max(
                {worst, std::abs(a.x() + b.x()), std::abs(a.y() - b.y()), std::abs(a.z() - b.z())});
        }
    return worst;
}

} // namespace telar::bench
