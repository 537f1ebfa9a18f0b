// The theatre scene (seed §5.4) as a viewer would see it: "open" widens the gap between
// the inner edges of the two halves, "close" narrows it again; healthy for 10 s.
#include "SceneHarness.h"

#include <QFile>

#include <gtest/gtest.h>

#include <cmath>

using telar::physics::Vec3;
using telar::test::SceneRun;

namespace {

/// Mean over the rows of the x distance between the inner edges (left half's last column,
/// right half's last column: the right half is the left one turned 180°). Negative when
/// the closed halves overlap.
double innerGap(const telar::physics::World& w) {
    const auto& l = w.cloths()[0];
    const auto& r = w.cloths()[1];
    double sum = 0.0;
    for (int j = 0; j < l.height; ++j)
        sum +=
            w.state().x[r.global(r.width - 1, j)].x() - w.state().x[l.global(l.width - 1, j)].x();
    return sum / l.height;
}

double topGap(const telar::physics::World& w) {
    const auto& l = w.cloths()[0];
    const auto& r = w.cloths()[1];
    return w.state().x[r.global(r.width - 1, 0)].x() - w.state().x[l.global(l.width - 1, 0)].x();
}

} // namespace

TEST(TheatreScene, StaysHealthyForTenSecondsAtDefaults) {
    SceneRun h(QStringLiteral("theatre"));
    // Open and close within the ten seconds so that the moving pins are covered too.
    ASSERT_TRUE(h.advanceTo(1.0));
    h.action(QStringLiteral("open"), true);
    ASSERT_TRUE(h.advanceTo(5.0));
    h.action(QStringLiteral("close"), true);
    ASSERT_TRUE(h.advanceTo(10.0)) << h.issue()->message();
    double lowest = 1e9;
    for (const Vec3& x : h.world().state().x)
        lowest = std::min(lowest, x.y());
    std::printf("theatre 10 s: lowest y %.3f m, max strain %.4f, KE %.3f J\n", lowest,
                h.world().maxStrain(), h.world().kineticEnergy());
    EXPECT_GT(lowest, -0.01);
    EXPECT_LT(h.world().maxStrain(), 0.2);
}

TEST(TheatreScene, HangsGatheredFromFivePins) {
    SceneRun h(QStringLiteral("theatre"));
    const auto& w = h.world();
    ASSERT_EQ(w.cloths().size(), 2u);
    for (const auto& c : w.cloths()) {
        std::vector<double> pinX;
        for (int i = 0; i < c.width; ++i)
            if (w.state().invMass[c.global(i, 0)] == 0.0)
                pinX.push_back(w.state().x[c.global(i, 0)].x());
        ASSERT_EQ(pinX.size(), 5u) << c.name;
        // The pins are closer together than the cloth between them is long.
        const double pinned = std::abs(pinX.back() - pinX.front());
        const double rest = c.spacing * (c.width - 1);
        EXPECT_LT(pinned, 0.8 * rest) << c.name;
    }
    // The two halves are mirror images: the same pins at opposite x.
    EXPECT_NEAR(w.state().x[w.cloths()[0].global(0, 0)].x(),
                -w.state().x[w.cloths()[1].global(0, 0)].x(), 1e-9);
}

TEST(TheatreScene, OpenWidensAndCloseNarrowsTheGap) {
    SceneRun h(QStringLiteral("theatre"));
    ASSERT_TRUE(h.advanceTo(1.0));
    const double closed = innerGap(h.world());
    const double closedTop = topGap(h.world());
    h.action(QStringLiteral("open"), true);
    std::vector<double> opening;
    for (double t = 2.0; t <= 7.0; t += 1.0) {
        ASSERT_TRUE(h.advanceTo(t));
        opening.push_back(innerGap(h.world()));
    }
    const double open = innerGap(h.world());
    const double openTop = topGap(h.world());
    h.action(QStringLiteral("close"), true);
    std::vector<double> closing;
    for (double t = 8.0; t <= 14.0; t += 1.0) {
        ASSERT_TRUE(h.advanceTo(t));
        closing.push_back(innerGap(h.world()));
    }
    const double reclosed = innerGap(h.world());
    std::printf("gap between the inner edges: closed %.2f m → open %.2f m (top %.2f m) → "
                "closed %.2f m\n  opening:",
                closed, open, openTop, reclosed);
    for (double g : opening)
        std::printf(" %.2f", g);
    std::printf("\n  closing:");
    for (double g : closing)
        std::printf(" %.2f", g);
    std::printf("\n");
    EXPECT_LT(closed, 0.05);       // closed: the halves meet (they overlap a little)
    EXPECT_GT(open, closed + 3.5); // open: a stage-wide gap
    EXPECT_GT(openTop, 4.5);
    for (std::size_t k = 1; k < opening.size(); ++k)
        EXPECT_GT(opening[k], opening[k - 1] - 0.05) << "while opening, step " << k;
    for (std::size_t k = 1; k < closing.size(); ++k)
        EXPECT_LT(closing[k], closing[k - 1] + 0.05) << "while closing, step " << k;
    EXPECT_LT(reclosed, open - 3.5);
    // The pins return exactly; the hem drapes a little differently after the journey.
    EXPECT_NEAR(topGap(h.world()), closedTop, 0.01);
    EXPECT_NEAR(reclosed, closed, 0.5);
}

TEST(TheatreScene, TexturesAreEmbedded) {
    SceneRun h(QStringLiteral("theatre"));
    const QString tex = h.look().cloths.at(0).texture;
    EXPECT_TRUE(QFile::exists(tex)) << tex.toStdString();
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/scenes/theatre/textures/planks.png")));
}

TEST(TheatreScene, StopHoldsTheCurtainWhereItIs) {
    SceneRun h(QStringLiteral("theatre"),
               {{QStringLiteral("columns"), 13}, {QStringLiteral("rows"), 12}});
    h.action(QStringLiteral("open"), true);
    ASSERT_TRUE(h.advanceTo(1.5));
    h.action(QStringLiteral("stop"), true);
    ASSERT_TRUE(h.step());
    const double stopped = topGap(h.world());
    ASSERT_TRUE(h.advanceTo(3.0));
    EXPECT_NEAR(topGap(h.world()), stopped, 1e-9);
    EXPECT_GT(stopped, 1.0); // it had opened part of the way
    // The controller's state survives a save and restore (branching from a recording).
    const QVariantMap state = h.runner().controller()->saveState();
    EXPECT_EQ(state.value(QStringLiteral("motion")).toString(), QStringLiteral("still"));
    h.action(QStringLiteral("open"), true);
    ASSERT_TRUE(h.step());
    const QVariantMap opening = h.runner().controller()->saveState();
    EXPECT_EQ(opening.value(QStringLiteral("motion")).toString(), QStringLiteral("opening"));
    h.runner().controller()->restoreState(*h.runner().context(), state);
    ASSERT_TRUE(h.advanceTo(3.5));
    EXPECT_NEAR(topGap(h.world()), stopped, 0.01);
}
