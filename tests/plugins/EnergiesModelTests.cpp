// The study's energy model (issue 14, point 3; plugins/forces/energies): its curvature,
// its forces as the exact negative gradient of its energy, its energies per area the same at
// every spacing, and the host's handling of a cloth of that model.
#include "SceneHarness.h"
#include "StudyEnergies.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace telar;

namespace {

constexpr double kPi = std::numbers::pi;

/// A flat nu × nv grid of one fabric in the x–z plane, with its ForceInput.
struct Grid {
    int nu, nv;
    double hu, hv;
    std::vector<Vec3> x, v, rest;
    std::vector<unsigned char> cells;
    ClothRange range;
    ClothMaterial material;
    ForceInput in;

    Grid(int nu_, int nv_, double hu_, double hv_, const FabricDesc& f)
        : nu(nu_), nv(nv_), hu(hu_), hv(hv_) {
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                rest.emplace_back(i * hu, j * hv, 0.0);
                x.emplace_back(i * hu, 0.0, j * hv);
                v.emplace_back(0.0, 0.0, 0.0);
            }
        range = {0, nu, nv};
        material.spacingU = hu;
        material.spacingV = hv;
        material.hasFabric = true;
        material.fabric = f;
        material.model = "energies";
        sync();
    }
    void sync() {
        in.x = x.data();
        in.v = v.data();
        in.count = static_cast<int>(x.size());
        in.cloths = &range;
        in.clothCount = 1;
        material.rest = rest.data();
        material.cells = cells.empty() ? nullptr : cells.data();
        in.materials = &material;
    }
    int g(int i, int j) const { return j * nu + i; }
    double area() const { return (nu - 1) * hu * (nv - 1) * hv; }
};

FabricDesc testFabric() {
    FabricDesc f;
    f.arealDensity = 0.2;
    f.tensileWarp = 8000.0; // ε* = 6.1 %
    f.tensileWeft = 5000.0; // ε* = 9.8 %
    f.shearRigidity = 30.0;
    f.bendingWarp = 8e-6;
    f.bendingWeft = 4e-6;
    f.dampingTime = 0.002;
    return f;
}

/// Largest |f + ∂U/∂x| over all coordinates, against the largest |f|, by central differences.
double gradientError(Grid& g, energies::Terms terms, double* scale) {
    std::vector<Vec3> f(g.x.size(), Vec3::Zero());
    g.sync();
    energies::addForces(g.in, f.data(), terms, /*damping=*/false);
    double worst = 0.0, big = 0.0;
    const double eps = 1e-7;
    for (std::size_t p = 0; p < g.x.size(); ++p)
        for (int d = 0; d < 3; ++d) {
            const double keep = g.x[p][d];
            g.x[p][d] = keep + eps;
            const double up = energies::energy(g.in, terms);
            g.x[p][d] = keep - eps;
            const double down = energies::energy(g.in, terms);
            g.x[p][d] = keep;
            const double dUdx = (up - down) / (2 * eps);
            worst = std::max(worst, std::abs(f[p][d] + dUdx));
            big = std::max(big, std::abs(f[p][d]));
        }
    *scale = big;
    return worst;
}

} // namespace

TEST(StudyEnergies, CurvatureIsTheCircleThroughThreeParticlesAndC1AtAQuarterTurn) {
    const double w = 0.01;
    for (double radius : {0.02, 0.05, 0.3}) { // neighbours w apart on a circle of that radius
        const double alpha = 2.0 * std::asin(0.5 * w / radius); // the arc each chord spans
        const double theta = kPi - alpha;                       // the angle at the middle
        EXPECT_NEAR(energies::curvature(theta, w), 1.0 / radius, 1e-9 / radius);
    }
    EXPECT_NEAR(energies::curvature(kPi, w), 0.0, 1e-12) << "straight";
    // The corrected first branch meets the second with the same value and slope at π/4.
    const double q = kPi / 4, d = 1e-7;
    EXPECT_NEAR(energies::curvature(q - d, w), energies::curvature(q + d, w), 1e-3);
    EXPECT_NEAR(energies::curvatureSlope(q - d, w), energies::curvatureSlope(q + d, w),
                1e-3 * std::abs(energies::curvatureSlope(q, w)));
    EXPECT_LT(energies::curvatureSlope(q - d, w), 0.0) << "sharper folds curve more";
    EXPECT_GT(energies::curvature(0.05, w), energies::curvature(0.5, w));
    EXPECT_GT(energies::curvature(1e-4, w), 100.0 / w) << "a closed fold costs without bound";
}

