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

TEST(FabricScenes, AFabricClothIsAsThickAsItsFabricAndAtLeastOneMillimetre) {
    // Cloth::thickness, what the cloth contact keeps between surfaces, in metres: the
    // fabric's (the library's millimetres), but at least 1 mm so that the contact has room.
    const FabricPreset* denim = FabricLibrary::builtIn().find(QStringLiteral("denim"));
    ASSERT_NE(denim, nullptr);
    EXPECT_DOUBLE_EQ(denim->values.thickness, 1.066e-3) << "fabrics.json: 1.066 mm";
    for (const char* id : {"denim", "velvet", "felt"}) {
        SCOPED_TRACE(id);
        const FabricPreset* preset = FabricLibrary::builtIn().find(QString::fromLatin1(id));
        ASSERT_NE(preset, nullptr);
        ASSERT_GE(preset->values.thickness, 1e-3);
        ParamValues v;
        v.insert(QStringLiteral("fabric"), QString::fromLatin1(id));
        SceneRun r(QStringLiteral("drop"), v);
        ASSERT_TRUE(r.cloth().fabric.has_value());
        EXPECT_DOUBLE_EQ(r.cloth().thickness, preset->values.thickness);
    }
    // Silk is 0.233 mm thick: kept 1 mm apart.
    const FabricPreset* silk = FabricLibrary::builtIn().find(QStringLiteral("silk"));
    ASSERT_NE(silk, nullptr);
    ASSERT_LT(silk->values.thickness, 1e-3);
    ParamValues v;
    v.insert(QStringLiteral("fabric"), QStringLiteral("silk"));
    EXPECT_DOUBLE_EQ(SceneRun(QStringLiteral("drop"), v).cloth().thickness, 1e-3);
    // A custom fabric's thickness (mm in the form), every cloth of a scene of several.
    v.insert(QStringLiteral("fabric"), QStringLiteral("custom"));
    v.insert(QStringLiteral("fabricThickness"), 2.5);
    SceneRun flags(QStringLiteral("flags"), v);
    ASSERT_GT(flags.world().cloths().size(), 1u);
    for (const physics::Cloth& c : flags.world().cloths())
        EXPECT_DOUBLE_EQ(c.thickness, 2.5e-3) << c.name;
    v.insert(QStringLiteral("fabricThickness"), 0.0);
    EXPECT_DOUBLE_EQ(SceneRun(QStringLiteral("curtain"), v).cloth().thickness, 1e-3);
    // The legacy cloth of per-spring constants: 4 mm.
    EXPECT_DOUBLE_EQ(SceneRun(QStringLiteral("drop")).cloth().thickness, 4e-3);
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
