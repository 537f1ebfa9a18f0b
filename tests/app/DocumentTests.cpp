// Document + undo: edits change the description and undo restores it; merging.
#include "AppTestSupport.h"
#include "Document.h"
#include "SetValueCommand.h"

#include "plugin/PluginRegistry.h"

#include <gtest/gtest.h>

#include <QSignalSpy>

using namespace telar;
using namespace telar::desktop;

namespace {
using telar::test::registry;

/// The first Double scene parameter with a range, for edits that must validate.
const ParamSpec* firstRangedDouble(const ParamSchema& s) {
    for (const ParamSpec& spec : s.specs())
        if (spec.type == ParamType::Double && spec.hasRange() && spec.maximum > spec.minimum)
            return &spec;
    return nullptr;
}
} // namespace

class DocumentTest : public ::testing::Test {
protected:
    void SetUp() override {
        TELAR_REQUIRE_SCENES("flag");
        QString error;
        ASSERT_TRUE(doc.newScene("flag", &error)) << error.toStdString();
        schema = doc.sceneSchema();
        spec = firstRangedDouble(schema);
        ASSERT_NE(spec, nullptr);
        path = "scene." + spec->key;
        original = doc.value(path).toDouble();
        other = original == spec->maximum ? spec->minimum : (original + spec->maximum) / 2;
    }
    Document doc{registry()};
    ParamSchema schema;
    const ParamSpec* spec = nullptr;
    QString path;
    double original = 0, other = 0;
};

TEST_F(DocumentTest, EditChangesTheDocumentAndUndoRestoresIt) {
    QSignalSpy changed(&doc, &Document::valueChanged);
    EXPECT_FALSE(doc.isModified());
    doc.editValue(path, other);
    EXPECT_DOUBLE_EQ(doc.value(path).toDouble(), other);
    EXPECT_DOUBLE_EQ(doc.description().values.value(spec->key).toDouble(), other);
    EXPECT_TRUE(doc.isModified());
    ASSERT_EQ(changed.count(), 1);
    EXPECT_EQ(changed[0][0].toString(), path);
    doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(doc.value(path).toDouble(), original);
    EXPECT_FALSE(doc.isModified());
    doc.undoStack()->redo();
    EXPECT_DOUBLE_EQ(doc.value(path).toDouble(), other);
}

TEST_F(DocumentTest, OneDragIsOneUndoStepAndABackAndForthDragIsNone) {
    const double a = original + (other - original) * 0.3;
    const double b = original + (other - original) * 0.6;
    doc.editValue(path, a);
    doc.editValue(path, b);
    doc.editValue(path, other);
    EXPECT_EQ(doc.undoStack()->count(), 1);
    doc.endEdit();
    doc.editValue(path, a);
    EXPECT_EQ(doc.undoStack()->count(), 2) << "a new interaction is a new step";
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(doc.value(path).toDouble(), original);
    // a drag that returns to where it started leaves nothing on the stack
    doc.undoStack()->clear();
    doc.endEdit();
    doc.editValue(path, a);
    doc.editValue(path, original);
    EXPECT_EQ(doc.undoStack()->count(), 0);
    EXPECT_FALSE(doc.isModified());
}

TEST_F(DocumentTest, RefusesValuesOutsideTheSchema) {
    doc.editValue(path, spec->maximum * 10 + 1e6);
    EXPECT_DOUBLE_EQ(doc.value(path).toDouble(), original);
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST_F(DocumentTest, ForceEditsAreUndoable) {
    const int n = int(doc.description().forces.size());
    const QList<PluginInfo> forces = registry().forces();
    ASSERT_FALSE(forces.isEmpty());
    doc.addForce(forces.first().id);
    ASSERT_EQ(doc.description().forces.size(), n + 1);
    doc.setForceEnabled(n, false);
    EXPECT_FALSE(doc.description().forces[n].enabled);
    if (n >= 1) {
        doc.moveForce(n, 0);
        EXPECT_EQ(doc.description().forces[0].id, forces.first().id);
    }
    doc.removeForce(0);
    EXPECT_EQ(doc.description().forces.size(), n);
    while (doc.undoStack()->canUndo())
        doc.undoStack()->undo();
    EXPECT_EQ(doc.description().forces.size(), n);
    EXPECT_FALSE(doc.isModified());
}

TEST_F(DocumentTest, SimulationSettingsAreValuesToo) {
    const SimulationSettings before = doc.description().simulation;
    const int substeps = before.substeps == 3 ? 4 : 3;
    doc.editValue("simulation.substeps", substeps);
    EXPECT_EQ(doc.description().simulation.substeps, substeps);
    const QString integrator = before.integrator == "symplectic" ? "verlet" : "symplectic";
    doc.editValue("simulation.integrator", integrator);
    EXPECT_EQ(doc.description().simulation.integrator, integrator);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.description().simulation == before);
}