TEST(StudyEnergies, ForcesAreTheNegativeGradientOfTheEnergy) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    for (int shape = 0; shape < 3; ++shape) {
        SCOPED_TRACE(shape);
        Grid g(5, 4, 0.01, 0.013, testFabric());
        if (shape == 2) { // cut one corner cell off: an outline
            g.cells.assign(static_cast<std::size_t>((g.nu - 1) * (g.nv - 1)), 1);
            g.cells[0] = 0;
        }
        for (int j = 0; j < g.nv; ++j)
            for (int i = 0; i < g.nu; ++i) {
                Vec3& p = g.x[static_cast<std::size_t>(g.g(i, j))];
                // Stretched and compressed pairs (±4 % of a cell), and bent out of plane.
                p += 0.0004 * Vec3(jitter(rng), 0.0, jitter(rng));
                p.y() = 0.002 * std::sin(1.3 * i + 0.7 * j) + 0.0005 * jitter(rng);
            }
        if (shape == 1) { // fold the last column sharply back (Θ < π/4 on its rows)
            for (int j = 0; j < g.nv; ++j) {
                const Vec3 mid = g.x[static_cast<std::size_t>(g.g(g.nu - 2, j))];
                g.x[static_cast<std::size_t>(g.g(g.nu - 1, j))] =
                    mid + 0.01 * Vec3(-std::cos(0.4), std::sin(0.4), 0.0);
            }
        }
        for (const energies::Terms t :
             {energies::Terms{true, false, false}, energies::Terms{false, true, false},
              energies::Terms{false, false, true}, energies::Terms{}}) {
            double scale = 0.0;
            const double err = gradientError(g, t, &scale);
            EXPECT_GT(scale, 0.0);
            EXPECT_LT(err, 1e-5 * scale + 1e-12) << t.stretch << t.bend << t.trellis;
        }
    }
}

TEST(StudyEnergies, BendingEnergyPerAreaOfARolledSheetIsHalfBKSquaredAtEverySpacing) {
    const FabricDesc f = testFabric();
    const double radius = 0.05, length = 0.06, width = 0.04;
    for (double h : {0.01, 0.005, 0.0025}) {
        for (bool alongWarp : {true, false}) {
            SCOPED_TRACE(h);
            SCOPED_TRACE(alongWarp);
            const int nu = alongWarp ? int(std::lround(length / h)) + 1 : int(width / h) + 1;
            const int nv = alongWarp ? int(width / h) + 1 : int(std::lround(length / h)) + 1;
            Grid g(nu, nv, h, h, f);
            // Roll the sheet round an axis along the other direction: curvature 1/radius.
            for (int j = 0; j < nv; ++j)
                for (int i = 0; i < nu; ++i) {
                    const double s = (alongWarp ? i : j) * h, t = (alongWarp ? j : i) * h;
                    const double a = s / radius;
                    const Vec3 p = alongWarp
                                       ? Vec3(radius * std::sin(a), radius * (1 - std::cos(a)), t)
                                       : Vec3(t, radius * (1 - std::cos(a)), radius * std::sin(a));
                    g.x[static_cast<std::size_t>(g.g(i, j))] = p;
                }
            g.sync();
            const double b = alongWarp ? f.bendingWarp : f.bendingWeft;
            // The triplets cover the strip between the first and last interior particles.
            const double bentArea =
                (alongWarp ? (nu - 2) * h * (nv - 1) * h : (nv - 2) * h * (nu - 1) * h);
            const double expected = 0.5 * b / (radius * radius) * bentArea;
            EXPECT_NEAR(energies::energy(g.in, {false, true, false}), expected, 0.01 * expected);
        }
    }
}

