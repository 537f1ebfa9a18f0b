// ParamSchema: canonical values, range and type messages, command-line parsing, defaults.
#include "params/ParamSchema.h"

#include <QJsonArray>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace telar;

namespace {
ParamSchema schema() {
    ParamSchema s;
    s.addDouble("k", "Stiffness", "Springs", 100.0, 1.0, 1000.0, "N/m");
    s.addInt("n", "Grid", "Cloth", 16, 2, 256);
    s.addBool("b", "Pinned", "Cloth", true);
    s.addEnum("e", "Mode", "Cloth", {{"a", "A"}, {"b", "B"}}, "a");
    s.addVec3("v", "Wind", "Wind", Vec3(1, 0, 0), -50, 50, "m/s");
    s.addColor("c", "Colour", "Look", "#ff8800");
    s.addString("s", "Name", "Look", "x");
    return s;
}
std::string err(const std::optional<QString>& e) {
    return e ? e->toStdString() : std::string("(none)");
}
/// A result as the message (nullopt when it succeeded, which sets *out), as the tests read it.
template <class T> std::optional<QString> check(const Result<T>& r, T* out) {
    if (!r)
        return r.error();
    *out = *r;
    return std::nullopt;
}
} // namespace

TEST(ParamSchema, ValidateGivesCanonicalValues) {
    const ParamSchema s = schema();
    QVariant out;
    EXPECT_FALSE(check(s.validate("n", 3.0), &out));
    EXPECT_EQ(out.typeId(), QMetaType::Int);
    EXPECT_EQ(out.toInt(), 3);
    EXPECT_FALSE(check(s.validate("n", qlonglong(7)), &out));
    EXPECT_EQ(out.toInt(), 7);
    EXPECT_FALSE(check(s.validate("k", 5), &out));
    EXPECT_EQ(out.typeId(), QMetaType::Double);
    EXPECT_FALSE(check(s.validate("c", "#FF00AA"), &out));
    EXPECT_EQ(out.toString(), "#ff00aa");
    EXPECT_FALSE(check(s.validate("v", QVariantList{1, 2, qlonglong(3)}), &out));
    EXPECT_EQ(variantToVec3(out), Vec3(1, 2, 3));
}

TEST(ParamSchema, MessagesNameKeyValueAndLimits) {
    const ParamSchema s = schema();
    QVariant out = 42;
    EXPECT_EQ(err(check(s.validate("k", 0.5, "scene."), &out)),
              "scene.k: 0.5 is below the minimum 1");
    EXPECT_EQ(out.toInt(), 42); // untouched on error
    EXPECT_EQ(err(check(s.validate("n", 300, "scene."), &out)),
              "scene.n: 300 is above the maximum 256");
    EXPECT_EQ(err(check(s.validate("n", 2.5), &out)), "n: 2.5 is not a whole number");
    EXPECT_EQ(err(check(s.validate("k", "abc"), &out)), "k: \"abc\" is not a number");
    EXPECT_EQ(err(check(s.validate("k", std::numeric_limits<double>::quiet_NaN()), &out)),
              "k: nan is not a finite number");
    EXPECT_EQ(err(check(s.validate("b", 1), &out)), "b: 1 is not true or false");
    EXPECT_EQ(err(check(s.validate("e", "z"), &out)), "e: \"z\" is not one of a, b");
    EXPECT_EQ(err(check(s.validate("v", QVariantList{1, 2}), &out)),
              "v: [1, 2] is not a list of 3 numbers");
    EXPECT_EQ(err(check(s.validate("v", QVariantList{1, 99, 0}), &out)),
              "v[1]: 99 is above the maximum 50");
    EXPECT_EQ(err(check(s.validate("c", "orange"), &out)),
              "c: \"orange\" is not a colour like \"#ff8800\"");
    EXPECT_EQ(err(check(s.validate("k", QVariantMap{}), &out)), "k: an object is not a number");
    EXPECT_EQ(err(check(s.validate("zz", 1, "force.0."), &out)), "force.0.zz: unknown parameter");
    EXPECT_TRUE(check(s.validate("s", QString(5000, 'x')), &out).has_value());
}

TEST(ParamSchema, ParseCommandLineText) {
    const ParamSchema s = schema();
    QVariant out;
    EXPECT_FALSE(check(s.parse("k", " 12.5 "), &out));
    EXPECT_EQ(out.toDouble(), 12.5);
    EXPECT_FALSE(check(s.parse("b", "off"), &out));
    EXPECT_EQ(out.toBool(), false);
    EXPECT_FALSE(check(s.parse("v", "1, 2 3"), &out));
    EXPECT_EQ(variantToVec3(out), Vec3(1, 2, 3));
    EXPECT_FALSE(check(s.parse("e", "b"), &out));
    EXPECT_EQ(out.toString(), "b");
    EXPECT_EQ(err(check(s.parse("n", "many", "scene."), &out)),
              "scene.n: \"many\" is not a number");
    EXPECT_EQ(err(check(s.parse("b", "yes"), &out)), "b: \"yes\" is not true or false");
}

TEST(ParamSchema, ValidateAllFillsDefaultsAndReportsUnknown) {
    const ParamSchema s = schema();
    ParamValues out;
    QStringList unknown;
    EXPECT_FALSE(check(s.validateAll({{"n", 4.0}, {"extra", 1}}, "scene.", &unknown), &out));
    EXPECT_EQ(out.size(), 7);
    EXPECT_EQ(out["n"].toInt(), 4);
    EXPECT_EQ(out["k"].toDouble(), 100.0);
    EXPECT_EQ(unknown, QStringList{"scene.extra"});
    EXPECT_FALSE(out.contains("extra"));
    EXPECT_EQ(s.defaults().size(), 7);
}

TEST(ParamSchema, JsonDescribesEveryParameter) {
    const QJsonObject o = schema().toJson();
    const QJsonArray p = o["parameters"].toArray();
    ASSERT_EQ(p.size(), 7);
    EXPECT_EQ(p[0]["key"].toString(), "k");
    EXPECT_EQ(p[0]["type"].toString(), "double");
    EXPECT_EQ(p[0]["min"].toDouble(), 1.0);
    EXPECT_EQ(p[0]["unit"].toString(), "N/m");
    EXPECT_EQ(p[0]["apply"].toString(), "rebuild");
    EXPECT_EQ(p[3]["items"].toArray().size(), 2);
    EXPECT_EQ(p[5]["apply"].toString(), "live"); // colours are live by default
    EXPECT_FALSE(p[2].toObject().contains("min"));
}
