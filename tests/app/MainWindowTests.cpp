// The main window through its UI actions: edits and undo reach the document, save and
// reopen keep every value, a dirty document asks before it is dropped. The questions are
// answered by overriding the window's hooks: nothing modal ever opens.
#include "AppTestSupport.h"
#include "BoolEditor.h"
#include "Document.h"
#include "DoubleEditor.h"
#include "ForceListWidget.h"
#include "MainWindow.h"
#include "ParamEditor.h"
#include "ParamForm.h"

#include "plugin/PluginRegistry.h"
#include "scene/SceneDescription.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QTemporaryDir>
#include <QUndoStack>

using namespace telar;
using namespace telar::desktop;

namespace {
using telar::test::registry;

class TestWindow : public MainWindow {
public:
    using MainWindow::MainWindow;
    SaveChoice answer = SaveChoice::Cancel;
    QString openPath, savePath;
    int asked = 0;
    QStringList messages;

protected:
    SaveChoice askSaveChanges() override {
        ++asked;
        return answer;
    }
    QString askOpenPath() override { return openPath; }
    QString askSavePath() override { return savePath; }
    bool askRevert() override { return true; }
    void showMessage(const QString& title, const QString& text) override {
        messages << title + ": " + text;
    }
};

DoubleEditor* firstRangedDoubleEditor(ParamForm* form) {
    for (const QString& key : form->keys())
        if (auto* e = qobject_cast<DoubleEditor*>(form->editor(key)))
            if (e->spec().hasRange())
                return e;
    return nullptr;
}
} // namespace

class MainWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        TELAR_REQUIRE_SCENES("flag");
        window = std::make_unique<TestWindow>(registry());
        window->setPlaying(false);
        ASSERT_TRUE(window->newFromTemplate("flag"));
        ASSERT_NE(window->sceneForm(), nullptr);
    }
    void TearDown() override {
        if (window) {
            window->document()->undoStack()->setClean();
            window->close();
        }
    }
    std::unique_ptr<TestWindow> window;
};

TEST_F(MainWindowTest, AFormEditChangesTheDocumentAndUndoRestoresIt) {
    Document* doc = window->document();
    DoubleEditor* editor = firstRangedDoubleEditor(window->sceneForm());
    ASSERT_NE(editor, nullptr);
    const QString path = "scene." + editor->spec().key;
    const double before = doc->value(path).toDouble();
    const double target = (before + editor->spec().maximum) / 2;
    editor->spinBox()->setValue(target); // as the user typing or scrolling
    EXPECT_NEAR(doc->value(path).toDouble(), target, 1e-9);
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_TRUE(window->windowTitle().contains("[*]"));
    window->action("actionUndo")->trigger();
    EXPECT_NEAR(doc->value(path).toDouble(), before, 1e-9);
    EXPECT_NEAR(editor->spinBox()->value(), before, 1e-9) << "the form follows undo";
    EXPECT_FALSE(window->isWindowModified());
    window->action("actionRedo")->trigger();
    EXPECT_NEAR(editor->spinBox()->value(), target, 1e-9);
}

TEST_F(MainWindowTest, SimulationDockEnablesTheKnobsOfTheChosenIntegrator) {
    ParamForm* form = window->simulationForm();
    ASSERT_TRUE(form);
    EXPECT_EQ(form->keys(), simulationKeys()) << "the dock shows every setting, in file order";
    for (const char* k :
         {"solverSubsteps", "solverIterations", "longRange", "multilevel", "strainLimit"})
        ASSERT_TRUE(form->editor(k)) << k;
    Document* doc = window->document();
    doc->editValue("simulation.integrator", QStringLiteral("xpbd"));
    EXPECT_TRUE(form->editor("solverSubsteps")->isEnabled());
    EXPECT_TRUE(form->editor("longRange")->isEnabled());
    EXPECT_TRUE(form->editor("multilevel")->isEnabled());
    EXPECT_TRUE(form->editor("solverIterations")->isEnabled());
    doc->editValue("simulation.integrator", QStringLiteral("implicit"));
    EXPECT_FALSE(form->editor("solverSubsteps")->isEnabled());
    EXPECT_FALSE(form->editor("longRange")->isEnabled());
    EXPECT_FALSE(form->editor("multilevel")->isEnabled());
    EXPECT_TRUE(form->editor("solverIterations")->isEnabled());
    doc->editValue("simulation.integrator", QStringLiteral("rk4"));
    EXPECT_FALSE(form->editor("solverIterations")->isEnabled());
    EXPECT_TRUE(form->editor("strainLimit")->isEnabled());
    EXPECT_TRUE(form->editor("dt")->isEnabled());
    doc->editValue("simulation.solverSubsteps", 4);
    ParamEditor* sub = form->editor("solverSubsteps");
    EXPECT_EQ(sub->value().toInt(), 4) << "the form follows the document";
    EXPECT_TRUE(ParamEditor::tooltipFor(sub->spec()).contains("XPBD"));
    EXPECT_TRUE(
        ParamEditor::tooltipFor(form->editor("solverIterations")->spec()).contains("implicit"));
}

