// Collision constraints inside the implicit solve (Baraff & Witkin 1998, §5.1–5.2): a
// contact is a filtered direction of the CG with a prescribed normal velocity change, so
// the solve itself keeps particles out of obstacles and the colliders after the step find
// (almost) nothing left to project. No timing assertions here.
#include "BenchScenario.h"
#include "TestSupport.h"
#include "physics/Collider.h"
#include "physics/CylinderCollider.h"
#include "physics/ImplicitEuler.h"
#include "physics/Parallel.h"
#include "physics/StandardForces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace telar::physics;
using telar::bench::BenchConfig;

BenchConfig dropConfig(int grid) {
    BenchConfig c;
    c.scenario = "drop";
    c.grid = grid;
    c.integrator = "implicit";
    return c;
}

/// The drop scene, started just above the sphere and already falling at `speed`: the
/// impact happens in the first steps.
std::unique_ptr<World> dropNearImpact(int grid, double speed) {
    auto w = telar::bench::buildScenario(dropConfig(grid));
    for (std::size_t i = 0; i < w->state().size(); ++i) {
        w->state().x[i].y() -= 0.65; // 1.0 m → 0.35 m, the sphere's top is at 0.3 m
        w->state().v[i] = Vec3(0, -speed, 0);
    }
    return w;
}

/// Largest depth of any particle inside the sphere of the drop scene (r = 0.3 at 0).
double sphereDepth(const World& w) {
    double worst = 0.0;
    for (const Vec3& x : w.state().x)
        worst = std::max(worst, 0.3 - x.norm());
    return worst;
}

TEST(ImplicitContact, DroppedClothStaysOutOfTheSphereInsideTheSolveAndSettles) {
    const BenchConfig c = dropConfig(32);
    auto w = telar::bench::buildScenario(c);
    const double dt = telar::bench::defaultTimeStep(c);
    double deepestBefore = 0.0, deepestAfter = 0.0, peakStrain = 0.0, asymmetryAt1s = 0.0;
    for (int i = 0; i < 120; ++i) { // 2 s
        if (i == 60)
            asymmetryAt1s = telar::bench::mirrorAsymmetry(*w);
        w->resetCollisionStats();
        ASSERT_FALSE(w->step(dt)) << "step " << i;
        // maxPenetrationBefore is what the colliders found before projecting: the
        // implicit solve's own result. Before contacts were in the solve it was ~0.11 m.
        deepestBefore = std::max(deepestBefore, w->collisionStats().maxPenetrationBefore);
        deepestAfter = std::max(deepestAfter, sphereDepth(*w));
        peakStrain = std::max(peakStrain, w->lastMaxStrain());
    }
    EXPECT_LT(deepestBefore, 1e-3);
    EXPECT_LT(deepestAfter, 1e-3);
    // The impact at ~3.6 m/s: step-size control keeps the stretch near what the springs
    // can carry (without it the linearised step stretched springs by 75 %).
    EXPECT_LT(peakStrain, 0.2);
    EXPECT_LT(w->maxStrain(), 0.05);
    // Settled: 1 kg of cloth, KE ≈ 5e-4 J at the end (was 1.2e-3 J without contacts).
    EXPECT_LT(w->kineticEnergy(), 5e-3);
    // Draped over the top of the sphere, not slid off it (a frictionless sphere: the drape
    // is an unstable balance, so symmetry is what keeps it there).
    const Cloth& cl = w->cloths().front();
    const Vec3& mid = w->state().x[cl.global(cl.width / 2, cl.height / 2)];
    EXPECT_NEAR(mid.norm(), 0.3 + 1e-4, 2e-3);
    EXPECT_GT(mid.y(), 0.29);
    // Left/right: the impact leaves ~1e-5 m of mirror asymmetry (rounding amplified by the
    // CG); on a frictionless sphere the drape then tips like a rope over a pulley, growing
    // as e^(t·√(2g/L)) ≈ e^(t/0.23 s). So: tight at 1 s, loose at 2 s.
    std::printf("asymmetry at 1 s %.3e, at 2 s %.3e; KE %.3e J; peak strain %.4f\n", asymmetryAt1s,
                telar::bench::mirrorAsymmetry(*w), w->kineticEnergy(), peakStrain);
    EXPECT_LT(asymmetryAt1s, 2e-2);
    EXPECT_LT(telar::bench::mirrorAsymmetry(*w), 0.15);
}

TEST(ImplicitContact, FastImpactDoesNotExplodeOrPenetrate) {
    auto w = dropNearImpact(32, 4.0);
    auto* ie = dynamic_cast<ImplicitEuler*>(&w->integrator());
    ASSERT_NE(ie, nullptr);
    double deepest = 0.0;
    int contacts = 0;
    for (int i = 0; i < 30; ++i) {
        w->resetCollisionStats();
        ASSERT_FALSE(w->step(1.0 / 60.0)) << "step " << i;
        deepest = std::max(deepest, w->collisionStats().maxPenetrationBefore);
        contacts = std::max(contacts, static_cast<int>(ie->lastContacts()));
    }
    EXPECT_GT(contacts, 20) << "the solve constrained particles on the sphere";
    EXPECT_LT(deepest, 1e-3);
    EXPECT_LT(w->maxStrain(), 0.1);
}

