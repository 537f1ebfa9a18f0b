// The fabric library (issue 14 point 2): the presets built in, each value sourced or marked
// illustrative; what a broken presets file says; the scene keys that choose a fabric; the
// `fabrics` and `measure` commands.
#include "CliSupport.h"

#include "params/ParamSchema.h"
#include "sdk/ClothParams.h"
#include "sdk/FabricLibrary.h"

#include <QJsonArray>
#include <gtest/gtest.h>

#include <cmath>

using namespace telar;

TEST(FabricLibrary, TheBuiltInPresetsAreAtLeastEightAndEveryValueSaysWhereItComesFrom) {
    const FabricLibrary& lib = FabricLibrary::builtIn();
    ASSERT_GE(lib.presets().size(), 8);
    int measured = 0;
    for (const FabricPreset& p : lib.presets()) {
        SCOPED_TRACE(p.id.toStdString());
        EXPECT_FALSE(p.name.isEmpty());
        EXPECT_FALSE(p.nameEs.isEmpty());
        EXPECT_EQ(p.origins.size(), FabricLibrary::valueKeys().size());
        for (const FabricValueOrigin& o : p.origins) {
            EXPECT_NE(o.source.isEmpty(), !o.illustrative);
            if (!o.source.isEmpty()) {
                EXPECT_TRUE(lib.sources().contains(o.source)) << o.source.toStdString();
            }
        }
        if (!p.origins.value(QStringLiteral("bendingWarp")).illustrative)
            ++measured;
        EXPECT_GT(p.values.arealDensity, 0.01);
        EXPECT_LT(p.values.arealDensity, 1.0); // kg/m²: 10 g/m² to 1 kg/m²
        EXPECT_GT(p.values.bendingWarp, 1e-7); // N·m: 0.1 to 1000 µN·m
        EXPECT_LT(p.values.bendingWarp, 1e-3);
    }
    EXPECT_GE(measured, 8) << "at least eight presets with a published bending rigidity";
    // Units: denim's B 0.172 gf·cm²/cm = 16.87 µN·m, 246 g/m².
    const FabricPreset* denim = lib.find(QStringLiteral("denim"));
    ASSERT_NE(denim, nullptr);
    EXPECT_NEAR(denim->values.bendingWarp, 16.87e-6, 1e-9);
    EXPECT_NEAR(denim->values.arealDensity, 0.246, 1e-9);
}

TEST(FabricLibrary, ABrokenPresetsFileNamesTheFabricAndTheValue) {
    const QByteArray good = R"({"format": "telar-fabrics", "sources": {"a": {"cite": "A"}},
        "fabrics": [{"id": "x", "name": "X",
        "arealDensity": {"value": 100, "source": "a"}, "tensileWarp": {"value": 1000, "source": "a"},
        "tensileWeft": {"value": 1000, "source": "a"}, "shearRigidity": {"value": 10, "illustrative": true},
        "bendingWarp": {"value": 5, "source": "a"}, "bendingWeft": {"value": 5, "source": "a"},
        "dampingTime": {"value": 1, "illustrative": true}, "thickness": {"value": 0.5, "source": "a"}}]})";
    const Result<FabricLibrary> ok = FabricLibrary::fromJson(good, QStringLiteral("f.json"));
    ASSERT_TRUE(ok.ok()) << ok.failure().message.toStdString();
    EXPECT_NEAR(ok->presets()[0].values.bendingWarp, 5e-6, 1e-15);
    auto message = [](QByteArray json) {
        const Result<FabricLibrary> r = FabricLibrary::fromJson(json, QStringLiteral("f.json"));
        return r.ok() ? std::string() : r.failure().message.toStdString();
    };
    QByteArray noSource = good;
    noSource.replace(R"("bendingWeft": {"value": 5, "source": "a"})",
                     R"("bendingWeft": {"value": 5})");
    EXPECT_NE(message(noSource).find("fabrics[0].bendingWeft"), std::string::npos)
        << message(noSource);
    QByteArray unknown = good;
    unknown.replace(R"("thickness": {"value": 0.5, "source": "a"})",
                    R"("thickness": {"value": 0.5, "source": "b"})");
    EXPECT_NE(message(unknown).find("\"b\" is not in sources"), std::string::npos);
    EXPECT_NE(message("{").find("f.json: not JSON"), std::string::npos);
}

TEST(FabricLibrary, TheFabricKeyChoosesSpringsAPresetOrTheCustomValues) {
    ParamSchema s;
    clothparams::addFabric(s);
    ParamValues v = s.defaults();
    EXPECT_FALSE(clothparams::fabric(v).has_value()) << "springs by default";
    v.insert(QStringLiteral("fabric"), QStringLiteral("wool-plain"));
    const std::optional<FabricDesc> wool = clothparams::fabric(v);
    ASSERT_TRUE(wool.has_value());
    EXPECT_NEAR(wool->bendingWeft, 3.9e-6, 1e-12);
    v.insert(QStringLiteral("fabric"), QStringLiteral("custom"));
    v.insert(QStringLiteral("fabricBendingWarp"), 12.5);
    v.insert(QStringLiteral("fabricArealDensity"), 250.0);
    const std::optional<FabricDesc> custom = clothparams::fabric(v);
    ASSERT_TRUE(custom.has_value());
    EXPECT_NEAR(custom->bendingWarp, 12.5e-6, 1e-15);
    EXPECT_NEAR(custom->arealDensity, 0.25, 1e-15);
    EXPECT_FALSE(s.validate(QStringLiteral("fabric"), QStringLiteral("cardboard")).ok());
    EXPECT_FALSE(s.validate(QStringLiteral("fabricArealDensity"), -1.0).ok());
}

