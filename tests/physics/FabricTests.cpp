// Fabrics in physical units (issue 14): the discretisation into springs and isometric
// bending elements means the same membrane and the same bending at every spacing and cell
// shape; the bending forces are the energy's exact gradient; a clamped strip sags as beam
// theory says under every kind of integrator.
#include "physics/BendingSet.h"
#include "physics/Cantilever.h"
#include "physics/ClothBuilder.h"
#include "physics/Drape.h"
#include "physics/Fabric.h"
#include "physics/Force.h"
#include "physics/Parallel.h"
#include "physics/StandardForces.h"
#include "physics/World.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace telar::physics {
namespace {

Fabric testFabric() {
    Fabric f;
    f.arealDensity = 0.2;
    f.tensileWarp = 3000.0;
    f.tensileWeft = 1500.0;
    f.shearRigidity = 30.0;
    f.bendingWarp = 2e-5;
    f.bendingWeft = 7e-5;
    f.dampingTime = 0.0;
    return f;
}

/// A flat fabric cloth of nu × nv particles, hu × hv cells, in the z = 0 plane (u = x, v = y).
std::unique_ptr<World> flatCloth(int nu, int nv, double hu, double hv, const Fabric& f) {
    auto w = std::make_unique<World>();
    ClothBuilder b;
    b.width = nu;
    b.height = nv;
    b.spacing = hu;
    b.spacingV = hv;
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, 1, 0);
    b.fabric = f;
    b.addTo(*w);
    w->finalize();
    return w;
}

/// The rest positions rolled onto a cylinder of radius r whose axis is along y (curvature
/// along u) or along x (curvature along v): an isometry of the flat sheet.
std::vector<Vec3> rolled(const World& w, double r, bool alongU) {
    std::vector<Vec3> x = w.state().x;
    for (Vec3& p : x) {
        const double s = alongU ? p.x() : p.y();
        const double a = r * std::sin(s / r), z = r * (1.0 - std::cos(s / r));
        (alongU ? p.x() : p.y()) = a;
        p.z() = z;
    }
    return x;
}

TEST(Fabric, BendingEnergyOfARolledSheetIsHalfBKappaSquaredPerAreaAtAnySpacing) {
    // The stencils centred on the particles between the two end columns (or rows) see the
    // curvature; the half cells at the ends carry none, so the energy is ½ B κ² over the
    // area between the first and last centres, (n − 2) cells long.
    const Fabric f = testFabric();
    const double r = 0.08;
    struct Grid {
        int nu, nv;
        double hu, hv;
    };
    for (const Grid g :
         {Grid{21, 21, 0.01, 0.01}, Grid{41, 41, 0.005, 0.005}, Grid{81, 81, 0.0025, 0.0025},
          Grid{41, 21, 0.005, 0.01}, Grid{21, 61, 0.01, 0.0033}}) {
        auto w = flatCloth(g.nu, g.nv, g.hu, g.hv, f);
        const BendingSet& b = w->bending();
        const double eU = b.potentialEnergy(rolled(*w, r, true));
        const double eV = b.potentialEnergy(rolled(*w, r, false));
        const double areaU = (g.nu - 2) * g.hu * (g.nv - 1) * g.hv;
        const double areaV = (g.nu - 1) * g.hu * (g.nv - 2) * g.hv;
        const double k2 = 1.0 / (r * r);
        SCOPED_TRACE(std::to_string(g.nu) + "x" + std::to_string(g.nv));
        EXPECT_NEAR(eU / (0.5 * f.bendingWarp * k2 * areaU), 1.0, 0.01);
        EXPECT_NEAR(eV / (0.5 * f.bendingWeft * k2 * areaV), 1.0, 0.01);
    }
}

TEST(Fabric, TwistingTheSheetCostsThePlatesTwistingEnergy) {
    // z = k x y twists every cell alike: the plate (Poisson ratio 0) stores D_t κ_uv² per unit
    // area with D_t = √(B_warp B_weft); the row and column stencils stay straight.
    const Fabric f = testFabric();
    auto w = flatCloth(21, 31, 0.01, 0.006, f);
    std::vector<Vec3> x = w->state().x;
    const double k = 3.0; // 1/m
    for (Vec3& p : x)
        p.z() = k * p.x() * p.y();
    const double area = 20 * 0.01 * 30 * 0.006;
    const double expected = std::sqrt(f.bendingWarp * f.bendingWeft) * k * k * area;
    EXPECT_NEAR(w->bending().potentialEnergy(x) / expected, 1.0, 1e-3);
}

