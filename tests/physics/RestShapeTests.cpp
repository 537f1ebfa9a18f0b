// Rest geometry from the rest shape (issue 13): rest lengths, long-range tether distances
// and the coarse stretch limits of a cloth whose cells are not square.
#include "physics/ClothBuilder.h"
#include "physics/StandardForces.h"
#include "physics/StretchHierarchy.h"
#include "physics/World.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace telar::physics {
namespace {

/// A curtain-like cloth 1 m wide and 2 m tall whose cells are twice as tall as wide:
/// 11 × 11 particles, 0.1 m apart along u (x) and 0.2 m along v (down), pinned along
/// its whole top row at y = 0.
ClothBuilder tallCells() {
    ClothBuilder b;
    b.name = "tall";
    b.width = 11;
    b.height = 11;
    b.spacing = 0.1;
    b.spacingV = 0.2;
    b.origin = Vec3(-0.5, 0.0, 0.0);
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, -1, 0);
    b.totalMass = 1.0;
    const double m = 1.0 / 121.0;
    auto params = [m](double k, double zeta) {
        return SpringParams{k, zeta * 2.0 * std::sqrt(k * m)};
    };
    b.structural = params(2000.0, 0.1);
    b.shear = params(1000.0, 0.1);
    b.bend = params(100.0, 0.05);
    for (int i = 0; i < b.width; ++i)
        b.pins.emplace_back(i, 0);
    return b;
}

TEST(RestShape, SpringsRestAtTheirEndsDistanceInNonSquareCells) {
    World w;
    tallCells().addTo(w);
    const Cloth& c = w.cloths().front();
    ASSERT_EQ(c.rest.size(), static_cast<std::size_t>(c.count()));
    // Rest shape: 0.1 m along u, 0.2 m along v.
    EXPECT_NEAR((c.restPosition(1, 0) - c.restPosition(0, 0)).norm(), 0.1, 1e-15);
    EXPECT_NEAR((c.restPosition(0, 1) - c.restPosition(0, 0)).norm(), 0.2, 1e-15);
    int structuralV = 0, shear = 0;
    const SpringSet& sp = w.springs();
    for (std::size_t s = 0; s < sp.size(); ++s) {
        // The start is the rest shape, so every spring starts at its rest length.
        const double len = (w.state().x[sp.endB(s)] - w.state().x[sp.endA(s)]).norm();
        EXPECT_NEAR(sp.restLength(s), len, 1e-14) << "spring " << s;
        if (sp.kind(s) == SpringKind::Structural && std::abs(sp.restLength(s) - 0.2) < 1e-12)
            ++structuralV;
        if (sp.kind(s) == SpringKind::Shear) {
            EXPECT_NEAR(sp.restLength(s), std::sqrt(0.1 * 0.1 + 0.2 * 0.2), 1e-14);
            ++shear;
        }
    }
    EXPECT_EQ(structuralV, 11 * 10);
    EXPECT_EQ(shear, 2 * 10 * 10);
}

TEST(RestShape, CoarseStretchLimitsLeaveANonSquareClothAtRestUntouched) {
    // The coarse links rest at the nodes' rest distance: at the rest shape none is
    // violated, so apply() moves nothing. With grid distance × spacing along u, every
    // link along v would be half its length and the cloth would be crushed along v.
    World w;
    ClothBuilder b = tallCells();
    b.width = b.height = 33;
    b.spacing = 1.0 / 32.0;
    b.spacingV = 2.0 / 32.0;
    b.pins.clear();
    b.addTo(w);
    StretchHierarchy h;
    h.build(w.cloths(), w.state().invMass, 0.0);
    ASSERT_GE(h.levels(), 1u);
    std::vector<Vec3> x = w.state().x;
    h.apply(x, w.state().invMass);
    for (std::size_t i = 0; i < x.size(); ++i)
        ASSERT_EQ(x[i], w.state().x[i]) << "particle " << i;
    // Stretched by 30 % along v, the cloth is pulled back towards its rest height.
    const Vec3 top = w.state().x.front();
    for (Vec3& p : x)
        p.y() = top.y() + 1.3 * (p.y() - top.y());
    const double before = x.back().y();
    h.apply(x, w.state().invMass);
    EXPECT_GT(x.back().y(), before + 0.2) << "the coarse limits shorten the stretched cloth";
}

double lowestY(const World& w) {
    double y = 1e300;
    for (const Vec3& p : w.state().x)
        y = std::min(y, p.y());
    return y;
}

/// Hangs tallCells() for 5 s under `integrator` and returns its lowest point, m.
double hangTall(const std::string& integrator) {
    World w;
    tallCells().addTo(w);
    w.addForce(std::make_unique<GravityForce>(Vec3(0, -9.81, 0)));
    w.setIntegrator(makeIntegrator(integrator, SolverSettings{}));
    w.finalize();
    for (int k = 0; k < 300; ++k)
        EXPECT_FALSE(w.step(1.0 / 60.0)) << integrator << " step " << k;
    EXPECT_LT(w.kineticEnergy(), 1e-2) << integrator << " still moving";
    return lowestY(w);
}

TEST(RestShape, NonSquareClothHangsAsLongUnderXpbdAsUnderImplicit) {
    // The cloth is 2 m tall: stiff springs let it hang about 2 m below its pins. The
    // long-range tethers must allow the same (issue 13: with grid distance × spacing
    // they were 1 m long and held the hem 1 m short).
    const double implicitLow = hangTall("implicit");
    const double xpbdLow = hangTall("xpbd");
    std::printf("lowest point: implicit %.4f m, xpbd %.4f m\n", implicitLow, xpbdLow);
    EXPECT_NEAR(implicitLow, -2.0, 0.03);
    EXPECT_NEAR(xpbdLow, implicitLow, 0.01);
    EXPECT_LE(xpbdLow, -1.995) << "tethers hold the hem short of its rest length";
}

} // namespace
} // namespace telar::physics
