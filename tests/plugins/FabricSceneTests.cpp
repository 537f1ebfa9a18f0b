// Scenes made of a fabric (issue 14): every seed scene offers the `fabric` key; a fabric
// cloth takes its mass from the areal density, keeps its springs under live spring edits,
// runs healthy, and the drop drapes alike at different resolutions.
#include "SceneHarness.h"

#include "scene/SceneFile.h"
#include "sdk/ClothParams.h"
#include "sdk/FabricLibrary.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <cmath>

using namespace telar;
using telar::test::SceneRun;

namespace {

double clothMass(const physics::World& w, const physics::Cloth& c) {
    double m = 0.0;
    for (physics::Index p = 0; p < c.count(); ++p) {
        const double im = w.state().invMass[c.first + p];
        if (im > 0.0)
            m += 1.0 / im;
    }
    return m;
}

} // namespace

TEST(FabricScenes, EverySeedSceneOffersTheFabricKeyDefaultingToItsSprings) {
    for (const char* id : {"flag", "flags", "drop", "curtain", "theatre", "strips"}) {
        SCOPED_TRACE(id);
        const ScenePlugin* p = test::plugins().scene(QString::fromLatin1(id));
        ASSERT_NE(p, nullptr);
        const ParamSpec* spec = p->schema().find(QStringLiteral("fabric"));
        ASSERT_NE(spec, nullptr);
        EXPECT_EQ(spec->defaultValue.toString(), QStringLiteral("springs")) << "keeps its look";
        EXPECT_GE(spec->enumItems.size(), 2 + 8); // springs, ≥ 8 presets, custom
    }
}

TEST(FabricScenes, ADropOfDenimWeighsItsArealDensityAndRunsHealthy) {
    ParamValues v;
    v.insert(QStringLiteral("fabric"), QStringLiteral("denim"));
    SceneRun r(QStringLiteral("drop"), v);
    const physics::Cloth& c = r.cloth();
    ASSERT_TRUE(c.fabric.has_value());
    const double area = (c.width - 1) * c.spacing * (c.height - 1) *
                        (c.restPosition(0, 1) - c.restPosition(0, 0)).norm();
    EXPECT_NEAR(clothMass(r.world(), c), 0.246 * area, 1e-9);
    EXPECT_GT(r.world().bending().size(), 0u);
    ASSERT_TRUE(r.advanceTo(3.0)) << r.issue()->message();
    // Live edits of the per-spring constants leave the fabric's springs alone.
    const double before = r.world().springs().stiffness(0);
    QString error;
    ASSERT_TRUE(r.runner().setValue(QStringLiteral("scene.structuralStiffness"), 1.0).into(&error))
        << error.toStdString();
    EXPECT_EQ(r.world().springs().stiffness(0), before);
    ASSERT_TRUE(r.advanceTo(3.5));
}

TEST(FabricScenes, TheDropDrapesAlikeAtTwoResolutionsWithAFabric) {
    // The issue's measure: with per-spring constants the drape changes with the grid (the
    // centroid 0.807 m at 10 columns, 0.706 m at 80); a fabric's does far less.
    auto centroidY = [](int columns) {
        ParamValues v;
        v.insert(QStringLiteral("fabric"), QStringLiteral("cotton-plain"));
        v.insert(QStringLiteral("columns"), columns);
        SceneRun r(QStringLiteral("drop"), v);
        EXPECT_TRUE(r.advanceTo(4.0));
        double y = 0.0;
        for (const auto& x : r.world().state().x)
            y += x.y();
        return y / static_cast<double>(r.world().state().size());
    };
    const double coarse = centroidY(20), fine = centroidY(40);
    EXPECT_NEAR(coarse, fine, 0.02) << coarse << " against " << fine;
}

TEST(FabricScenes, ACustomFabricUsesTheValuesOfTheForm) {
    ParamValues v;
    v.insert(QStringLiteral("fabric"), QStringLiteral("custom"));
    v.insert(QStringLiteral("fabricArealDensity"), 300.0);
    SceneRun r(QStringLiteral("curtain"), v);
    const physics::Cloth& c = r.cloth();
    ASSERT_TRUE(c.fabric.has_value());
    EXPECT_NEAR(c.fabric->arealDensity, 0.3, 1e-12);
    ASSERT_TRUE(r.advanceTo(1.0));
}

TEST(FabricScenes, AFabricSurvivesTheSceneFileAndAnOldFileLoadsWithSprings) {
    Result<SceneDescription> made = makeDefaultDescription(test::plugins(), QStringLiteral("drop"));
    ASSERT_TRUE(made.ok());
    SceneDescription d = *made;
    d.values.insert(QStringLiteral("fabric"), QStringLiteral("custom"));
    d.values.insert(QStringLiteral("fabricBendingWeft"), 42.5);
    const QByteArray bytes = SceneFile::serialize(d, test::plugins());
    const Result<SceneFile::Contents> back =
        SceneFile::parse(bytes, QStringLiteral("drop.telar"), test::plugins());
    ASSERT_TRUE(back.ok()) << back.failure().message.toStdString();
    EXPECT_EQ(back->description.values.value("fabric").toString(), QStringLiteral("custom"));
    EXPECT_DOUBLE_EQ(back->description.values.value("fabricBendingWeft").toDouble(), 42.5);
    // A file written before fabrics existed has no fabric keys: the scene's springs.
    QJsonObject o = QJsonDocument::fromJson(bytes).object();
    QJsonObject scene = o.value("scene").toObject();
    QJsonObject values = scene.value("values").toObject();
    for (const QString& k : values.keys())
        if (k.startsWith(QLatin1String("fabric")))
            values.remove(k);
    scene.insert("values", values);
    o.insert("scene", scene);
    const Result<SceneFile::Contents> old =
        SceneFile::parse(QJsonDocument(o).toJson(), QStringLiteral("old.telar"), test::plugins());
    ASSERT_TRUE(old.ok()) << old.failure().message.toStdString();
    EXPECT_EQ(old->description.values.value("fabric").toString(), QStringLiteral("springs"));
}