TEST(Fabric, AffineMotionsOfTheFlatSheetBendNothing) {
    auto w = flatCloth(9, 7, 0.02, 0.03, testFabric());
    std::vector<Vec3> x = w->state().x;
    Mat3 a;
    a << 1.1, 0.2, 0.0, -0.3, 0.9, 0.0, 0.4, 0.5, 1.2; // stretch, shear, tilt out of plane
    for (Vec3& p : x)
        p = a * p + Vec3(0.3, -1.0, 2.0);
    const double e = w->bending().potentialEnergy(x);
    EXPECT_LT(e, 1e-20);
    EXPECT_GT(w->bending().size(), 0u);
}

TEST(Fabric, BendingForcesAreTheNegativeGradientOfTheEnergy) {
    auto w = flatCloth(6, 5, 0.02, 0.025, testFabric());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.01, 0.01);
    std::vector<Vec3> x = w->state().x;
    for (Vec3& p : x)
        p += Vec3(jitter(rng), jitter(rng), 2.0 * jitter(rng));
    std::vector<Vec3> f(x.size(), Vec3::Zero());
    w->bending().accumulate(x, f);
    const double h = 1e-6;
    double worst = 0.0, scale = 0.0;
    for (std::size_t p = 0; p < x.size(); ++p)
        for (int d = 0; d < 3; ++d) {
            std::vector<Vec3> xp = x, xm = x;
            xp[p][d] += h;
            xm[p][d] -= h;
            const double g =
                (w->bending().potentialEnergy(xp) - w->bending().potentialEnergy(xm)) / (2 * h);
            worst = std::max(worst, std::abs(f[p][d] + g));
            scale = std::max(scale, std::abs(g));
        }
    EXPECT_GT(scale, 1e-6);
    EXPECT_LT(worst, 1e-6 * scale);
}

TEST(Fabric, BendingJacobianIsTheDerivativeOfTheForces) {
    auto w = flatCloth(5, 4, 0.02, 0.02, testFabric());
    std::vector<Vec3> x = w->state().x;
    x[6].z() += 0.004;
    x[13].z() -= 0.003;
    JacobianBlocks j;
    w->bending().addJacobians(j);
    const std::size_t n = x.size();
    std::vector<Mat3> dense(n * n, Mat3::Zero());
    for (const Block3& b : j.dfdx)
        dense[b.i * n + b.j] += b.m;
    const double h = 1e-5;
    double worst = 0.0;
    for (std::size_t q = 0; q < n; ++q)
        for (int d = 0; d < 3; ++d) {
            std::vector<Vec3> xp = x, xm = x, fp(n, Vec3::Zero()), fm(n, Vec3::Zero());
            xp[q][d] += h;
            xm[q][d] -= h;
            w->bending().accumulate(xp, fp);
            w->bending().accumulate(xm, fm);
            for (std::size_t p = 0; p < n; ++p)
                for (int e = 0; e < 3; ++e)
                    worst = std::max(
                        worst, std::abs((fp[p][e] - fm[p][e]) / (2 * h) - dense[p * n + q](e, d)));
        }
    EXPECT_LT(worst, 1e-6);
}

/// Spring energy of the fabric cloth for positions x.
double springEnergy(const World& w, const std::vector<Vec3>& x) {
    return w.springs().potentialEnergy(x);
}