/// One particle on a floor under gravity, implicit Euler at dt = 1/30.
struct FloorParticle {
    std::unique_ptr<World> w;
    explicit FloorParticle(double y0, double friction = 0.5) {
        w = test::particles({Vec3(0.1, y0, -0.2)}, {0.01}, "implicit");
        w->addForce(std::make_unique<GravityForce>(Vec3(0, -9.81, 0)));
        auto floor = std::make_unique<FloorCollider>();
        floor->y = 0.0;
        floor->friction = friction;
        w->addCollider(std::move(floor));
        w->finalize();
    }
    double y() const { return w->state().x[0].y(); }
};

TEST(ImplicitContact, ParticleRestingOnTheFloorNeitherSinksNorBounces) {
    FloorParticle f(0.0);
    double lowest = 0.0, highest = 0.0, deepestBefore = 0.0;
    for (int i = 0; i < 90; ++i) { // 3 s at 1/30
        f.w->resetCollisionStats();
        ASSERT_FALSE(f.w->step(1.0 / 30.0));
        deepestBefore = std::max(deepestBefore, f.w->collisionStats().maxPenetrationBefore);
        lowest = std::min(lowest, f.y());
        highest = std::max(highest, f.y());
    }
    // Without the in-solve contact each step fell g·h² = 1.1 cm and was projected back.
    EXPECT_LT(deepestBefore, 1e-3);
    EXPECT_GT(lowest, -1e-3);
    EXPECT_LT(highest, 1e-6);
    EXPECT_LT(f.w->state().v[0].norm(), 1e-9);
}

TEST(ImplicitContact, ParticleDroppedOnTheFloorLandsWithoutBouncing) {
    FloorParticle f(0.5);
    bool landed = false;
    double highestAfterLanding = -1.0, deepestBefore = 0.0;
    for (int i = 0; i < 60; ++i) {
        f.w->resetCollisionStats();
        ASSERT_FALSE(f.w->step(1.0 / 30.0));
        deepestBefore = std::max(deepestBefore, f.w->collisionStats().maxPenetrationBefore);
        if (landed)
            highestAfterLanding = std::max(highestAfterLanding, f.y());
        landed = landed || f.y() < 1e-6;
    }
    ASSERT_TRUE(landed);
    EXPECT_LT(deepestBefore, 1e-3);
    EXPECT_LT(highestAfterLanding, 1e-6);
    EXPECT_GT(f.y(), -1e-3);
}

TEST(ImplicitContact, SlidingParticleFeelsTheFloorsCoulombFriction) {
    // v₀ = 2 m/s along x on a floor with μ = 0.5: it stops after v²/(2 μ g) = 0.408 m.
    FloorParticle f(0.0, 0.5);
    f.w->state().v[0] = Vec3(2.0, 0, 0);
    for (int i = 0; i < 60; ++i)
        ASSERT_FALSE(f.w->step(1.0 / 30.0));
    EXPECT_LT(f.w->state().v[0].norm(), 1e-9);
    EXPECT_NEAR(f.w->state().x[0].x() - 0.1, 0.408, 0.05);
}

TEST(ImplicitContact, ParticleOnAHorizontalCylinderDoesNotSink) {
    // On top of a horizontal pole (axis along x, r = 0.05 m): the radial contact holds it.
    auto w = test::particles({Vec3(0.5, 0.05 + 1e-4, 0)}, {0.01}, "implicit");
    w->addForce(std::make_unique<GravityForce>(Vec3(0, -9.81, 0)));
    w->addCollider(std::make_unique<CylinderCollider>(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.05, 0.5));
    w->finalize();
    double deepestBefore = 0.0;
    for (int i = 0; i < 60; ++i) {
        w->resetCollisionStats();
        ASSERT_FALSE(w->step(1.0 / 30.0));
        deepestBefore = std::max(deepestBefore, w->collisionStats().maxPenetrationBefore);
    }
    EXPECT_LT(deepestBefore, 1e-3);
    EXPECT_NEAR(w->state().x[0].y(), 0.05 + 1e-4, 1e-6);
    EXPECT_LT(w->state().v[0].norm(), 1e-9);
}

TEST(ImplicitContact, ContactsAreBitIdenticalWithOneAndTwoThreads) {
    TELAR_SKIP_WITHOUT_THREADS();
    std::vector<Vec3> results[2];
    for (int t = 0; t < 2; ++t) {
        setThreadCount(t + 1);
        auto w = dropNearImpact(66, 3.0); // 4356 particles: above the parallel threshold
        for (int i = 0; i < 3; ++i)
            ASSERT_FALSE(w->step(1.0 / 60.0)) << "step " << i;
        results[t] = w->state().x;
    }
    setThreadCount(1);
    EXPECT_TRUE(test::bitIdentical(results[0], results[1]));
}

} // namespace
