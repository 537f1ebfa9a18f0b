// The textile tests as scenes: the cantilever (Peirce; ASTM D1388) and the drape (Cusick;
// ISO 9073-9) built through the SDK agree with core/physics's measurements of the same
// fabric at the same spacing (docs/fabrics.md, "The textile tests").
#include "SceneHarness.h"

#include "physics/Cantilever.h"
#include "physics/Drape.h"
#include "plugin/SceneHost.h"
#include "sdk/FabricLibrary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace telar;
using telar::test::SceneRun;

namespace {

physics::Fabric preset(const char* id) {
    const FabricPreset* p = FabricLibrary::builtIn().find(QString::fromLatin1(id));
    EXPECT_NE(p, nullptr) << id;
    return p ? physicsFabric(p->values) : physics::Fabric{};
}

/// The strip's tip (its last column's mean) seen from the platform's edge, degrees below it.
double tipAngle(const SceneRun& r) {
    const physics::Vec3 tip = r.columnMean(0, r.cloth().width - 1);
    return std::atan2(-tip.y(), tip.x()) * 180.0 / std::numbers::pi;
}

int pinnedCount(const physics::World& w) {
    return static_cast<int>(std::count(w.state().invMass.begin(), w.state().invMass.end(), 0.0));
}

/// DC = (A_shadow − A_disc) / (A_specimen − A_disc) of cloth 0, as physics::measureDrape takes
/// it.
double drapeCoefficient(SceneRun& r, double spacing, double discDiameter) {
    const physics::Cloth& c = r.cloth();
    std::vector<std::array<physics::Index, 3>> tris;
    for (const auto& t : c.triangles)
        tris.push_back({c.first + t[0], c.first + t[1], c.first + t[2]});
    const double shadow =
        physics::shadowArea(r.world().state().x, tris, std::min(0.001, 0.25 * spacing));
    const auto kept = std::count(c.cells.begin(), c.cells.end(), std::uint8_t{1});
    const double specimen = static_cast<double>(kept) * spacing * spacing;
    const double disc = std::numbers::pi * 0.25 * discDiameter * discDiameter;
    return (shadow - disc) / (specimen - disc);
}

} // namespace

TEST(TextileScenes, TheCantileverAtTheMeasuredOverhangOpensAt41Point5Degrees) {
    for (const char* id : {"wool-plain", "denim"}) {
        SCOPED_TRACE(id);
        physics::CantileverSetup s;
        s.fabric = preset(id);
        s.spacing = 0.005;
        const physics::CantileverResult m = physics::measureCantilever(s);
        ASSERT_TRUE(m.healthy);
        EXPECT_NEAR(m.overhang, 2.0 * m.expectedLength, 0.05 * m.overhang);
        ParamValues v;
        v.insert(QStringLiteral("fabric"), QString::fromLatin1(id));
        v.insert(QStringLiteral("overhang"), m.overhang * 1e3);
        SceneRun r(QStringLiteral("cantilever"), v);
        const physics::Cloth& c = r.cloth();
        ASSERT_TRUE(c.fabric.has_value());
        EXPECT_EQ(c.height, 6);                                 // 25 mm at 5 mm
        EXPECT_NEAR((c.width - 1) * c.spacing, 0.2, c.spacing); // 200 mm, whole cells
        // The tip lies at the overhang, the edge midway between the last two held columns.
        EXPECT_NEAR(r.columnMean(0, c.width - 1).x(), m.overhang, 1e-9);
        const double tipAt0 = tipAngle(r);
        EXPECT_NEAR(tipAt0, 0.0, 1e-9) << "starts flat";
        ASSERT_TRUE(r.advanceTo(3.0)) << r.issue()->message();
        const double angle = tipAngle(r);
        std::printf("%s: overhang %.2f mm (2c expected %.2f mm), tip %.2f° below the edge\n", id,
                    m.overhang * 1e3, 2e3 * m.expectedLength, angle);
        EXPECT_NEAR(angle, 41.5, 1.5);
        // Settled: the tip no longer moves.
        const physics::Vec3 before = r.columnMean(0, c.width - 1);
        ASSERT_TRUE(r.advanceTo(3.5));
        EXPECT_LT((r.columnMean(0, c.width - 1) - before).norm(), 1e-4);
    }
}

