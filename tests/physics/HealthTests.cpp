// The health check: an exploding simulation is reported with its time and place, and the
// world keeps the last good state.
#include "TestSupport.h"
#include "physics/ClothBuilder.h"
#include "physics/StandardForces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace telar::physics {
namespace {

TEST(Health, StiffSpringsWithHugeStepAreReportedAndStateRestored) {
    World w;
    ClothBuilder b;
    b.name = "stiff";
    b.width = b.height = 8;
    b.sizeAlongU(0.5);
    b.pins = {{0, 0}, {7, 0}};
    b.structural = {1e6, 0.0}; // ω ≈ 2√(k/m) ≈ 5e4 rad/s: RK4 needs dt < 5e-5 s
    b.addTo(w);
    w.addForce(std::make_unique<GravityForce>());

    // A few good steps at a small dt first, so the failure time is not just dt.
    const double small = 1e-5;
    for (int s = 0; s < 5; ++s)
        ASSERT_FALSE(w.step(small));

    const double huge = 0.01; // 200× the stability limit
    std::optional<HealthIssue> issue;
    std::vector<Vec3> beforeX, beforeV;
    double beforeT = 0.0;
    int steps = 0;
    for (; steps < 100 && !issue; ++steps) {
        beforeX = w.state().x;
        beforeV = w.state().v;
        beforeT = w.time();
        issue = w.step(huge);
    }
    ASSERT_TRUE(issue) << "the explosion went unnoticed";
    EXPECT_LE(steps, 10); // caught within a few steps
    // The reported time is the time the failed step would have reached.
    EXPECT_DOUBLE_EQ(issue->time, beforeT + huge);
    EXPECT_GT(issue->time, 5 * small);
    EXPECT_EQ(issue->cloth, "stiff");
    EXPECT_GE(issue->i, 0);
    EXPECT_GE(issue->j, 0);
    const std::string msg = issue->message();
    EXPECT_NE(msg.find("unstable"), std::string::npos) << msg;
    EXPECT_NE(msg.find("stiff"), std::string::npos) << msg;
    ASSERT_TRUE(w.lastIssue());
    // Time did not advance and the state is the last good one, bit for bit.
    EXPECT_EQ(w.time(), beforeT);
    EXPECT_TRUE(test::bitIdentical(w.state().x, beforeX));
    EXPECT_TRUE(test::bitIdentical(w.state().v, beforeV));
    EXPECT_FALSE(w.checkHealth());
    // And the world can go on from there at a sane step.
    EXPECT_FALSE(w.step(small));
    EXPECT_FALSE(w.lastIssue());
}

TEST(Health, NonFiniteStateIsReported) {
    auto w = test::particles({Vec3::Zero(), Vec3(1, 0, 0)}, {1, 1});
    w->state().v[1] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    const auto issue = w->checkHealth();
    ASSERT_TRUE(issue);
    EXPECT_EQ(issue->reason, HealthIssue::Reason::NotFinite);
    EXPECT_EQ(issue->particle, 1u);
}

TEST(Health, TooFastParticleIsReported) {
    auto w = test::particles({Vec3::Zero()}, {1});
    w->healthLimits().maxSpeed = 100.0;
    w->state().v[0] = Vec3(0, 150, 0);
    const auto issue = w->step(1e-3);
    ASSERT_TRUE(issue);
    EXPECT_EQ(issue->reason, HealthIssue::Reason::TooFast);
    EXPECT_NEAR(issue->value, 150.0, 1e-9);
    EXPECT_EQ(w->state().x[0], Vec3::Zero()); // restored
}

} // namespace
} // namespace telar::physics