TEST(StudyEnergies, StretchAndShearEnergiesPerAreaDoNotDependOnTheCells) {
    const FabricDesc f = testFabric();
    const double strain = 0.03, gamma = 0.05;
    for (auto [hu, hv] : {std::pair{0.01, 0.01}, std::pair{0.005, 0.008}, std::pair{0.02, 0.004}}) {
        SCOPED_TRACE(hu);
        Grid g(7, 6, hu, hv, f);
        // Uniform stretch along u: ψ = E ε⁵ / (5 ε*³), ε* = 490.3 N/m / E.
        for (int j = 0; j < g.nv; ++j)
            for (int i = 0; i < g.nu; ++i)
                g.x[static_cast<std::size_t>(g.g(i, j))] = Vec3((1 + strain) * i * hu, 0, j * hv);
        g.sync();
        const double es = energies::kKesMaxLoad / f.tensileWarp;
        const double psi = f.tensileWarp * std::pow(strain, 5) / (5 * std::pow(es, 3));
        EXPECT_NEAR(energies::energy(g.in, {true, false, false}), psi * g.area(),
                    1e-9 * psi * g.area());
        // Its tension at ε* is the KES-F test's end load.
        // Uniform compression along v repels with the same energy to leading order.
        for (int j = 0; j < g.nv; ++j)
            for (int i = 0; i < g.nu; ++i)
                g.x[static_cast<std::size_t>(g.g(i, j))] = Vec3(i * hu, 0, (1 - 0.01) * j * hv);
        const double esV = energies::kKesMaxLoad / f.tensileWeft;
        const double psiV = f.tensileWeft * std::pow(0.01, 5) / (5 * std::pow(esV, 3));
        EXPECT_NEAR(energies::energy(g.in, {true, false, false}), psiV * g.area(),
                    0.02 * psiV * g.area());
        // Uniform shear by γ (the grid's right angles closed by γ): ½ G γ² per area.
        for (int j = 0; j < g.nv; ++j)
            for (int i = 0; i < g.nu; ++i)
                g.x[static_cast<std::size_t>(g.g(i, j))] =
                    Vec3(i * hu + std::sin(gamma) * j * hv, 0, std::cos(gamma) * j * hv);
        const double shear = 0.5 * f.shearRigidity * gamma * gamma * g.area();
        EXPECT_NEAR(energies::energy(g.in, {false, false, true}), shear, 1e-6 * shear);
        EXPECT_NEAR(energies::energy(g.in, {false, true, false}), 0.0, 1e-15) << "flat";
    }
}

TEST(StudyEnergies, TensionAtTheKesEndStrainIsTheKesEndLoad) {
    FabricDesc f = testFabric();
    Grid g(2, 2, 0.01, 0.01, f); // one cell: two u-pairs each standing for half of it
    const double es = energies::kKesMaxLoad / f.tensileWarp;
    g.x[1] = Vec3((1 + es) * 0.01, 0, 0);
    g.x[3] = Vec3((1 + es) * 0.01, 0, 0.01);
    g.sync();
    std::vector<Vec3> force(4, Vec3::Zero());
    energies::addForces(g.in, force.data(), {true, false, false}, false);
    // The pull on the right edge per unit width: 490.3 N/m.
    EXPECT_NEAR(-(force[1].x() + force[3].x()) / 0.01, energies::kKesMaxLoad, 1e-6);
}