TEST(Fabric, SpringsMakeTheFabricsMembraneAtAnySpacingAndCellShape) {
    // A uniform stretch ε along u stores ½ E_u ε² per unit area (the structural springs of
    // the two edge rows reach half a cell beyond the cloth: area W × (H + hv)); a shear γ
    // stores ½ G γ² per unit area.
    const Fabric f = testFabric();
    const double eps = 1e-4, gamma = 1e-4;
    struct Grid {
        int nu, nv;
        double hu, hv;
    };
    for (const Grid g : {Grid{11, 11, 0.02, 0.02}, Grid{41, 41, 0.005, 0.005},
                         Grid{21, 11, 0.01, 0.02}, Grid{11, 31, 0.02, 0.006}}) {
        SCOPED_TRACE(std::to_string(g.nu) + "x" + std::to_string(g.nv));
        auto w = flatCloth(g.nu, g.nv, g.hu, g.hv, f);
        const double W = (g.nu - 1) * g.hu, H = (g.nv - 1) * g.hv;
        std::vector<Vec3> x = w->state().x;
        for (Vec3& p : x)
            p.x() *= 1.0 + eps;
        // Along u: the u springs of all nv rows and the diagonals of the cells.
        const double expectU = 0.5 * (f.tensileWarp - 0.0) * eps * eps;
        const double gotU = springEnergy(*w, x);
        const FabricSprings k = fabricSprings(f, g.hu, g.hv);
        const double structU = 0.5 * k.structuralU * std::pow(eps * g.hu, 2) * (g.nu - 1) * g.nv;
        EXPECT_NEAR((gotU - structU) / (W * H) + structU / (W * (H + g.hv)), expectU,
                    2e-3 * expectU);
        std::vector<Vec3> y = w->state().x;
        for (Vec3& p : y)
            p.y() *= 1.0 + eps;
        const double structV = 0.5 * k.structuralV * std::pow(eps * g.hv, 2) * (g.nv - 1) * g.nu;
        const double gotV = springEnergy(*w, y);
        EXPECT_NEAR((gotV - structV) / (W * H) + structV / ((W + g.hu) * H),
                    0.5 * f.tensileWeft * eps * eps, 2e-3 * 0.5 * f.tensileWeft * eps * eps);
        std::vector<Vec3> s = w->state().x;
        for (Vec3& p : s)
            p.x() += gamma * p.y();
        EXPECT_NEAR(springEnergy(*w, s) / (W * H), 0.5 * f.shearRigidity * gamma * gamma,
                    2e-3 * 0.5 * f.shearRigidity * gamma * gamma);
    }
}

TEST(Fabric, MassIsTheArealDensityTimesTheRestArea) {
    auto w = flatCloth(11, 21, 0.01, 0.02, testFabric());
    double m = 0.0;
    for (const double im : w->state().invMass)
        m += 1.0 / im;
    EXPECT_NEAR(m, 0.2 * 0.1 * 0.4, 1e-12);
    ASSERT_TRUE(w->cloths()[0].fabric.has_value());
    EXPECT_EQ(w->springs().size(), 10u * 21 + 11u * 20 + 2u * 10 * 20); // no bend springs
}

TEST(Fabric, ABadFabricIsRefusedNamingTheField) {
    World w;
    ClothBuilder b;
    b.fabric = testFabric();
    b.fabric->bendingWeft = -1.0;
    try {
        b.addTo(w);
        FAIL() << "accepted a negative bending rigidity";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("bending rigidity"), std::string::npos) << e.what();
    }
}

/// A strip 20 mm wide whose first two columns (x = −hu and 0) are pinned and whose free part
/// is 0.1 m long, under gravity, settled; returns the tip's deflection. The pinned pair holds
/// the slope at 0 between them, so the beam is clamped at x = −hu/2: L = 0.1 m + hu/2.
double clampedStripDeflection(const std::string& solver, double hu, double dt, double seconds) {
    Fabric f = testFabric();
    f.tensileWarp = f.tensileWeft = 2e4; // nearly inextensible
    f.bendingWarp = 4e-3;                // stiff as card, so that the sag stays small against L
    f.dampingTime = 0.0;
    const double L = 0.1;
    World w;
    ClothBuilder b;
    b.width = static_cast<int>(std::lround(L / hu)) + 2;
    b.height = 3;
    b.spacing = hu;
    b.spacingV = 0.01;
    b.origin = Vec3(-hu, 0, 0);
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, 0, 1);
    b.fabric = f;
    for (int j = 0; j < b.height; ++j) {
        b.pins.emplace_back(0, j);
        b.pins.emplace_back(1, j);
    }
    b.addTo(w);
    w.addForce(std::make_unique<GravityForce>(Vec3(0, -9.81, 0)));
    w.addForce(std::make_unique<DragForce>(30.0, true)); // settles in well under a second
    SolverSettings s;
    s.substeps = 3;
    w.setIntegrator(makeIntegrator(solver, s));
    w.finalize();
    const int steps = static_cast<int>(std::lround(seconds / dt));
    for (int k = 0; k < steps; ++k)
        if (w.step(dt))
            return NAN;
    double tip = 0.0;
    for (int j = 0; j < b.height; ++j)
        tip += w.state().x[w.cloths()[0].global(b.width - 1, j)].y();
    return -tip / b.height;
}