TEST_F(MainWindowTest, SimulationDockSwitchesClothContactWithUndo) {
    ParamForm* form = window->simulationForm();
    ASSERT_TRUE(form);
    Document* doc = window->document();
    for (const char* k : {"selfCollision", "clothCollision"}) {
        SCOPED_TRACE(k);
        auto* box = qobject_cast<BoolEditor*>(form->editor(k));
        ASSERT_TRUE(box) << "a check box";
        EXPECT_TRUE(box->isEnabled()) << "every integrator";
        const QString path = QStringLiteral("simulation.") + k;
        EXPECT_EQ(doc->value(path), QVariant(false));
        EXPECT_FALSE(box->checkBox()->isChecked());
        box->checkBox()->setChecked(true); // as the user clicking it
        EXPECT_EQ(doc->value(path), QVariant(true));
        EXPECT_TRUE(window->isWindowModified());
        window->action("actionUndo")->trigger();
        EXPECT_EQ(doc->value(path), QVariant(false));
        EXPECT_FALSE(box->checkBox()->isChecked()) << "the form follows undo";
        window->action("actionRedo")->trigger();
        EXPECT_EQ(doc->value(path), QVariant(true));
        EXPECT_TRUE(box->checkBox()->isChecked());
        doc->editValue("simulation.integrator", QStringLiteral("implicit"));
        EXPECT_TRUE(box->isEnabled()) << "every integrator";
        EXPECT_EQ(doc->description().simulation.integrator, QStringLiteral("implicit"));
    }
    EXPECT_TRUE(doc->description().simulation.selfCollision);
    EXPECT_TRUE(doc->description().simulation.clothCollision);
}

TEST_F(MainWindowTest, SaveAndReopenThroughTheActionsKeepsEveryValue) {
    QTemporaryDir dir;
    Document* doc = window->document();
    // change every ranged double of the scene, a simulation setting and a force value
    ParamForm* form = window->sceneForm();
    int changed = 0;
    for (const QString& key : form->keys()) {
        auto* e = qobject_cast<DoubleEditor*>(form->editor(key));
        if (!e || !e->spec().hasRange())
            continue;
        const double v = e->spec().minimum + (e->spec().maximum - e->spec().minimum) * 0.37;
        e->spinBox()->setValue(v);
        ++changed;
    }
    EXPECT_GT(changed, 0);
    doc->editValue("simulation.substeps", 2);
    if (!doc->description().forces.isEmpty())
        doc->setForceEnabled(0, false);
    const SceneDescription saved = doc->description();

    window->savePath = dir.filePath("scene");
    window->action("actionSaveAs")->trigger();
    ASSERT_TRUE(window->messages.isEmpty()) << window->messages.join("\n").toStdString();
    EXPECT_EQ(doc->filePath(), dir.filePath("scene.telar")) << "the suffix is added";
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_TRUE(window->recentFiles().contains(dir.filePath("scene.telar")));

    window->action("newScene:flag")->trigger();
    EXPECT_FALSE(doc->description().values == saved.values);
    window->openPath = dir.filePath("scene.telar");
    window->action("actionOpen")->trigger();
    ASSERT_TRUE(window->messages.isEmpty()) << window->messages.join("\n").toStdString();
    const SceneDescription& reopened = doc->description();
    EXPECT_EQ(reopened.sceneId, saved.sceneId);
    for (auto it = saved.values.begin(); it != saved.values.end(); ++it)
        EXPECT_EQ(reopened.values.value(it.key()), it.value()) << it.key().toStdString();
    EXPECT_TRUE(reopened.simulation == saved.simulation);
    EXPECT_TRUE(reopened.forces == saved.forces);
    // and the form shows the reopened values
    for (const QString& key : window->sceneForm()->keys())
        EXPECT_EQ(window->sceneForm()->editor(key)->value(), reopened.values.value(key))
            << key.toStdString();
}

TEST_F(MainWindowTest, ADirtyDocumentAsksBeforeClosing) {
    Document* doc = window->document();
    DoubleEditor* editor = firstRangedDoubleEditor(window->sceneForm());
    ASSERT_NE(editor, nullptr);
    window->show();
    editor->spinBox()->setValue((editor->spinBox()->value() + editor->spec().maximum) / 2);
    ASSERT_TRUE(doc->isModified());

    window->answer = MainWindow::SaveChoice::Cancel;
    EXPECT_FALSE(window->close());
    EXPECT_EQ(window->asked, 1);
    EXPECT_TRUE(window->isVisible());
    EXPECT_FALSE(window->newFromTemplate("flag")) << "Cancel keeps the document";
    EXPECT_TRUE(doc->isModified());

    window->answer = MainWindow::SaveChoice::Discard;
    EXPECT_TRUE(window->close());
    EXPECT_EQ(window->asked, 3);
    window.reset();
}

TEST_F(MainWindowTest, ACleanDocumentClosesWithoutAsking) {
    window->show();
    EXPECT_TRUE(window->close());
    EXPECT_EQ(window->asked, 0);
    window.reset();
}

TEST_F(MainWindowTest, ForceListAddsRemovesAndUndoes) {
    ForceListWidget* list = window->forceList();
    Document* doc = window->document();
    const int n = int(doc->description().forces.size());
    EXPECT_EQ(list->list()->count(), n);
    const QList<PluginInfo> forces = registry().forces();
    ASSERT_FALSE(forces.isEmpty());
    QAction* add = list->findChild<QAction*>("addForce:" + forces.last().id);
    ASSERT_NE(add, nullptr);
    add->trigger();
    EXPECT_EQ(list->list()->count(), n + 1);
    EXPECT_EQ(list->currentIndex(), n);
    ASSERT_NE(list->form(), nullptr);
    EXPECT_EQ(list->form()->prefix(), QString("force.%1.").arg(n));
    window->action("actionUndo")->trigger();
    EXPECT_EQ(list->list()->count(), n);
}