TEST(FabricLibrary, FabricsCommandListsThePresetsWithTheirSources) {
    const test::CliRun r = test::runCli({"fabrics", "--json"});
    ASSERT_EQ(r.code, 0) << r.errText().toStdString();
    const QJsonArray list = r.json()["fabrics"].toArray();
    ASSERT_GE(list.size(), 8);
    for (const QJsonValue& f : list) {
        const QJsonObject o = f.toObject();
        for (const char* key :
             {"id", "name", "areal_density_kg_m2", "bending_rigidity_Nm", "sources"})
            EXPECT_TRUE(o.contains(QLatin1String(key))) << key;
        EXPECT_TRUE(o["bending_rigidity_Nm"].toObject().contains("warp"));
        EXPECT_TRUE(o["bending_rigidity_Nm"].toObject().contains("weft"));
    }
    const test::CliRun text = test::runCli({"fabrics"});
    EXPECT_EQ(text.code, 0);
    EXPECT_TRUE(text.outText().contains("denim"));
    EXPECT_TRUE(text.outText().contains("Kumari"));
}

TEST(FabricLibrary, MeasureDrapeGivesTheCoefficientAndTheNodes) {
    const test::CliRun r = test::runCli(
        {"measure", "drape", "--fabric", "denim", "--spacing", "10", "--json", "--profile"});
    ASSERT_EQ(r.code, 0) << r.errText().toStdString();
    const QJsonObject o = r.json();
    const double dc = o["drape_coefficient"].toDouble();
    EXPECT_GT(dc, 0.2);
    EXPECT_LT(dc, 0.7);
    EXPECT_NEAR(dc,
                (o["shadow_area_m2"].toDouble() - o["disc_area_m2"].toDouble()) /
                    (o["specimen_area_m2"].toDouble() - o["disc_area_m2"].toDouble()),
                1e-12);
    EXPECT_GE(o["nodes"].toInt(), 4);
    EXPECT_EQ(o["profile_m"].toArray().size(), 360);
}

TEST(FabricLibrary, MeasureCantileverGivesTheBendingLengthAndRefusesWhatItCannotDo) {
    const test::CliRun r =
        test::runCli({"measure", "cantilever", "--fabric", "denim", "--spacing", "10", "--json"});
    ASSERT_EQ(r.code, 0) << r.errText().toStdString();
    const QJsonObject o = r.json();
    // (B / w)^(1/3) = (16.87e-6 / (0.246 × 9.81))^(1/3) = 19.1 mm.
    EXPECT_NEAR(o["expected_bending_length_m"].toDouble(), 0.01912, 1e-4);
    EXPECT_NEAR(o["bending_length_m"].toDouble() / o["expected_bending_length_m"].toDouble(), 1.0,
                0.05);
    EXPECT_NEAR(o["overhang_m"].toDouble(), 2.0 * o["bending_length_m"].toDouble(), 1e-12);
    EXPECT_NEAR(o["flexural_rigidity_Nm"].toDouble(),
                0.246 * 9.81 * std::pow(o["bending_length_m"].toDouble(), 3), 1e-12);
    for (const QStringList& bad :
         {QStringList{"measure", "cantilever", "--fabric", "cardboard"},
          QStringList{"measure", "cantilever"},
          QStringList{"measure", "cantilever", "--fabric", "denim", "--spacing", "0"},
          QStringList{"measure", "drape", "--fabric", "denim", "--direction", "weft"},
          QStringList{"measure", "fold", "--fabric", "denim"},
          QStringList{"measure", "cantilever", "--fabric", "denim", "--model", "kawabata"}}) {
        const test::CliRun b = test::runCli(bad);
        EXPECT_EQ(b.code, 2) << bad.join(' ').toStdString();
        EXPECT_FALSE(b.errText().isEmpty());
    }
}

TEST(FabricLibrary, MeasureCantileverWithTheStudysEnergiesGivesTheBendingLengthToo) {
    // The same strip made of the study's energies (plugins/forces/energies) instead of springs
    // and bending elements: its bending term alone sets c, so it too meets (B / w)^(1/3).
    const test::CliRun r = test::runCli({"measure", "cantilever", "--fabric", "denim", "--spacing",
                                         "10", "--model", "energies", "--json"});
    ASSERT_EQ(r.code, 0) << r.errText().toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o["model"].toString(), QStringLiteral("energies"));
    EXPECT_NEAR(o["bending_length_m"].toDouble() / o["expected_bending_length_m"].toDouble(), 1.0,
                0.05);
    EXPECT_GT(o["steps"].toDouble(), 0.0);
    EXPECT_GT(o["wall_us_per_step"].toDouble(), 0.0);
}
