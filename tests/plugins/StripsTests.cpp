// The strips scene (seed §5.5) as a viewer would see it: released strips fall onto the
// floor, are dragged across it by the wind, go over its edge and fall into the void;
// strips not released still hang from their poles.
#include "SceneHarness.h"

#include <QFile>

#include <gtest/gtest.h>

#include <cmath>

using telar::physics::Vec3;
using telar::test::SceneRun;

namespace {

struct StripTrack {
    bool landed = false;     ///< some particle rested on the floor
    double landedX = 0.0;    ///< centroid x when it first landed
    double maxFloorX = -1e9; ///< furthest centroid x while on the floor
};

bool pinned(const telar::physics::World& w, int c) {
    const auto& cl = w.cloths()[static_cast<std::size_t>(c)];
    return w.state().invMass[cl.global(0, 0)] == 0.0;
}

} // namespace

TEST(StripsScene, StaysHealthyForTenSecondsAtDefaults) {
    SceneRun h(QStringLiteral("strips"));
    ASSERT_EQ(h.world().cloths().size(), 32u);
    ASSERT_TRUE(h.advanceTo(1.0));
    h.action(QStringLiteral("release"), true);
    ASSERT_TRUE(h.advanceTo(3.0));
    h.action(QStringLiteral("release"), true);
    ASSERT_TRUE(h.advanceTo(10.0)) << h.issue()->message();
    int free = 0;
    for (int c = 0; c < static_cast<int>(h.world().cloths().size()); ++c)
        free += pinned(h.world(), c) ? 0 : 1;
    std::printf("strips 10 s: %d of %zu released, max strain %.4f\n", free,
                h.world().cloths().size(), h.world().maxStrain());
    EXPECT_EQ(free, 6);
    EXPECT_LT(h.world().maxStrain(), 0.3);
}

TEST(StripsScene, ReleasedStripsSlideOffTheFloorAndFallWhileTheOthersHang) {
    SceneRun h(QStringLiteral("strips"));
    auto& w = h.world();
    const int n = static_cast<int>(w.cloths().size());
    std::vector<Vec3> pinStart(n);
    for (int c = 0; c < n; ++c)
        pinStart[c] = w.state().x[w.cloths()[c].global(0, 0)];
    ASSERT_TRUE(h.advanceTo(1.5)); // the wind ramps up
    h.action(QStringLiteral("release"), true);
    ASSERT_TRUE(h.step());
    std::vector<int> released;
    for (int c = 0; c < n; ++c)
        if (!pinned(w, c))
            released.push_back(c);
    ASSERT_EQ(released.size(), 3u);
    const telar::physics::FloorCollider* floor = nullptr;
    for (const auto& c : w.colliders())
        if (auto* f = dynamic_cast<const telar::physics::FloorCollider*>(c.get()))
            floor = f;
    ASSERT_NE(floor, nullptr);
    ASSERT_LT(floor->xMax, 100.0) << "the floor has edges";
    std::vector<StripTrack> track(n);
    const double end = 14.0;
    while (h.time() < end) {
        ASSERT_TRUE(h.advanceTo(h.time() + 0.05));
        for (int c : released) {
            const auto& cl = w.cloths()[c];
            const Vec3 cen = telar::test::clothCentroid(w, c);
            bool onFloor = false;
            for (telar::physics::Index k = 0; k < cl.count(); ++k) {
                const Vec3& x = w.state().x[cl.first + k];
                if (floor->contains(x) && x.y() > -0.01 && x.y() < 0.02)
                    onFloor = true;
            }
            if (onFloor) {
                if (!track[c].landed) {
                    track[c].landed = true;
                    track[c].landedX = cen.x();
                }
                track[c].maxFloorX = std::max(track[c].maxFloorX, cen.x());
            }
        }
    }
    for (int c : released) {
        const auto& cl = w.cloths()[c];
        double highest = -1e9;
        for (telar::physics::Index k = 0; k < cl.count(); ++k)
            highest = std::max(highest, w.state().x[cl.first + k].y());
        const Vec3 cen = telar::test::clothCentroid(w, c);
        std::printf("%s: landed at x = %.2f m, slid to x = %.2f m, now at (%.2f, %.2f, %.2f), "
                    "highest particle y = %.2f m\n",
                    cl.name.c_str(), track[c].landedX, track[c].maxFloorX, cen.x(), cen.y(),
                    cen.z(), highest);
        EXPECT_TRUE(track[c].landed) << cl.name;
        EXPECT_GT(track[c].maxFloorX - track[c].landedX, 0.3) << cl.name << " slid downwind";
        EXPECT_LT(highest, -0.5) << cl.name << " fell below the floor";
        EXPECT_FALSE(floor->contains(cen)) << cl.name << " left the floor over an edge";
    }
    // The others still hang from their poles.
    for (int c = 0; c < n; ++c) {
        if (std::find(released.begin(), released.end(), c) != released.end())
            continue;
        const auto& cl = w.cloths()[c];
        EXPECT_TRUE(pinned(w, c)) << cl.name;
        EXPECT_LT((w.state().x[cl.global(0, 0)] - pinStart[c]).norm(), 1e-9) << cl.name;
        const Vec3 cen = telar::test::clothCentroid(w, c);
        EXPECT_GT(cen.y(), pinStart[c].y() - 0.75) << cl.name << " hangs below its pole";
    }
}