TEST(Fabric, AClampedStripSagsAsBeamTheorySaysUnderEveryKindOfSolver) {
    // Euler–Bernoulli: a cantilever under a uniform load q per area sags δ = q L⁴ / (8 B) at
    // its tip; 0.2 kg/m² × 9.81 m/s², B = 4e-3 N·m, L = 0.1 m + hu/2: 7.45 mm at hu = 10 mm,
    // 6.78 mm at 5 mm (δ/L ≈ 7 %, where the linear theory is good to well under 1 %).
    auto expected = [](double hu) {
        return 0.2 * 9.81 * std::pow(0.1 + 0.5 * hu, 4) / (8.0 * 4e-3);
    };
    for (const double hu : {0.01, 0.005}) {
        SCOPED_TRACE(hu);
        // XPBD takes bending implicitly in each substep: right at 3 substeps.
        EXPECT_NEAR(clampedStripDeflection("xpbd", hu, 1.0 / 60, 3.0), expected(hu),
                    0.02 * expected(hu));
        EXPECT_NEAR(clampedStripDeflection("implicit", hu, 1.0 / 200, 3.0), expected(hu),
                    0.02 * expected(hu));
    }
    EXPECT_NEAR(clampedStripDeflection("symplectic", 0.01, 2e-5, 1.5), expected(0.01),
                0.02 * expected(0.01));
}

TEST(Fabric, ThreadCountDoesNotChangeAFabricClothUnderXpbd) {
    TELAR_SKIP_WITHOUT_THREADS();
    auto run = [](int threads) {
        setThreadCount(threads);
        auto w = flatCloth(96, 96, 0.01, 0.01, testFabric()); // 9216 particles: parallel loops
        w->addForce(std::make_unique<GravityForce>(Vec3(0, 0, -9.81)));
        w->state().invMass[0] = w->state().invMass[95] = 0.0;
        w->setIntegrator(makeIntegrator("xpbd"));
        for (int k = 0; k < 10; ++k)
            EXPECT_FALSE(w->step(1.0 / 60));
        return w->state().x;
    };
    const auto one = run(1), two = run(2);
    setThreadCount(1);
    EXPECT_TRUE(test::bitIdentical(one, two));
    EXPECT_LT(one[96 * 48 + 48].z(), -0.05); // it fell
}

TEST(Fabric, PeircesCantileverMeasuresTheFabricsOwnBendingLength) {
    // Peirce's c = l/2 at 41.5° is itself a fit to the heavy elastica (good to about 1 %):
    // the measured bending length is the fabric's (B / w)^(1/3) within 3 % at 10 mm (where
    // the weft's overhang of 27 mm is under three cells) and 1 % at 5 mm, along the warp and
    // along the weft (B 7.6 and 3.9 µN·m, 161.8 g/m²: c = 16.9 / 13.5 mm).
    Fabric f = testFabric();
    f.arealDensity = 0.1618;
    f.bendingWarp = 7.6e-6;
    f.bendingWeft = 3.9e-6;
    f.tensileWarp = 7005;
    f.tensileWeft = 2001;
    f.shearRigidity = 33;
    f.dampingTime = 0.001;
    for (const double spacing : {0.01, 0.005})
        for (const bool weft : {false, true}) {
            SCOPED_TRACE(std::to_string(spacing) + (weft ? " weft" : " warp"));
            CantileverSetup s;
            s.fabric = f;
            s.spacing = spacing;
            s.alongWeft = weft;
            const CantileverResult r = measureCantilever(s);
            ASSERT_TRUE(r.healthy);
            const double expected = std::cbrt((weft ? 3.9e-6 : 7.6e-6) / (0.1618 * 9.81));
            EXPECT_NEAR(r.expectedLength, expected, 1e-12);
            EXPECT_NEAR(r.bendingLength / expected, 1.0, spacing > 0.007 ? 0.03 : 0.01);
            EXPECT_NEAR(r.tipAngleDegrees, 41.5, 0.5);
            EXPECT_NEAR(r.flexuralRigidity, 0.1618 * 9.81 * std::pow(r.bendingLength, 3), 1e-15);
        }
}

TEST(Fabric, TheCantileverRefusesAFabricThatCannotBend) {
    CantileverSetup s;
    s.fabric = testFabric();
    s.fabric.bendingWarp = 0.0;
    EXPECT_THROW(measureCantilever(s), std::invalid_argument);
    s.fabric = testFabric();
    s.spacing = 0.2;
    EXPECT_THROW(measureCantilever(s), std::invalid_argument);
}

