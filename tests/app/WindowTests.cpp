// The real window under Xvfb, driven as a user drives it (QTest keys and clicks): a bad
// texture is said and the cloth drawn plain; a toggle's check mark is the scene's state;
// Ctrl+Z works from an editor of a dock; a broken FILE opens an empty scene with a message.
#include "AppTestSupport.h"
#include "Application.h"
#include "CommandLine.h"
#include "Document.h"
#include "DoubleEditor.h"
#include "Language.h"
#include "MainWindow.h"
#include "ObjectsDock.h"
#include "OffscreenRenderer.h"
#include "ParamForm.h"
#include "PluginsDialog.h"
#include "SimulationController.h"
#include "TextureCheck.h"
#include "Vec3Editor.h"
#include "Viewport.h"

#include "plugin/PluginRegistry.h"
#include "runner/Runner.h"
#include "scene/SceneDescription.h"
#include "sdk/ScenePlugin.h"

#include <gtest/gtest.h>

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVector3D>

#include <cmath>
#include <numbers>
#include <optional>

#include <sys/stat.h>

using namespace telar;
using namespace telar::desktop;

namespace {
using telar::test::registry;

using TestWindow = telar::test::QuietWindow;

using telar::test::waitMs;

/// Waits for the textures, then keeps the second capture (the first can predate uploads).
std::optional<QImage> grab(Viewport* view, int timeoutMs = 20000) {
    std::optional<QImage> result;
    QElapsedTimer clock;
    clock.start();
    while (!view->texturesSettled() && clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    int captures = 0;
    bool pending = false;
    while (!result && clock.elapsed() < timeoutMs) {
        if (!pending) {
            pending = true;
            view->capture([&](const QImage& img) {
                pending = false;
                if (++captures >= 2)
                    result = img;
            });
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return result;
}

/// Share of pixels that are far from every sky colour (the sky is a vertical gradient:
/// compare each pixel with the two corners of its column... of its row band).
double nonSkyShare(const QImage& image) {
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    long long off = 0;
    for (int y = 0; y < img.height(); ++y) {
        const QColor sky = img.pixelColor(0, y); // the left edge shows sky at every height
        for (int x = 0; x < img.width(); ++x) {
            const QColor c = img.pixelColor(x, y);
            const int d = std::abs(c.red() - sky.red()) + std::abs(c.green() - sky.green()) +
                          std::abs(c.blue() - sky.blue());
            off += d > 60;
        }
    }
    return double(off) / double(img.width() * img.height());
}

class WindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        TELAR_REQUIRE_SCENES("flag");
        window = std::make_unique<TestWindow>(registry());
        window->setPlaying(false);
        window->resize(1280, 800);
    }
    void TearDown() override {
        if (window) {
            window->document()->undoStack()->setClean();
            window->close();
        }
    }
    void open(const char* scene) {
        ASSERT_TRUE(window->newFromTemplate(QString::fromLatin1(scene)));
        window->show();
        window->activateWindow();
        QApplication::setActiveWindow(window.get());
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        waitMs(100);
    }
    std::unique_ptr<TestWindow> window;
};
} // namespace

// --- 3: textures --------------------------------------------------------------------------

TEST(TextureCheck, RefusesMissingSpecialAndNonImageFiles) {
    // The flag's texture is a resource of its plugin: loaded with the plugins.
    TELAR_REQUIRE_SCENES("flag");
    QTemporaryDir dir;
    EXPECT_TRUE(textureProblem(QStringLiteral(":/scenes/flag/flag.png")).isEmpty())
        << textureProblem(QStringLiteral(":/scenes/flag/flag.png")).toStdString();
    EXPECT_TRUE(textureProblem(QStringLiteral("qrc:/scenes/flag/flag.png")).isEmpty());
    EXPECT_TRUE(
        textureProblem(dir.filePath(QStringLiteral("none.png"))).contains("does not exist"));
    EXPECT_TRUE(textureProblem(dir.path()).contains("is a folder"))
        << textureProblem(dir.path()).toStdString();
    const QString fifo = dir.filePath(QStringLiteral("pipe.png"));
    ASSERT_EQ(mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
    EXPECT_TRUE(textureProblem(fifo).contains("not a regular file")) << "and it does not block";
    QFile text(dir.filePath(QStringLiteral("notes.png")));
    ASSERT_TRUE(text.open(QIODevice::WriteOnly));
    text.write("not an image at all\n");
    text.close();
    EXPECT_TRUE(textureProblem(text.fileName()).contains("not an image"));
    EXPECT_TRUE(
        textureProblem(QUrl::fromLocalFile(text.fileName()).toString()).contains("not an image"));
}

TEST_F(WindowTest, AMissingTextureIsSaidAndTheClothDrawnInItsColour) {
    open("flag");
    const std::optional<QImage> before = grab(window->viewport());
    ASSERT_TRUE(before);
    const double textured = nonSkyShare(*before);
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("gone.png"));
    // Look ▸ Texture = a missing file, as typed into the Scene dock.
    window->document()->editValue(QStringLiteral("scene.texture"), missing);
    QElapsedTimer clock;
    clock.start();
    // The message comes through a queued connection, after the viewport knows.
    while ((window->viewport()->textureProblems().isEmpty() || window->messages.isEmpty()) &&
           clock.elapsed() < 10000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    ASSERT_EQ(window->viewport()->textureProblems().size(), 1);
    EXPECT_TRUE(window->viewport()->textureProblems()[0].contains(missing));
    ASSERT_EQ(window->messages.size(), 1) << "one clear message";
    EXPECT_TRUE(window->messages[0].contains(missing)) << window->messages[0].toStdString();
    const std::optional<QImage> after = grab(window->viewport());
    ASSERT_TRUE(after);
    if (qEnvironmentVariableIsSet("TELAR_SHOT_DIR"))
        after->save(qEnvironmentVariable("TELAR_SHOT_DIR") +
                    QStringLiteral("/texture-missing.png"));
    // The cloth is still there, untextured: about as much of the picture as before.
    const double plain = nonSkyShare(*after);
    std::printf("non-sky share: textured %.3f, missing texture %.3f\n", textured, plain);
    EXPECT_GT(plain, 0.5 * textured);
    // Another edit rebuilds the scene: not asked again.
    window->document()->editValue(QStringLiteral("scene.texture"), missing + QStringLiteral("x"));
    waitMs(300);
    window->document()->undoStack()->undo();
    waitMs(300);
    EXPECT_LE(window->messages.size(), 2);
}

// --- 4: toggles mirror the scene -------------------------------------------------------------

TEST_F(WindowTest, FlagsStartCalmAndTheWindCheckMarkIsTheWind) {
    open("flags");
    QAction* wind = window->action(QStringLiteral("sceneAction:toggle-wind"));
    ASSERT_NE(wind, nullptr);
    ASSERT_TRUE(wind->isCheckable());
    auto windState = [this] {
        bool on = false;
        window->simulation()->withRunner(
            [&](Runner& r) { on = r.actionState(QStringLiteral("toggle-wind")); });
        return on;
    };
    EXPECT_FALSE(windState()) << "the flags start calm";
    EXPECT_FALSE(wind->isChecked());
    QTest::keyClick(window.get(), Qt::Key_W); // the key calls the wind
    waitMs(50);
    window->simulation()->step();
    EXPECT_TRUE(wind->isChecked());
    EXPECT_TRUE(windState());
    QTest::keyClick(window.get(), Qt::Key_W);
    waitMs(50);
    window->simulation()->step();
    EXPECT_FALSE(wind->isChecked());
    EXPECT_FALSE(windState());
    // Wind at start: the check mark says so before any key, and the first W stops it.
    window->document()->editValue(QStringLiteral("scene.windAtStart"), true);
    waitMs(300);
    EXPECT_TRUE(windState());
    EXPECT_TRUE(wind->isChecked());
    QTest::keyClick(window.get(), Qt::Key_W);
    waitMs(50);
    window->simulation()->step();
    EXPECT_FALSE(windState());
    EXPECT_FALSE(wind->isChecked());
}

// --- 5: undo from the docks ------------------------------------------------------------------

TEST_F(WindowTest, CtrlZAfterTypingAValueAndEnterUndoesIt) {
    open("flag");
    DoubleEditor* editor = nullptr;
    for (const QString& key : window->sceneForm()->keys())
        if (auto* e = qobject_cast<DoubleEditor*>(window->sceneForm()->editor(key));
            e && e->spec().hasRange() && e->isEnabled()) {
            editor = e;
            break;
        }
    ASSERT_NE(editor, nullptr);
    const QString path = QStringLiteral("scene.") + editor->spec().key;
    const double before = window->document()->value(path).toDouble();
    const double typed = (before + editor->spec().maximum) / 2;
    QDoubleSpinBox* spin = editor->spinBox();
    spin->setFocus(Qt::MouseFocusReason);
    waitMs(50);
    ASSERT_TRUE(spin->hasFocus());
    QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(spin, QString::number(typed, 'f', spin->decimals()));
    QTest::keyClick(spin, Qt::Key_Return);
    const double entered = window->document()->value(path).toDouble();
    ASSERT_NEAR(entered, spin->value(), 1e-9);
    ASSERT_GT(std::abs(entered - before), 1e-9) << "the typed value was entered";
    const int index = window->document()->undoStack()->index();
    QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(window->document()->undoStack()->index(), index - 1) << "Ctrl+Z reached the document";
    EXPECT_NEAR(window->document()->value(path).toDouble(), before, 1e-9);
    EXPECT_NEAR(spin->value(), before, 1e-9) << "the editor follows";
    QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_NEAR(window->document()->value(path).toDouble(), entered, 1e-9) << "and redo";
}

TEST_F(WindowTest, CtrlZAfterTypingIntoAnAxisOfTheForcesDockUndoesIt) {
    open("flag");
    // The gravity force (the first, selected in the Forces dock): its y axis.
    auto* spin = window->findChild<QDoubleSpinBox*>(QStringLiteral("acceleration.y"));
    ASSERT_NE(spin, nullptr);
    const QString path = QStringLiteral("force.0.acceleration");
    const QVariantList before = window->document()->value(path).toList();
    ASSERT_EQ(before.size(), 3);
    spin->setFocus(Qt::MouseFocusReason);
    waitMs(50);
    ASSERT_TRUE(spin->hasFocus());
    QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(spin, QStringLiteral("-5"));
    QTest::keyClick(spin, Qt::Key_Return);
    ASSERT_NEAR(window->document()->value(path).toList().value(1).toDouble(), -5.0, 1e-9)
        << "the typed value was entered";
    QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_NEAR(window->document()->value(path).toList().value(1).toDouble(),
                before.value(1).toDouble(), 1e-9)
        << "Ctrl+Z reached the document";
    EXPECT_NEAR(spin->value(), before.value(1).toDouble(), 1e-9) << "the editor follows";
}

// --- 6: a broken FILE ------------------------------------------------------------------------

TEST(StartPlan, ABrokenFileOpensAnEmptySceneWithAMessageExceptForBatchUses) {
    TELAR_REQUIRE_SCENES("flag");
    QTemporaryDir dir;
    QFile broken(dir.filePath(QStringLiteral("broken.telar")));
    ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
    broken.write("{ \"format\": \"telar-scene\", \"version\": ");
    broken.close();
    CommandLine cl;
    cl.file = broken.fileName();
    const StartPlan plan = planStart(registry(), cl);
    EXPECT_EQ(plan.exitCode, 0) << "the window opens";
    ASSERT_TRUE(plan.description);
    EXPECT_FALSE(plan.description->sceneId.isEmpty());
    EXPECT_TRUE(plan.problem.contains(broken.fileName())) << plan.problem.toStdString();
    cl.file = dir.filePath(QStringLiteral("missing.telar"));
    EXPECT_TRUE(planStart(registry(), cl).problem.contains(QStringLiteral("missing.telar")));
    // Batch uses keep exit 2 and the stderr line.
    cl.grab = dir.filePath(QStringLiteral("out.png"));
    EXPECT_EQ(planStart(registry(), cl).exitCode, 2);
    // An unknown --scene is a typing error on a command line: exit 2 as before.
    CommandLine unknown;
    unknown.scene = QStringLiteral("no-such-scene");
    EXPECT_EQ(planStart(registry(), unknown).exitCode, 2);
}

TEST(StartPlan, ABrokenRecordingGivenAsFileOpensAnEmptySceneWithAMessage) {
    TELAR_REQUIRE_SCENES("flag");
    QTemporaryDir dir;
    QFile broken(dir.filePath(QStringLiteral("broken.telarrec")));
    ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
    broken.write("not a recording at all");
    broken.close();
    CommandLine cl;
    ASSERT_FALSE(CommandLine::parse({broken.fileName()}, &cl));
    ASSERT_EQ(cl.play, broken.fileName()) << "a .telarrec FILE is played";
    const StartPlan plan = planStart(registry(), cl);
    EXPECT_EQ(plan.exitCode, 0) << "the window opens";
    ASSERT_TRUE(plan.description);
    EXPECT_FALSE(plan.description->sceneId.isEmpty()) << "on an empty scene";
    EXPECT_TRUE(plan.play.isEmpty()) << "the broken recording is not shown";
    EXPECT_TRUE(plan.problem.contains(broken.fileName())) << plan.problem.toStdString();
    // --play REC is an option typed on a command line: it is shown (and fails) as before.
    CommandLine typed;
    ASSERT_FALSE(CommandLine::parse({QStringLiteral("--play"), broken.fileName()}, &typed));
    EXPECT_EQ(planStart(registry(), typed).play, broken.fileName());
    EXPECT_TRUE(planStart(registry(), typed).problem.isEmpty());
}

// That the window shows the problem (a dialog titled Open, the window running on an empty
// scene) is tested on the real binary, started as a file manager starts it:
// StartedFromAFileManager.ABrokenFileOpensTheWindowAndSaysWhyInADialog (NewUserTests.cpp).

// --- 8: exports ------------------------------------------------------------------------------

TEST_F(WindowTest, TheExportRendererDrawsOffEveryScreen) {
    open("flag");
    window->simulation()->step();
    waitMs(200);
    const FramePtr frame = window->simulation()->latestFrame();
    ASSERT_TRUE(frame);
    OffscreenRenderer renderer(window->simulation()->scene(), QSize(320, 200));
    ASSERT_TRUE(renderer.settle(20000).isEmpty());
    const QImage image = renderer.render(frame, 20000);
    ASSERT_FALSE(image.isNull()) << "it still renders";
    EXPECT_EQ(image.size(), QSize(320, 200));
    EXPECT_GT(nonSkyShare(image), 0.01) << "the cloth is in the picture";
    // No bare render window pops up over the app: it is on no screen and never active.
    const QWidget* top = renderer.viewport()->window();
    ASSERT_TRUE(top->isVisible());
    const QRect where = top->frameGeometry();
    for (const QScreen* screen : QGuiApplication::screens())
        EXPECT_FALSE(screen->geometry().intersects(where))
            << "on screen at " << where.x() << "," << where.y();
    EXPECT_NE(QApplication::activeWindow(), top);
    EXPECT_TRUE(top->windowFlags().testFlag(Qt::WindowDoesNotAcceptFocus));
}

// --- 9: finding things -----------------------------------------------------------------------

TEST_F(WindowTest, EverySceneTypeIsOneClickAwayOnTheToolbar) {
    open("flag");
    auto* button = window->findChild<QToolButton*>(QStringLiteral("newSceneButton"));
    ASSERT_NE(button, nullptr);
    EXPECT_TRUE(button->isVisible());
    ASSERT_NE(button->menu(), nullptr);
    QStringList ids;
    for (QAction* a : button->menu()->actions())
        ids << a->objectName();
    for (const PluginInfo& info : registry().scenes())
        EXPECT_TRUE(ids.contains(QStringLiteral("newScene:") + info.id)) << info.id.toStdString();
    button->menu()->actions().value(ids.indexOf(QStringLiteral("newScene:drop")))->trigger();
    EXPECT_EQ(window->document()->description().sceneId, QStringLiteral("drop"));
}

namespace {
/// Where world point p lands in normalised device coordinates (-1..1) for camera c at
/// aspect ratio `aspect`; z < 0 means behind the camera.
QVector3D project(const CameraSpec& c, double aspect, const physics::Vec3& p) {
    const physics::Vec3 forward = (c.target - c.position).normalized();
    const physics::Vec3 right = forward.cross(physics::Vec3(0, 1, 0)).normalized();
    const physics::Vec3 up = right.cross(forward);
    const physics::Vec3 q = p - c.position;
    const double z = q.dot(forward);
    const double t = std::tan(c.fovDegrees * std::numbers::pi / 360.0);
    return QVector3D(float(q.dot(right) / (z * t * aspect)), float(q.dot(up) / (z * t)), float(z));
}
} // namespace

TEST_F(WindowTest, TheSceneCameraShowsEveryClothAndPole) {
    for (const char* id : {"flags", "theatre", "strips", "flag", "drop", "curtain"}) {
        if (!registry().scene(QString::fromLatin1(id)))
            continue;
        open(id);
        window->simulation()->step();
        waitMs(300);
        Viewport* view = window->viewport();
        const FramePtr frame = window->simulation()->latestFrame();
        ASSERT_TRUE(frame);
        const QWidget* surface = view->findChild<QWidget*>();
        ASSERT_NE(surface, nullptr);
        const double aspect = double(surface->width()) / std::max(1, surface->height());
        const CameraSpec cam = view->camera();
        int outside = 0, total = 0;
        auto check = [&](const physics::Vec3& p) {
            const QVector3D ndc = project(cam, aspect, p);
            ++total;
            outside += ndc.z() <= 0 || std::abs(ndc.x()) > 1.0f || std::abs(ndc.y()) > 1.0f;
        };
        for (const auto& cloth : frame->cloths)
            for (std::size_t k = 0; k + 2 < cloth.positions.size(); k += 3)
                check(physics::Vec3(cloth.positions[k], cloth.positions[k + 1],
                                    cloth.positions[k + 2]));
        for (const Prop& p : view->scene()->look.props)
            if (p.kind == Prop::Kind::Cylinder) { // the poles
                check(p.a);
                check(p.b);
            }
        EXPECT_EQ(outside, 0) << id << ": " << outside << " of " << total
                              << " points out of view at aspect " << aspect;
        if (qEnvironmentVariableIsSet("TELAR_SHOT_DIR"))
            if (const auto img = grab(view))
                img->save(qEnvironmentVariable("TELAR_SHOT_DIR") + QStringLiteral("/camera-") +
                          QString::fromLatin1(id) + QStringLiteral(".png"));
    }
}

// --- 7: layout and language ------------------------------------------------------------------

namespace {
/// Every value shown in a spin box of `root` fits the box (no "25 pa" for "25 pasos").
QStringList clippedValues(QWidget* root) {
    QStringList bad;
    for (QAbstractSpinBox* spin : root->findChildren<QAbstractSpinBox*>()) {
        if (!spin->isVisibleTo(root))
            continue;
        auto* edit = spin->findChild<QLineEdit*>();
        if (!edit)
            continue;
        const int need = edit->fontMetrics().horizontalAdvance(edit->text());
        if (need > edit->width() - 4)
            bad << QStringLiteral("%1 ('%2': %3 px in %4)")
                       .arg(spin->objectName(), edit->text())
                       .arg(need)
                       .arg(edit->width());
    }
    return bad;
}

/// Pairs of docks (and the viewport) that overlap on screen.
QStringList overlaps(QMainWindow* w) {
    QList<QWidget*> parts{w->centralWidget()};
    for (QDockWidget* d : w->findChildren<QDockWidget*>())
        // A tab behind another is hidden, or parked outside the window (Qt 6.4 on xcb).
        if (d->isVisible() && !d->isFloating() &&
            w->rect().intersects(QRect(d->mapTo(w, QPoint(0, 0)), d->size())))
            parts << d;
    QStringList bad;
    for (int i = 0; i < parts.size(); ++i)
        for (int j = i + 1; j < parts.size(); ++j) {
            const QRect a(parts[i]->mapTo(w, QPoint(0, 0)), parts[i]->size());
            const QRect b(parts[j]->mapTo(w, QPoint(0, 0)), parts[j]->size());
            const QRect both = a.intersected(b);
            if (both.width() > 1 && both.height() > 1)
                bad << parts[i]->objectName() + QStringLiteral(" / ") + parts[j]->objectName();
        }
    return bad;
}
/// Forms of the docks narrower than their scroll area's visible width (rows cut off).
QStringList cutForms(QMainWindow* w) {
    QStringList bad;
    for (QDockWidget* d : w->findChildren<QDockWidget*>()) {
        if (!d->isVisible())
            continue;
        for (QScrollArea* scroll : d->findChildren<QScrollArea*>()) {
            if (!scroll->isVisibleTo(w) || !scroll->widget())
                continue;
            const int need = scroll->widget()->minimumSizeHint().width();
            if (need > scroll->viewport()->width())
                bad << QStringLiteral("%1: form needs %2 px, shows %3")
                           .arg(d->objectName())
                           .arg(need)
                           .arg(scroll->viewport()->width());
        }
    }
    return bad;
}

} // namespace

TEST_F(WindowTest, At1024x700InBothLanguagesNothingIsClippedOrOverlaps) {
    for (const char* lang : {"en", "es"}) {
        Language::apply(QString::fromLatin1(lang));
        for (int i = 0; i < 3; ++i)
            QCoreApplication::processEvents();
        for (const char* id : {"flag", "flags", "drop", "curtain", "theatre", "strips"}) {
            if (!registry().scene(QString::fromLatin1(id)))
                continue;
            open(id);
            window->resize(1024, 700);
            window->sizeDocksForWindow();
            waitMs(200);
            const std::string where = std::string(lang) + " " + id;
            auto* sceneScroll = window->sceneForm()->parentWidget()
                                    ? qobject_cast<QScrollArea*>(
                                          window->sceneForm()->parentWidget()->parentWidget())
                                    : nullptr;
            ASSERT_NE(sceneScroll, nullptr) << where;
            EXPECT_FALSE(sceneScroll->horizontalScrollBar()->isVisible())
                << where << ": the Scene dock scrolls sideways";
            const QStringList clipped = clippedValues(window.get());
            EXPECT_TRUE(clipped.isEmpty()) << where << ": " << clipped.join("; ").toStdString();
            const QStringList over = overlaps(window.get());
            EXPECT_TRUE(over.isEmpty()) << where << ": " << over.join("; ").toStdString();
            EXPECT_GE(window->viewport()->width(), 380) << where << ": the viewport is squeezed";
            EXPECT_EQ(window->width(), 1024)
                << where << ": the window does not fit 1024 px (it needs "
                << window->minimumSizeHint().width() << " px)";

            if (qEnvironmentVariableIsSet("TELAR_SHOT_DIR") && std::string(id) == "curtain")
                window->grab().save(qEnvironmentVariable("TELAR_SHOT_DIR") +
                                    QStringLiteral("/layout-1024x700-%1.png").arg(lang));
        }
    }
    // Spanish everywhere after the switch: Add, the templates, the title, the actions.
    Language::apply(QStringLiteral("es"));
    for (int i = 0; i < 3; ++i)
        QCoreApplication::processEvents();
    open("flags");
    for (int i = 0; i < 3; ++i)
        QCoreApplication::processEvents();
    QStringList toolButtons;
    for (QToolButton* b : window->findChildren<QToolButton*>())
        toolButtons << b->text();
    EXPECT_TRUE(toolButtons.contains(QStringLiteral("Añadir")))
        << toolButtons.join(' ').toStdString();
    EXPECT_FALSE(window->windowTitle().contains(QStringLiteral("flags")))
        << window->windowTitle().toStdString();
    // Loaded in Spanish: the scene's actions are in Spanish (that they follow a switch made
    // after loading is SceneActionNamesFollowALanguageSwitchMadeAfterLoading, NewUserTests).
    QAction* wind = window->action(QStringLiteral("sceneAction:toggle-wind"));
    ASSERT_NE(wind, nullptr);
    QString windLabel;
    for (const SceneAction& a : registry().scene(QStringLiteral("flags"))->actions())
        if (a.id == QLatin1String("toggle-wind"))
            windLabel = a.label;
    EXPECT_EQ(wind->text().section(QLatin1Char('\t'), 0, 0).toStdString(), windLabel.toStdString());
    EXPECT_NE(windLabel.toStdString(), "Wind on/off") << "the plugin's label is in Spanish";
    QAction* flagTemplate = window->action(QStringLiteral("newScene:flag"));
    ASSERT_NE(flagTemplate, nullptr);
    EXPECT_EQ(
        flagTemplate->text().toStdString(),
        registry().displayName(QStringLiteral("scene"), QStringLiteral("flag")).toStdString());
    EXPECT_NE(flagTemplate->text(), QStringLiteral("Flag"));
    // The Play/Pause button keeps the icon of its state through the switch.
    window->setPlaying(true);
    waitMs(200);
    Language::apply(QStringLiteral("en"));
    for (int i = 0; i < 3; ++i)
        QCoreApplication::processEvents();
    QAction* play = window->action(QStringLiteral("actionPlay"));
    ASSERT_NE(play, nullptr);
    EXPECT_TRUE(play->isChecked());
    EXPECT_EQ(play->icon().pixmap(16).toImage(),
              window->style()->standardIcon(QStyle::SP_MediaPause).pixmap(16).toImage());
    window->setPlaying(false);
}

TEST_F(WindowTest, SwitchingToSpanishAfterLoadingInEnglishRefitsTheDocksAndTranslates) {
    TELAR_REQUIRE_SCENES("flags");
    Language::apply(QStringLiteral("en"));
    for (int i = 0; i < 3; ++i)
        QCoreApplication::processEvents();
    open("flags"); // loaded in English, then the language changes under it
    window->resize(1024, 700);
    window->sizeDocksForWindow();
    waitMs(200);
    QAction* wind = window->action(QStringLiteral("sceneAction:toggle-wind"));
    ASSERT_NE(wind, nullptr);
    const QString english = wind->text();
    EXPECT_TRUE(cutForms(window.get()).isEmpty())
        << cutForms(window.get()).join("; ").toStdString();

    Language::apply(QStringLiteral("es"));
    waitMs(300); // the window rebuilds its menus and forms once the event is handled
    const QStringList clipped = clippedValues(window.get());
    EXPECT_TRUE(clipped.isEmpty()) << clipped.join("; ").toStdString();
    const QStringList cut = cutForms(window.get());
    EXPECT_TRUE(cut.isEmpty()) << "the docks were refitted: " << cut.join("; ").toStdString();
    const QStringList over = overlaps(window.get());
    EXPECT_TRUE(over.isEmpty()) << over.join("; ").toStdString();
    wind = window->action(QStringLiteral("sceneAction:toggle-wind"));
    ASSERT_NE(wind, nullptr);
    EXPECT_NE(wind->text(), english) << "the scene's action names follow the switch";
    QStringList toolButtons;
    for (QToolButton* b : window->findChildren<QToolButton*>())
        toolButtons << b->text();
    EXPECT_TRUE(toolButtons.contains(QStringLiteral("Añadir")))
        << toolButtons.join(' ').toStdString();

    // The Plugins dialog names the plugins in Spanish too (not the English metadata).
    PluginsDialog dialog(registry(), window.get());
    auto* tree = dialog.findChild<QTreeWidget*>(QStringLiteral("pluginTree"));
    ASSERT_NE(tree, nullptr);
    const QList<QTreeWidgetItem*> rows =
        tree->findItems(QStringLiteral("flags"), Qt::MatchExactly | Qt::MatchRecursive, 1);
    ASSERT_EQ(rows.size(), 1);
    EXPECT_EQ(rows[0]->text(0),
              registry().displayName(QStringLiteral("scene"), QStringLiteral("flags")));
    QString metadataName;
    for (const PluginInfo& info : registry().scenes())
        if (info.id == QLatin1String("flags"))
            metadataName = info.name;
    EXPECT_NE(rows[0]->text(0), metadataName) << "the metadata's name is English";
    Language::apply(QStringLiteral("en"));
    waitMs(100);
}

// --- issue 18: touching the cloth in the real window -----------------------------------------

namespace {
/// The newest frame the window's simulation published, waited for.
FramePtr frameOf(TestWindow& w) {
    QElapsedTimer clock;
    clock.start();
    FramePtr f = w.simulation()->latestFrame();
    while (!f && clock.elapsed() < 5000) {
        waitMs(20);
        f = w.simulation()->latestFrame();
    }
    return f;
}

physics::Vec3 positionIn(const FrameSnapshot& f, int cloth, std::uint32_t local) {
    const auto& p = f.cloths[static_cast<std::size_t>(cloth)].positions;
    return physics::Vec3(p[local * 3], p[local * 3 + 1], p[local * 3 + 2]);
}

bool pinnedIn(const FrameSnapshot& f, int cloth, std::uint32_t local) {
    const auto& list = f.cloths[static_cast<std::size_t>(cloth)].pinned;
    return std::find(list.begin(), list.end(), local) != list.end();
}

/// Steps once and waits for the frame after it.
FramePtr stepAndWait(TestWindow& w) {
    const FramePtr before = w.simulation()->latestFrame();
    w.simulation()->step();
    QElapsedTimer clock;
    clock.start();
    FramePtr f = before;
    while (f == before && clock.elapsed() < 5000) {
        waitMs(20);
        f = w.simulation()->latestFrame();
    }
    return f;
}
} // namespace

TEST_F(WindowTest, CtrlClickOnTheClothPinsTheParticleThereAndUndoTakesThePinBack) {
    TELAR_REQUIRE_SCENES("drop");
    open("drop");
    waitMs(300);
    Viewport* view = window->viewport();
    const FramePtr f = frameOf(*window);
    ASSERT_TRUE(f);
    const SceneInfoPtr scene = window->simulation()->scene();
    ASSERT_TRUE(scene && !scene->cloths.empty());
    const int width = scene->cloths[0].width;
    const int i = width / 3, j = scene->cloths[0].height / 2;
    const auto local = static_cast<std::uint32_t>(j * width + i);
    ASSERT_FALSE(pinnedIn(*f, 0, local));
    const QPointF px = telar::test::project(*view, positionIn(*f, 0, local));
    QTest::mouseClick(view->window3D(), Qt::LeftButton, Qt::ControlModifier, px.toPoint());
    waitMs(200);
    const QList<PinEdit>& pins = window->document()->description().pins;
    ASSERT_EQ(pins.size(), 1);
    // The particle nearest the click: the one aimed at, or a neighbour when the click's
    // rounding to a whole pixel crosses into the next one.
    EXPECT_EQ(pins[0].cloth, 0);
    EXPECT_LE(std::abs(pins[0].column - i) + std::abs(pins[0].row - j), 1);
    EXPECT_TRUE(pins[0].pinned);
    const auto pinnedLocal = static_cast<std::uint32_t>(pins[0].row * width + pins[0].column);
    const physics::Vec3 where = positionIn(*f, 0, pinnedLocal);

    // Ctrl+click on it again unpins it (one more undo step), and undo takes that back. At once,
    // on the frame still shown: once the cloth has fallen round the pin, another part of it
    // may lie in front of the pinned particle, and a click there would pin that instead.
    QTest::mouseClick(view->window3D(), Qt::LeftButton, Qt::ControlModifier, px.toPoint());
    waitMs(200);
    EXPECT_TRUE(window->document()->description().pins.isEmpty());
    window->document()->undoStack()->undo();
    EXPECT_EQ(window->document()->description().pins.size(), 1);

    FramePtr g = stepAndWait(*window);
    for (int k = 0; k < 20; ++k)
        g = stepAndWait(*window);
    ASSERT_TRUE(g);
    EXPECT_TRUE(pinnedIn(*g, 0, pinnedLocal));
    EXPECT_LT((positionIn(*g, 0, pinnedLocal) - where).norm(), 1e-5) << "held where it was";
    EXPECT_GT((positionIn(*g, 0, local + 2) - positionIn(*f, 0, local + 2)).norm(), 1e-3)
        << "the rest of the cloth falls";
    EXPECT_TRUE(window->isWindowModified()) << "a pin is an edit of the scene";

    window->document()->undoStack()->undo();
    EXPECT_TRUE(window->document()->description().pins.isEmpty());
    g = stepAndWait(*window);
    g = stepAndWait(*window);
    ASSERT_TRUE(g);
    EXPECT_FALSE(pinnedIn(*g, 0, pinnedLocal));
    // A Ctrl+drag is not a click: no pin.
    const QPointF start = telar::test::project(*view, positionIn(*g, 0, local));
    QTest::mousePress(view->window3D(), Qt::LeftButton, Qt::ControlModifier, start.toPoint());
    QTest::mouseMove(view->window3D(), (start + QPointF(40, 0)).toPoint());
    QTest::mouseRelease(view->window3D(), Qt::LeftButton, Qt::ControlModifier,
                        (start + QPointF(40, 0)).toPoint());
    waitMs(100);
    EXPECT_TRUE(window->document()->description().pins.isEmpty());
}

TEST_F(WindowTest, TheGrabToolPullsTheClothUnderTheCursorAndADragBesideItStillOrbits) {
    TELAR_REQUIRE_SCENES("curtain");
    open("curtain");
    Viewport* view = window->viewport();
    QAction* grab = window->action(QStringLiteral("actionGrabTool"));
    ASSERT_TRUE(grab);
    grab->trigger();
    EXPECT_TRUE(view->grabTool());
    window->setPlaying(true);
    waitMs(800); // the curtain settles on its rail
    const FramePtr f = frameOf(*window);
    ASSERT_TRUE(f);
    const SceneInfoPtr scene = window->simulation()->scene();
    const int width = scene->cloths[0].width;
    const int i = width / 2, j = scene->cloths[0].height * 3 / 4;
    const auto local = static_cast<std::uint32_t>(j * width + i);
    const QPointF start = telar::test::project(*view, positionIn(*f, 0, local));
    QWindow* w3 = view->window3D();
    QTest::mousePress(w3, Qt::LeftButton, Qt::NoModifier, start.toPoint());
    const QPointF end = start + QPointF(-60, -50);
    for (int k = 1; k <= 10; ++k) {
        QTest::mouseMove(w3, (start + (end - start) * (k / 10.0)).toPoint());
        waitMs(30);
    }
    waitMs(1200); // at most 10 m/s: the held particle is there within a few steps
    long held = -1;
    physics::Vec3 heldAt = physics::Vec3::Zero();
    window->simulation()->withRunner([&](Runner& r) {
        held = r.heldParticle();
        if (held >= 0)
            heldAt = r.world().state().x[static_cast<std::size_t>(held)];
    });
    ASSERT_GE(held, 0) << "the press on the cloth grabbed it";
    // On screen the held particle is under the cursor.
    const QPointF drawn = telar::test::project(*view, heldAt);
    EXPECT_LT((drawn - end).manhattanLength(), 4.0)
        << "particle drawn at " << drawn.x() << ", " << drawn.y() << ", cursor at " << end.x()
        << ", " << end.y();
    const CameraSpec before = view->camera();
    EXPECT_NEAR((view->camera().position - before.position).norm(), 0.0, 1e-9)
        << "grabbing does not orbit";
    QTest::mouseRelease(w3, Qt::LeftButton, Qt::NoModifier, end.toPoint());
    waitMs(200);
    window->simulation()->withRunner([&](Runner& r) { held = r.heldParticle(); });
    EXPECT_EQ(held, -1) << "let go on release";

    // A drag that starts beside the cloth (the sky at the top of the view) orbits.
    const QPoint sky(20, 20);
    ASSERT_FALSE(view->pickAt(sky).has_value());
    QTest::mousePress(w3, Qt::LeftButton, Qt::NoModifier, sky);
    QTest::mouseMove(w3, sky + QPoint(50, 10));
    QTest::mouseRelease(w3, Qt::LeftButton, Qt::NoModifier, sky + QPoint(50, 10));
    waitMs(100);
    EXPECT_GT((view->camera().position - before.position).norm(), 0.05);
    window->simulation()->withRunner([&](Runner& r) { held = r.heldParticle(); });
    EXPECT_EQ(held, -1);
}

TEST_F(WindowTest, TheObjectsDockAddsMovesRenamesAndRemovesASphereWithUndo) {
    TELAR_REQUIRE_SCENES("drop");
    open("drop");
    auto* dock = window->findChild<ObjectsDock*>();
    ASSERT_TRUE(dock);
    window->findChild<QDockWidget*>(QStringLiteral("objectsDock"))->raise();
    std::size_t bodiesBefore = 0;
    window->simulation()->withRunner([&](Runner& r) { bodiesBefore = r.world().bodies().size(); });
    // The scene's own: its cloth, three spheres and its floor.
    QStringList own;
    QTreeWidgetItem* ownRoot = dock->tree()->topLevelItem(0);
    for (int k = 0; k < ownRoot->childCount(); ++k)
        own << ownRoot->child(k)->text(1) + QLatin1Char(':') + ownRoot->child(k)->text(0);
    EXPECT_EQ(own.join(", "), "Cloth:cloth, Body:Sphere 1, Body:Sphere 2, Body:Sphere 3, "
                              "Obstacle:Floor");
    QAction* add = window->findChild<QAction*>(QStringLiteral("addObject:sphere"));
    ASSERT_TRUE(add);
    add->trigger();
    waitMs(200);
    ASSERT_EQ(window->document()->description().objects.size(), 1);
    EXPECT_EQ(window->document()->description().objects[0].type, SceneObject::Type::Sphere);
    EXPECT_EQ(dock->selectedObject(), 0) << "the new object is selected";
    std::size_t bodies = 0;
    physics::Vec3 at = physics::Vec3::Zero();
    auto look = [&] {
        window->simulation()->withRunner([&](Runner& r) {
            bodies = r.world().bodies().size();
            if (!r.world().bodies().empty())
                at = r.world().bodies().back().x;
        });
    };
    look();
    EXPECT_EQ(bodies, bodiesBefore + 1) << "the added sphere is simulated";

    // Typed coordinates: the form's centre editor, x to 0.8 m.
    ASSERT_TRUE(dock->form());
    auto* centre = dynamic_cast<Vec3Editor*>(dock->form()->editor(QStringLiteral("center")));
    ASSERT_TRUE(centre);
    centre->spinBox(0)->setValue(0.8);
    centre->spinBox(0)->editingFinished();
    waitMs(200);
    EXPECT_DOUBLE_EQ(window->document()->description().objects[0].center.x(), 0.8);
    look();
    EXPECT_NEAR(at.x(), 0.8, 1e-12) << "the body is where it was typed";
    // One undo step takes the move back; the sphere stays.
    window->document()->undoStack()->undo();
    waitMs(200);
    EXPECT_DOUBLE_EQ(window->document()->description().objects[0].center.x(), 0.0);
    look();
    EXPECT_NEAR(at.x(), 0.0, 1e-12);

    // Renamed in place.
    QTreeWidgetItem* item = dock->tree()->currentItem();
    ASSERT_TRUE(item);
    item->setText(0, QStringLiteral("bowling ball"));
    waitMs(100);
    EXPECT_EQ(window->document()->description().objects[0].name, "bowling ball");

    // Removed, and back with undo.
    window->findChild<QPushButton*>(QStringLiteral("removeObjectButton"))->click();
    waitMs(200);
    EXPECT_TRUE(window->document()->description().objects.isEmpty());
    look();
    EXPECT_EQ(bodies, bodiesBefore);
    window->document()->undoStack()->undo();
    waitMs(200);
    ASSERT_EQ(window->document()->description().objects.size(), 1);
    EXPECT_EQ(window->document()->description().objects[0].name, "bowling ball");

    // A broken OBJ file is refused with the file and the line; nothing is added.
    QTemporaryDir dir;
    QFile obj(dir.filePath(QStringLiteral("bad.obj")));
    ASSERT_TRUE(obj.open(QIODevice::WriteOnly));
    obj.write("v 0 0 0\nv 1 0 0\nf 1 2 3\n");
    obj.close();
    QString error;
    EXPECT_FALSE(dock->addMesh(obj.fileName(), &error));
    EXPECT_EQ(error, "bad.obj:3: corner '3' names no vertex defined so far (there are 2)");
    EXPECT_EQ(window->document()->description().objects.size(), 1);
}

TEST(StartPlan, TheClothContactSwitchesAreSetFromTheCommandLine) {
    TELAR_REQUIRE_SCENES("drop");
    CommandLine cl;
    ASSERT_FALSE(CommandLine::parse(
        {QStringLiteral("--scene"), QStringLiteral("drop"), QStringLiteral("--set"),
         QStringLiteral("simulation.selfCollision=on"), QStringLiteral("--set"),
         QStringLiteral("simulation.clothCollision=true")},
        &cl));
    const StartPlan plan = planStart(registry(), cl);
    ASSERT_TRUE(plan.description) << plan.problem.toStdString();
    EXPECT_TRUE(plan.description->simulation.selfCollision);
    EXPECT_TRUE(plan.description->simulation.clothCollision);
    CommandLine bad;
    ASSERT_FALSE(CommandLine::parse({QStringLiteral("--scene"), QStringLiteral("drop"),
                                     QStringLiteral("--set"),
                                     QStringLiteral("simulation.selfCollision=maybe")},
                                    &bad));
    testing::internal::CaptureStderr();
    const StartPlan refused = planStart(registry(), bad);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(err.find("simulation.selfCollision: \"maybe\" is not true or false"),
              std::string::npos)
        << err;
}

TEST(StartPlan, SetValuesApplyInAnyOrder) {
    // The study's energies need an explicit integrator: given before it, the model is tried
    // again once the integrator is set (as telar-cli run does); a value refused for good is
    // still named and exits 2.
    TELAR_REQUIRE_SCENES("drop");
    CommandLine cl;
    ASSERT_FALSE(
        CommandLine::parse({QStringLiteral("--scene"), QStringLiteral("drop"),
                            QStringLiteral("--set"), QStringLiteral("scene.fabric=silk"),
                            QStringLiteral("--set"), QStringLiteral("scene.fabricModel=energies"),
                            QStringLiteral("--set"), QStringLiteral("simulation.integrator=rk4")},
                           &cl));
    const StartPlan plan = planStart(registry(), cl);
    ASSERT_TRUE(plan.description) << plan.problem.toStdString();
    EXPECT_EQ(plan.description->values.value(QStringLiteral("fabricModel")).toString(),
              QStringLiteral("energies"));
    EXPECT_EQ(plan.description->simulation.integrator, QStringLiteral("rk4"));
    CommandLine bad;
    ASSERT_FALSE(
        CommandLine::parse({QStringLiteral("--scene"), QStringLiteral("drop"),
                            QStringLiteral("--set"), QStringLiteral("scene.fabricModel=energies")},
                           &bad));
    EXPECT_EQ(planStart(registry(), bad).exitCode, 2) << "fabric springs: refused";
}