TEST(StripsScene, ReleaseAllLetsEveryStripGo) {
    SceneRun h(QStringLiteral("strips"),
               {{QStringLiteral("poleCount"), 2}, {QStringLiteral("stripsPerPole"), 3}});
    h.action(QStringLiteral("release"), true);
    ASSERT_TRUE(h.step());
    int free = 0;
    for (int c = 0; c < 6; ++c)
        free += pinned(h.world(), c) ? 0 : 1;
    EXPECT_EQ(free, 3);
    h.action(QStringLiteral("release-all"), true);
    ASSERT_TRUE(h.step());
    for (int c = 0; c < 6; ++c)
        EXPECT_FALSE(pinned(h.world(), c));
}

TEST(StripsScene, IconsAreEmbeddedAndDiffer) {
    SceneRun h(QStringLiteral("strips"));
    QStringList seen;
    for (const auto& l : h.look().cloths) {
        EXPECT_TRUE(QFile::exists(l.texture)) << l.texture.toStdString();
        if (!seen.contains(l.texture))
            seen << l.texture;
    }
    EXPECT_EQ(seen.size(), 12);
    // Neighbours on a pole differ.
    for (std::size_t k = 0; k + 1 < 8; ++k)
        EXPECT_NE(h.look().cloths[k].texture, h.look().cloths[k + 1].texture);
}

TEST(StripsScene, RefusesAbsurdSizesWithAMessage) {
    auto message = [](const telar::ParamValues& v) {
        try {
            SceneRun r(QStringLiteral("strips"), v);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string huge =
        message({{QStringLiteral("columns"), 256}, {QStringLiteral("rows"), 256}});
    EXPECT_NE(huge.find("particles"), std::string::npos) << huge;
    const std::string wide = message({{QStringLiteral("width"), 1.0}});
    EXPECT_NE(wide.find("scene.width"), std::string::npos) << wide;
}

TEST(StripsScene, SameSeedGivesTheSameFlight) {
    const telar::ParamValues small{{QStringLiteral("poleCount"), 2},
                                   {QStringLiteral("stripsPerPole"), 4}};
    SceneRun a(QStringLiteral("strips"), small), b(QStringLiteral("strips"), small);
    for (SceneRun* r : {&a, &b}) {
        ASSERT_TRUE(r->advanceTo(0.5));
        r->action(QStringLiteral("release"), true);
        ASSERT_TRUE(r->advanceTo(2.5));
    }
    const auto& xa = a.world().state().x;
    const auto& xb = b.world().state().x;
    ASSERT_EQ(xa.size(), xb.size());
    for (std::size_t i = 0; i < xa.size(); ++i)
        ASSERT_EQ(xa[i], xb[i]) << "particle " << i;
}
