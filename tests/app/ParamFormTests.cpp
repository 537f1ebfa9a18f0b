// Schema-driven forms: one editor of the right kind per schema entry.
#include "BoolEditor.h"
#include "ColorEditor.h"
#include "DoubleEditor.h"
#include "EnumEditor.h"
#include "FileEditor.h"
#include "IntEditor.h"
#include "ParamForm.h"
#include "StringEditor.h"
#include "Vec3Editor.h"

#include "plugin/PluginRegistry.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>

using namespace telar;
using namespace telar::desktop;

namespace {
ParamSchema everyType() {
    ParamSchema s;
    s.addDouble("stiffness", "Stiffness", "Springs", 200.0, 1.0, 5000.0, "N/m", "Hooke's k");
    s.addDouble("free", "Unbounded", "Springs", 1.0, -std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity(), "m");
    s.addInt("gridWidth", "Grid width", "Cloth", 32, 2, 256, "", "particles along u");
    s.addBool("gusts", "Gusts", "Wind", true);
    s.addEnum("country", "Country", "Look", {{"es", "Spain"}, {"fr", "France"}, {"it", "Italy"}},
              "fr");
    s.addVec3("velocity", "Velocity", "Wind", Vec3(6, 0, 1), -50, 50, "m/s");
    s.addColor("tint", "Tint", "Look", "#ff8000");
    s.addString("name", "Name", "Look", "cloth");
    s.addFile("texture", "Texture", "Look", "", "Images (*.png)");
    return s;
}

const char* typeName(const ParamEditor* e) {
    if (qobject_cast<const DoubleEditor*>(e))
        return "double";
    if (qobject_cast<const IntEditor*>(e))
        return "int";
    if (qobject_cast<const BoolEditor*>(e))
        return "bool";
    if (qobject_cast<const EnumEditor*>(e))
        return "enum";
    if (qobject_cast<const Vec3Editor*>(e))
        return "vec3";
    if (qobject_cast<const ColorEditor*>(e))
        return "color";
    if (qobject_cast<const FileEditor*>(e))
        return "file";
    if (qobject_cast<const StringEditor*>(e))
        return "string";
    return "?";
}
} // namespace

TEST(ParamForm, HasOneEditorOfTheRightKindPerSchemaEntry) {
    const ParamSchema schema = everyType();
    ParamForm form(schema, "scene.");
    ASSERT_EQ(form.keys().size(), schema.specs().size());
    for (const ParamSpec& spec : schema.specs()) {
        ParamEditor* e = form.editor(spec.key);
        ASSERT_NE(e, nullptr) << spec.key.toStdString();
        EXPECT_STREQ(typeName(e), paramTypeName(spec.type).toUtf8().constData())
            << spec.key.toStdString();
        EXPECT_FALSE(e->toolTip().isEmpty());
        EXPECT_EQ(e->value(), schema.defaults().value(spec.key)) << spec.key.toStdString();
    }
    // units and ranges
    auto* stiffness = qobject_cast<DoubleEditor*>(form.editor("stiffness"));
    EXPECT_EQ(stiffness->spinBox()->suffix(), " N/m");
    EXPECT_DOUBLE_EQ(stiffness->spinBox()->minimum(), 1.0);
    EXPECT_DOUBLE_EQ(stiffness->spinBox()->maximum(), 5000.0);
    EXPECT_NE(stiffness->slider(), nullptr) << "a known range gets a slider";
    EXPECT_EQ(qobject_cast<DoubleEditor*>(form.editor("free"))->slider(), nullptr);
    auto* grid = qobject_cast<IntEditor*>(form.editor("gridWidth"));
    EXPECT_EQ(grid->spinBox()->maximum(), 256);
    EXPECT_NE(grid->slider(), nullptr);
    auto* country = qobject_cast<EnumEditor*>(form.editor("country"));
    EXPECT_EQ(country->comboBox()->count(), 3);
    EXPECT_EQ(country->comboBox()->currentText(), "France");
    auto* velocity = qobject_cast<Vec3Editor*>(form.editor("velocity"));
    EXPECT_DOUBLE_EQ(velocity->spinBox(2)->value(), 1.0);
    EXPECT_EQ(velocity->spinBox(0)->suffix(), " m/s");
    // groups in schema order
    const auto boxes = form.findChildren<QGroupBox*>();
    ASSERT_EQ(boxes.size(), 4);
    EXPECT_EQ(boxes[0]->title(), "Springs");
}

TEST(ParamForm, EditorsReportUserEditsWithTheirPath) {
    ParamForm form(everyType(), "force.2.");
    QSignalSpy spy(&form, &ParamForm::edited);
    qobject_cast<DoubleEditor*>(form.editor("stiffness"))->spinBox()->setValue(300.0);
    qobject_cast<EnumEditor*>(form.editor("country"))->comboBox()->activated(2);
    qobject_cast<BoolEditor*>(form.editor("gusts"))->checkBox()->setChecked(false);
    qobject_cast<ColorEditor*>(form.editor("tint"))->pick(QColor("#102030"));
    ASSERT_EQ(spy.count(), 4);
    EXPECT_EQ(spy[0][0].toString(), "force.2.stiffness");
    EXPECT_DOUBLE_EQ(spy[0][1].toDouble(), 300.0);
    EXPECT_EQ(spy[1][1].toString(), "it");
    EXPECT_EQ(spy[2][1].toBool(), false);
    EXPECT_EQ(spy[3][1].toString(), "#102030");
    // setValue from the model does not echo back
    form.setValue("stiffness", 123.0);
    EXPECT_EQ(spy.count(), 4);
}

TEST(ParamForm, BuildsForEveryLoadedPluginSchema) {
    PluginRegistry reg;
    reg.scanDefault();
    if (reg.scenes().isEmpty() && reg.forces().isEmpty())
        FAIL() << "no plugins found: the build's plugins are missing";
    for (const PluginInfo& info : reg.scenes()) {
        const ParamSchema schema = reg.scene(info.id)->schema();
        ParamForm form(schema, "scene.");
        EXPECT_EQ(form.keys().size(), schema.specs().size()) << info.id.toStdString();
        for (const ParamSpec& spec : schema.specs())
            EXPECT_STREQ(typeName(form.editor(spec.key)),
                         paramTypeName(spec.type).toUtf8().constData());
    }
    for (const PluginInfo& info : reg.forces()) {
        const ParamSchema schema = reg.force(info.id)->schema();
        ParamForm form(schema, "force.0.");
        EXPECT_EQ(form.keys().size(), schema.specs().size()) << info.id.toStdString();
    }
}