/// A disc of radius r (or, with lobes, the flower r(θ) = r + a cos(kθ)) in the plane y = 0 as
/// a fan of `segments` triangles round the origin.
void fan(double r, double a, int k, int segments, std::vector<Vec3>& x,
         std::vector<std::array<Index, 3>>& tris) {
    x.assign(1, Vec3::Zero());
    for (int s = 0; s < segments; ++s) {
        const double t = 2.0 * std::acos(-1.0) * s / segments, rad = r + a * std::cos(k * t);
        x.emplace_back(rad * std::cos(t), 0.0, rad * std::sin(t));
    }
    tris.clear();
    for (int s = 0; s < segments; ++s)
        tris.push_back({0, static_cast<Index>(1 + s), static_cast<Index>(1 + (s + 1) % segments)});
}

TEST(Drape, TheShadowOfADiscIsItsArea) {
    std::vector<Vec3> x;
    std::vector<std::array<Index, 3>> tris;
    fan(0.15, 0.0, 0, 720, x, tris);
    const double polygon = 0.5 * 720 * 0.15 * 0.15 * std::sin(2.0 * std::acos(-1.0) / 720);
    EXPECT_NEAR(shadowArea(x, tris, 0.0005) / polygon, 1.0, 0.005);
    // Lifted and tilted parts cast the same shadow from above; two layers count once.
    std::vector<Vec3> twice = x;
    for (const Vec3& p : x)
        twice.push_back(p + Vec3(0, 0.05, 0));
    std::vector<std::array<Index, 3>> both = tris;
    for (const auto& t : tris)
        both.push_back({t[0] + 721, t[1] + 721, t[2] + 721});
    EXPECT_NEAR(shadowArea(twice, both, 0.0005), shadowArea(x, tris, 0.0005), 1e-12);
    const std::vector<double> profile = shadowProfile(x, tris, 0.0005);
    ASSERT_EQ(profile.size(), 360u);
    for (const double r : profile)
        EXPECT_NEAR(r, 0.15, 0.001);
    EXPECT_EQ(countNodes(profile, 0.005), 0);
}

TEST(Drape, TheNodesAreTheLobesOfTheShadow) {
    std::vector<Vec3> x;
    std::vector<std::array<Index, 3>> tris;
    for (const int k : {5, 6, 8}) {
        fan(0.12, 0.02, k, 1440, x, tris);
        EXPECT_EQ(countNodes(shadowProfile(x, tris, 0.0005), 0.005), k);
    }
    // Lobes lower than the prominence asked for are not folds.
    fan(0.12, 0.001, 7, 1440, x, tris);
    EXPECT_EQ(countNodes(shadowProfile(x, tris, 0.0005), 0.005), 0);
}

TEST(Drape, ACoarseDrapeTestGivesAStifferFabricTheHigherCoefficient) {
    // 10 and 7.5 mm: denim (B 16.9 µN·m, 246 g/m²) against a light polyester (2.1 / 1.1
    // µN·m, 83.7 g/m²), whose B / w is a third of denim's. The full report is
    // scripts/fabrics-report.py (docs/fabrics.md).
    Fabric denim = testFabric();
    denim.arealDensity = 0.246;
    denim.bendingWarp = denim.bendingWeft = 16.87e-6;
    denim.tensileWarp = denim.tensileWeft = 8890;
    denim.shearRigidity = 122.5;
    denim.dampingTime = 0.001;
    Fabric poly = denim;
    poly.arealDensity = 0.0837;
    poly.bendingWarp = 2.1e-6;
    poly.bendingWeft = 1.1e-6;
    poly.tensileWarp = 6129;
    poly.tensileWeft = 544.8;
    poly.shearRigidity = 16;
    double dc[2][2];
    for (int f = 0; f < 2; ++f)
        for (int k = 0; k < 2; ++k) {
            DrapeSetup s;
            s.fabric = f == 0 ? denim : poly;
            s.spacing = k == 0 ? 0.01 : 0.0075;
            const DrapeResult r = measureDrape(s);
            ASSERT_TRUE(r.healthy);
            EXPECT_NEAR(r.discArea, std::acos(-1.0) * 0.09 * 0.09, 1e-12);
            EXPECT_NEAR(r.specimenArea, std::acos(-1.0) * 0.15 * 0.15, 0.02 * 0.0707);
            EXPECT_GE(r.nodes, 4);
            EXPECT_LE(r.nodes, 12);
            dc[f][k] = r.drapeCoefficient;
            EXPECT_GT(dc[f][k], 0.0);
            EXPECT_LT(dc[f][k], 1.0);
        }
    EXPECT_GT(dc[0][0], dc[1][0] + 0.1);
    EXPECT_GT(dc[0][1], dc[1][1] + 0.1);
    EXPECT_NEAR(dc[0][0], dc[0][1], 0.04);
}

} // namespace
} // namespace telar::physics