TEST(TextileScenes, TheCantileverStripIsPushedAndPulledACellAtATime) {
    SceneRun r(QStringLiteral("cantilever"));
    const physics::Cloth& c = r.cloth();
    const int rows = c.height;
    const int held = pinnedCount(r.world());
    ASSERT_EQ(held % rows, 0);
    ASSERT_TRUE(r.advanceTo(2.0));
    const double settled = tipAngle(r);
    EXPECT_NEAR(settled, 41.5, 1.5) << "the default overhang is the default fabric's 2c";
    const double tipX = r.columnMean(0, c.width - 1).x();

    r.action(QStringLiteral("push-strip"), true);
    ASSERT_TRUE(r.step());
    EXPECT_EQ(pinnedCount(r.world()), held - rows) << "one column less on the platform";
    EXPECT_NEAR(r.columnMean(0, c.width - 1).x(), tipX + c.spacing, 5e-4); // one step later
    // The held columns lie flat, the last two at ∓h/2 about the edge.
    const int p = held / rows - 1;
    EXPECT_NEAR(r.columnMean(0, p - 1).x(), 0.5 * c.spacing, 1e-9);
    EXPECT_NEAR(r.columnMean(0, p - 2).x(), -0.5 * c.spacing, 1e-9);
    EXPECT_NEAR(r.columnMean(0, p - 1).y(), 0.0, 1e-12);
    ASSERT_TRUE(r.advanceTo(4.0));
    const double pushed = tipAngle(r);
    EXPECT_GT(pushed, settled + 5.0) << "a longer overhang bends further";

    r.action(QStringLiteral("pull-strip"), true);
    r.action(QStringLiteral("pull-strip"), true);
    ASSERT_TRUE(r.step());
    EXPECT_EQ(pinnedCount(r.world()), held + rows);
    EXPECT_NEAR(r.columnMean(0, held / rows).y(), 0.0, 1e-12) << "pulled back flat on it";
    ASSERT_TRUE(r.advanceTo(6.0));
    const double pulled = tipAngle(r);
    EXPECT_LT(pulled, settled - 5.0);
    std::printf("tip %.2f° at the default overhang, %.2f° a cell further, %.2f° a cell back\n",
                settled, pushed, pulled);

    r.action(QStringLiteral("reset-strip"), true);
    ASSERT_TRUE(r.step());
    EXPECT_EQ(pinnedCount(r.world()), held);
    ASSERT_TRUE(r.advanceTo(8.0));
    EXPECT_NEAR(tipAngle(r), settled, 0.2);
}

TEST(TextileScenes, TheCantileverNeedsAFabric) {
    const ScenePlugin* p = test::plugins().scene(QStringLiteral("cantilever"));
    ASSERT_NE(p, nullptr);
    const ParamSpec* fabric = p->schema().find(QStringLiteral("fabric"));
    ASSERT_NE(fabric, nullptr);
    EXPECT_EQ(fabric->defaultValue.toString(), QStringLiteral("wool-plain"));
    for (const EnumItem& e : fabric->enumItems)
        EXPECT_NE(e.id, QStringLiteral("springs"));
    ParamValues v;
    v.insert(QStringLiteral("fabric"), QStringLiteral("springs"));
    EXPECT_THROW(SceneRun(QStringLiteral("cantilever"), v), std::invalid_argument);
    EXPECT_THROW(SceneRun(QStringLiteral("drape"), v), std::invalid_argument);
}

TEST(TextileScenes, TheDrapeSceneDrapesAsTheMeasurement) {
    const ScenePlugin* p = test::plugins().scene(QStringLiteral("drape"));
    ASSERT_NE(p, nullptr);
    const ParamValues defaults = p->schema().defaults();
    const QString id = defaults.value(QStringLiteral("fabric")).toString();
    const double spacing = defaults.value(QStringLiteral("spacing")).toDouble() * 1e-3;
    EXPECT_EQ(id, QStringLiteral("cotton-jersey"));
    EXPECT_DOUBLE_EQ(spacing, 0.0075);

    physics::DrapeSetup s;
    s.fabric = preset(id.toLatin1().constData());
    s.spacing = spacing;
    const physics::DrapeResult m = physics::measureDrape(s);
    ASSERT_TRUE(m.healthy);

    SceneRun r(QStringLiteral("drape"));
    EXPECT_FALSE(r.simulation().longRange);
    EXPECT_FALSE(r.simulation().multilevel);
    const physics::Cloth& c = r.cloth();
    ASSERT_FALSE(c.cells.empty()) << "cut to a disc";
    const auto kept = std::count(c.cells.begin(), c.cells.end(), std::uint8_t{1});
    EXPECT_NEAR(kept * spacing * spacing, m.specimenArea, 1e-12) << "the measurement's cut";
    // Held: the particles within the pedestal and those outside the cut.
    int inside = 0, heldInside = 0;
    for (int j = 0; j < c.height; ++j)
        for (int i = 0; i < c.width; ++i) {
            const bool held = r.world().state().invMass[c.global(i, j)] == 0.0;
            if (!c.inside(i, j)) {
                EXPECT_TRUE(held);
                continue;
            }
            ++inside;
            heldInside += held ? 1 : 0;
        }
    EXPECT_GT(inside, heldInside);
    EXPECT_NEAR(heldInside * spacing * spacing, m.discArea, 0.05 * m.discArea);

    ASSERT_TRUE(r.advanceTo(m.simulated)) << r.issue()->message();
    const double dc = drapeCoefficient(r, spacing, 0.18);
    std::printf("%s at %.1f mm: DC %.3f in the scene after %.2f s, %.3f measured (%d nodes)\n",
                id.toStdString().c_str(), spacing * 1e3, dc, r.time(), m.drapeCoefficient, m.nodes);
    EXPECT_GT(dc, 0.0);
    EXPECT_LT(dc, 1.0);
    EXPECT_NEAR(dc, m.drapeCoefficient, 0.03);
    // It hangs round the pedestal, above the floor.
    double lowest = 1e9;
    for (int j = 0; j < c.height; ++j)
        for (int i = 0; i < c.width; ++i)
            lowest = std::min(lowest, r.at(0, i, j).y());
    EXPECT_LT(lowest, 0.4 - 0.03);
    EXPECT_GT(lowest, 0.0);
}
