// Issue 13, point 4: every scene at its default settings, its actions played, stretches its
// cloth by at most 10 % over 10 s (the peak after any physics step, substeps included) — the
// level above which a cloth reads as rubber. The actions are those of
// scripts/issue13-scenes.sh, which prints the same figures from telar-cli.
#include "SceneHarness.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>

using telar::test::SceneRun;

namespace {
struct Timed {
    double t;
    const char* id;
    bool on;
};

struct Case {
    const char* scene;
    std::vector<Timed> actions;
};

class SceneStrain : public ::testing::TestWithParam<Case> {};
} // namespace

TEST_P(SceneStrain, PeakStrainOverTenSecondsAtTheDefaultsIsAtMostTenPercent) {
    const Case& c = GetParam();
    SceneRun h(QString::fromLatin1(c.scene));
    for (const Timed& a : c.actions) {
        QString e;
        ASSERT_TRUE(h.runner().scheduleAction(a.t, QString::fromLatin1(a.id), a.on).into(&e))
            << e.toStdString();
    }
    ASSERT_TRUE(h.advanceTo(10.0)) << c.scene;
    const telar::RunSummary r = h.runner().summary();
    std::printf("%s (%s, %d solver substeps, strain limit %g): peak strain %.4f\n", c.scene,
                h.simulation().integrator.toUtf8().constData(), h.simulation().solverSubsteps,
                h.simulation().strainLimit, r.peakStrain);
    EXPECT_TRUE(r.healthy) << c.scene;
    EXPECT_LE(r.peakStrain, 0.10) << c.scene;
}

INSTANTIATE_TEST_SUITE_P(
    EveryScene, SceneStrain,
    ::testing::Values(Case{"flag", {{4, "cut-wind", true}, {6, "cut-wind", false}}},
                      // toggle-wind flips: the wind is called at 3 s and sent away at 6 s
                      Case{"flags", {{3, "toggle-wind", true}, {6, "toggle-wind", false}}},
                      Case{"drop", {{5, "reset-drop", true}}},
                      Case{"curtain",
                           {{1, "forward", true},
                            {3, "forward", false},
                            {4, "up", true},
                            {5, "up", false},
                            {7, "reset-sphere", true}}},
                      Case{"theatre", {{1, "open", true}, {4, "stop", true}, {5, "close", true}}},
                      Case{"strips", {{2, "release", true}, {5, "release-all", true}}}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.scene); });