TEST_F(DocumentTest, SolverKnobsAreUndoableValues) {
    const SimulationSettings before = doc.description().simulation;
    doc.editValue("simulation.integrator", QStringLiteral("xpbd"));
    doc.editValue("simulation.solverSubsteps", 3);
    doc.editValue("simulation.solverIterations", 2);
    doc.editValue("simulation.longRange", false);
    doc.editValue("simulation.strainLimit", 0.1);
    const SimulationSettings& s = doc.description().simulation;
    EXPECT_EQ(s.solverSubsteps, 3);
    EXPECT_EQ(s.solverIterations, 2);
    EXPECT_FALSE(s.longRange);
    EXPECT_DOUBLE_EQ(s.strainLimit, 0.1);
    EXPECT_EQ(doc.value("simulation.solverSubsteps").toInt(), 3);
    EXPECT_EQ(doc.value("simulation.longRange").toBool(), false);
    QString e;
    EXPECT_FALSE(doc.setValue("simulation.solverSubsteps", 0, &e));
    EXPECT_TRUE(e.contains("simulation.solverSubsteps")) << e.toStdString();
    while (doc.undoStack()->canUndo())
        doc.undoStack()->undo();
    EXPECT_TRUE(doc.description().simulation == before);
}

TEST(SetValueCommand, HasOneIdPerPath) {
    EXPECT_EQ(SetValueCommand::idForPath("scene.a"), SetValueCommand::idForPath("scene.a"));
    EXPECT_NE(SetValueCommand::idForPath("scene.a"), SetValueCommand::idForPath("scene.b"));
}

TEST_F(DocumentTest, AFabricPresetFillsTheCustomFieldsAndEditingOneMakesItCustom) {
    doc.editValue("scene.fabric", QStringLiteral("denim"));
    EXPECT_EQ(doc.value("scene.fabric").toString(), QStringLiteral("denim"));
    EXPECT_DOUBLE_EQ(doc.value("scene.fabricArealDensity").toDouble(), 246.0);
    EXPECT_NEAR(doc.value("scene.fabricBendingWarp").toDouble(), 16.87, 1e-9);
    EXPECT_EQ(doc.undoStack()->count(), 1) << "one undo step";
    // Editing a value of the preset starts a custom fabric from it.
    doc.editValue("scene.fabricBendingWeft", 20.0);
    EXPECT_EQ(doc.value("scene.fabric").toString(), QStringLiteral("custom"));
    EXPECT_DOUBLE_EQ(doc.value("scene.fabricBendingWeft").toDouble(), 20.0);
    EXPECT_DOUBLE_EQ(doc.value("scene.fabricArealDensity").toDouble(), 246.0);
    // A custom fabric's values are plain edits.
    doc.editValue("scene.fabricArealDensity", 250.0);
    EXPECT_EQ(doc.value("scene.fabric").toString(), QStringLiteral("custom"));
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_EQ(doc.value("scene.fabric").toString(), QStringLiteral("denim"));
    EXPECT_NEAR(doc.value("scene.fabricBendingWeft").toDouble(), 16.87, 1e-9);
    doc.undoStack()->undo();
    EXPECT_EQ(doc.value("scene.fabric").toString(), QStringLiteral("springs"));
    // A value out of range is refused and leaves no undo step.
    doc.editValue("scene.fabric", QStringLiteral("wool"));
    const int steps = doc.undoStack()->count();
    doc.editValue("scene.fabricArealDensity", -5.0);
    EXPECT_EQ(doc.undoStack()->count(), steps);
    EXPECT_EQ(doc.value("scene.fabric").toString(), QStringLiteral("wool"));
}