TEST(StudyEnergies, ACantileveredStripSagsAsBeamTheorySays) {
    // A clamped strip under its weight, small deflection: δ = q L⁴ / (8 B).
    FabricDesc f = testFabric();
    f.bendingWarp = 5e-3; // stiff, so that the tip dips ~5 % of the length (linear theory)
    const double h = 0.01, length = 0.1;
    const int nu = int(std::lround(length / h)) + 2, nv = 3;
    Grid g(nu, nv, h, h, f);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i)
            g.x[static_cast<std::size_t>(g.g(i, j))] = Vec3((i - 0.5) * h, 0, j * h);
    g.sync();
    // Settle by damped symplectic Euler with the columns 0 and 1 held (clamped at x = 0).
    const double m = f.arealDensity * h * h, grav = 9.81;
    std::vector<Vec3> force;
    const double dt = 2e-5; // ω_max ≈ 2.6e4 /s for the quarter-mass corners
    for (int step = 0; step < 25000; ++step) {
        force.assign(g.x.size(), Vec3::Zero());
        energies::addForces(g.in, force.data(), {}, true);
        for (int j = 0; j < nv; ++j)
            for (int i = 2; i < nu; ++i) {
                const auto p = static_cast<std::size_t>(g.g(i, j));
                // Edge and corner particles carry a share of the cells around them.
                const double share =
                    (i == nu - 1 ? 0.5 : 1.0) * (j == 0 || j == nv - 1 ? 0.5 : 1.0);
                const Vec3 a = force[p] / (share * m) - Vec3(0, grav, 0) - 120.0 * g.v[p]; // ≈ 2 ω₁
                g.v[p] += dt * a;
                g.x[p] += dt * g.v[p];
            }
    }
    double tip = 0.0;
    for (int j = 0; j < nv; ++j)
        tip += g.x[static_cast<std::size_t>(g.g(nu - 1, j))].y() / nv;
    const double beamLength = (nu - 1.5) * h;
    const double q = f.arealDensity * grav;
    const double expected = q * std::pow(beamLength, 4) / (8 * f.bendingWarp);
    EXPECT_NEAR(-tip, expected, 0.03 * expected);
}

namespace {
SimulationSettings explicitSettings(const QString& integrator, double dt) {
    SimulationSettings s;
    s.integrator = integrator;
    s.dt = dt;
    return s;
}
ParamValues energiesDrop(const QString& fabric) {
    ParamValues v;
    v.insert(QStringLiteral("fabric"), fabric);
    v.insert(QStringLiteral("fabricModel"), QStringLiteral("energies"));
    return v;
}
} // namespace

TEST(StudyEnergiesScenes, ADropOfTheStudysEnergiesHasNoSpringsOfItsOwnAndFallsInOnePiece) {
    test::SceneRun r(QStringLiteral("drop"), energiesDrop(QStringLiteral("cotton-plain")),
                     explicitSettings(QStringLiteral("rk4"), 2e-4));
    const physics::Cloth& c = r.cloth();
    EXPECT_EQ(c.model, "energies");
    EXPECT_EQ(r.world().bending().size(), 0u) << "no bending elements";
    for (std::size_t k = 0; k < r.world().springs().size(); ++k)
        ASSERT_EQ(r.world().springs().stiffness(k), 0.0) << "springs only measure strain";
    int models = 0;
    for (const auto& f : r.world().forces())
        models += f->kind() == "energies" ? 1 : 0;
    EXPECT_EQ(models, 1);
    const double y0 = r.columnMean(0, c.width / 2).y();
    ASSERT_TRUE(r.advanceTo(0.6)) << r.issue()->message();
    EXPECT_LT(r.columnMean(0, c.width / 2).y(), y0 - 0.2) << "it falls";
    // Its structural neighbours stay within 10 % of their rest distance: the model holds it.
    EXPECT_LT(r.world().maxStrain(), 0.10);
    EXPECT_GT(r.world().maxStrain(), 1e-4);
}

TEST(StudyEnergiesScenes, TheModelIsRefusedWithAnImplicitSolverAndWithoutAFabric) {
    try {
        test::SceneRun r(QStringLiteral("drop"), energiesDrop(QStringLiteral("silk")),
                         explicitSettings(QStringLiteral("xpbd"), 1.0 / 60));
        ADD_FAILURE() << "xpbd took the energy model";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("explicit integrators"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("simulation.integrator"), std::string::npos);
    }
    try {
        test::SceneRun r(QStringLiteral("drop"), energiesDrop(QStringLiteral("springs")),
                         explicitSettings(QStringLiteral("rk4"), 2e-4));
        ADD_FAILURE() << "the energy model without a fabric";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("fabricModel"), std::string::npos) << e.what();
    }
    // The model is not a force a scene's list may name.
    for (const PluginInfo& i : test::plugins().forces())
        EXPECT_NE(i.id, QStringLiteral("energies"));
    ASSERT_EQ(test::plugins().clothModels().size(), 1);
    EXPECT_EQ(test::plugins().clothModels()[0].id, QStringLiteral("energies"));
}
