// What the user does by hand (scene/Authoring.h, runner/ManualInput): pins from the
// description and live, drags that every integrator honours, their checks against the built
// scene, their scene-file round trip, and recordings that keep drags and replay them.
#include "TestSupport.h"

#include "physics/Integrator.h"
#include "physics/World.h"
#include "plugin/PluginRegistry.h"
#include "recording/RecordingReader.h"
#include "recording/RunRecorder.h"
#include "runner/RunScene.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QBuffer>

#include <gtest/gtest.h>

using namespace telar;
using telar::physics::Vec3;
using telar::test::testRegistry;

namespace {

/// The test cloth (6 × 5 particles, its row 0 pinned by the scene at y = 2 m, the rows below
/// free) with `integrator`, gravity on.
SceneDescription cloth(const QString& integrator = QStringLiteral("symplectic")) {
    Result<SceneDescription> d = makeDefaultDescription(testRegistry(), "test-cloth");
    EXPECT_TRUE(d.ok());
    d->simulation.integrator = integrator;
    return *d;
}

Vec3 at(const Runner& r, int i, int j) {
    const physics::Cloth& c = r.world().cloths()[0];
    return r.world().state().x[c.global(i, j)];
}

/// The bottom row (free): the highest j.
int bottomRow(const Runner& r) {
    return r.world().cloths()[0].height - 1;
}

QString loadError(const SceneDescription& d) {
    Runner r(testRegistry());
    const Status s = r.load(d);
    return s ? QString() : s.error();
}

} // namespace

TEST(ManualInput, APinFromTheDescriptionHoldsItsParticleWhereTheSceneBuiltIt) {
    SceneDescription d = cloth();
    d.pins = {PinEdit{0, 0, 4, true}};
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(d).ok());
    const Vec3 start = at(r, 0, 4);
    r.advanceTo(1.0);
    EXPECT_EQ((at(r, 0, 4) - start).norm(), 0.0);
    // Without the pin the corner sags as the springs below the pinned row stretch.
    Runner free(testRegistry());
    ASSERT_TRUE(free.load(cloth()).ok());
    free.advanceTo(1.0);
    EXPECT_GT((at(free, 0, 4) - start).norm(), 0.004);
}

TEST(ManualInput, ClearingASceneOwnPinLetsThatParticleFallWithItsShareOfMass) {
    SceneDescription d = cloth();
    Runner pinned(testRegistry());
    ASSERT_TRUE(pinned.load(d).ok());
    const int top = 0;
    const double share =
        pinned.world().state().invMass[pinned.world().cloths()[0].global(0, bottomRow(pinned))];
    d.pins = {PinEdit{0, 0, top, false}};
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(d).ok());
    const physics::Index corner = r.world().cloths()[0].global(0, top);
    EXPECT_EQ(r.world().state().invMass[corner], share) << "the mass of an unpinned particle";
    const Vec3 start = at(r, 0, top);
    r.advanceTo(1.0);
    EXPECT_LT(at(r, 0, top).y(), start.y() - 0.005) << "hangs from its neighbours";
    EXPECT_EQ((at(r, 5, top) - at(pinned, 5, top)).norm(), 0.0) << "the other corner stays pinned";
}

TEST(ManualInput, PinsOutsideTheBuiltClothAreRefusedWithTheirPath) {
    SceneDescription d = cloth();
    d.pins = {PinEdit{0, 1, 1, true}, PinEdit{0, 6, 0, true}};
    EXPECT_EQ(loadError(d), "pins[1].column: 6 is outside cloth 0 (columns 0 to 5)");
    d.pins = {PinEdit{0, 0, 5, true}};
    EXPECT_EQ(loadError(d), "pins[0].row: 5 is outside cloth 0 (rows 0 to 4)");
    d.pins = {PinEdit{1, 0, 0, true}};
    EXPECT_EQ(loadError(d), "pins[0].cloth: 1 is not a cloth of the scene (cloths 0 to 0)");
    DragEvent g;
    g.time = 0.5;
    g.column = 9;
    d.pins.clear();
    d.drags = {g};
    EXPECT_EQ(loadError(d), "drags[0].column: 9 is outside cloth 0 (columns 0 to 5)");
}

TEST(ManualInput, APinEditAppliesLiveWithoutRestartingAndUndoingItFreesTheParticle) {
    SceneDescription d = cloth();
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(d).ok());
    r.advanceTo(0.5);
    const double t = r.time();
    SceneDescription pinned = d;
    pinned.pins = {PinEdit{0, 2, 4, true}};
    const Result<EditEffect> e = r.apply(pinned);
    ASSERT_TRUE(e.ok()) << e.error().toStdString();
    EXPECT_EQ(*e, EditEffect::Live);
    EXPECT_EQ(r.time(), t) << "a pin does not restart the scene";
    const Vec3 held = at(r, 2, 4);
    r.advanceTo(1.0);
    EXPECT_EQ((at(r, 2, 4) - held).norm(), 0.0) << "pinned where it was when pinned";
    ASSERT_TRUE(r.apply(d).ok()); // undo
    const double invMass = r.world().state().invMass[r.world().cloths()[0].global(2, 4)];
    EXPECT_GT(invMass, 0.0);
    r.advanceTo(1.5);
    EXPECT_GT((at(r, 2, 4) - held).norm(), 1e-3) << "free again after the undo";
    // A pin outside the cloth, live, is refused and changes nothing.
    SceneDescription bad = d;
    bad.pins = {PinEdit{0, 0, 7, true}};
    const Result<EditEffect> refused = r.apply(bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error(), "pins[0].row: 7 is outside cloth 0 (rows 0 to 4)");
    EXPECT_TRUE(r.description().pins.isEmpty());
}

TEST(ManualInput, AHeldParticleReachesItsTargetInEveryIntegratorAndFallsWhenLetGo) {
    int tried = 0;
    for (const char* id : physics::integratorIds()) {
        SCOPED_TRACE(id);
        Runner plain(testRegistry());
        ASSERT_TRUE(plain.load(cloth(QString::fromLatin1(id))).ok());
        plain.advanceTo(1.2);
        if (!plain.healthy())
            continue; // explicit Euler cannot run this cloth at 5 ms with or without a hand
        ++tried;
        Runner r(testRegistry());
        ASSERT_TRUE(r.load(cloth(QString::fromLatin1(id))).ok());
        r.advanceTo(0.2);
        const Vec3 target = at(r, 3, 4) + Vec3(0.3, 0.1, 0.4);
        ASSERT_TRUE(r.grab(0, 3, 4, target).ok());
        r.advanceTo(0.5);
        EXPECT_TRUE(r.holding());
        EXPECT_LT((at(r, 3, 4) - target).norm(), 1e-6) << "held at the target";
        // The target moves by 4 cm: one step of 5 ms at most kDragSpeed (5 cm) takes it there.
        ASSERT_EQ(r.description().simulation.dt, 0.005);
        const Vec3 moved = target + Vec3(-0.04, 0.0, 0.0);
        ASSERT_TRUE(r.moveGrab(moved).ok());
        r.step();
        EXPECT_LT((at(r, 3, 4) - moved).norm(), 1e-6);
        r.release();
        r.step();
        EXPECT_FALSE(r.holding());
        EXPECT_GT(r.world().state().invMass[r.world().cloths()[0].global(3, 4)], 0.0);
        const double y = at(r, 3, 4).y();
        r.advanceTo(1.2);
        EXPECT_LT(at(r, 3, 4).y(), y - 0.01) << "falls when let go";
        EXPECT_TRUE(r.healthy());
    }
    EXPECT_GE(tried, 5);
}

TEST(ManualInput, AFarTargetIsApproachedAtTheDragSpeed) {
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(cloth(QStringLiteral("xpbd"))).ok());
    const Vec3 start = at(r, 0, 0);
    const Vec3 target = start + Vec3(0.0, 0.0, 5.0);
    ASSERT_TRUE(r.grab(0, 0, 0, target).ok());
    r.step();
    const double dt = r.description().simulation.dt;
    EXPECT_NEAR((at(r, 0, 0) - start).norm(), kDragSpeed * dt, 1e-9);
}

TEST(ManualInput, DraggingAPinMovesThePinAndItStaysWhereItIsLetGo) {
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(cloth()).ok());
    const int top = 0;
    const Vec3 target = at(r, 0, top) + Vec3(-0.2, 0.1, 0.0);
    ASSERT_TRUE(r.grab(0, 0, top, target).ok());
    r.advanceTo(0.3);
    r.release();
    r.advanceTo(1.0);
    EXPECT_LT((at(r, 0, top) - target).norm(), 1e-9);
    EXPECT_EQ(r.world().state().invMass[r.world().cloths()[0].global(0, top)], 0.0);
}

TEST(ManualInput, AGrabOfAParticleNotInTheSceneIsRefused) {
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(cloth()).ok());
    const Status s = r.grab(0, 2, 9, Vec3::Zero());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), "grab.row: 9 is outside cloth 0 (rows 0 to 4)");
    EXPECT_FALSE(r.grab(0, 0, 0, Vec3(0, std::nan(""), 0)).ok());
}

TEST(ManualInput, ScriptedDragsInTheDescriptionDoWhatTheSameLiveDragDoes) {
    const Vec3 target(0.8, 1.0, 0.5);
    Runner live(testRegistry());
    ASSERT_TRUE(live.load(cloth()).ok());
    live.advanceTo(0.25);
    const double grabbedAt = live.time();
    ASSERT_TRUE(live.grab(0, 1, 1, target).ok());
    live.advanceTo(0.5);
    const double releasedAt = live.time();
    live.release();
    live.advanceTo(1.0);

    SceneDescription d = cloth();
    DragEvent g;
    g.time = grabbedAt;
    g.column = 1;
    g.row = 1;
    g.target = target;
    DragEvent off;
    off.kind = DragEvent::Kind::Release;
    off.time = releasedAt;
    d.drags = {g, off};
    Runner scripted(testRegistry());
    ASSERT_TRUE(scripted.load(d).ok());
    scripted.advanceTo(1.0);
    EXPECT_EQ(live.world().state().x, scripted.world().state().x);
    EXPECT_TRUE(scripted.dragLog().empty()) << "the description's own drags are not logged";
    EXPECT_EQ(live.dragLog().size(), 2u);
    // And again after a reset: scripted drags fire again.
    ASSERT_TRUE(scripted.reset().ok());
    scripted.advanceTo(1.0);
    EXPECT_EQ(live.world().state().x, scripted.world().state().x);
}

TEST(ManualInput, PinsAndDragsRoundTripThroughTheSceneFile) {
    SceneDescription d = cloth();
    d.pins = {PinEdit{0, 1, 2, true}, PinEdit{0, 0, 4, false}};
    DragEvent g;
    g.time = 0.25;
    g.column = 3;
    g.row = 1;
    g.target = Vec3(0.125, 1.5, -0.25);
    DragEvent m;
    m.kind = DragEvent::Kind::Move;
    m.time = 0.5;
    m.target = Vec3(0.3, 1.25, 0.1);
    DragEvent off;
    off.kind = DragEvent::Kind::Release;
    off.time = 0.75;
    d.drags = {g, m, off};
    const QByteArray bytes = SceneFile::serialize(d, testRegistry());
    const Result<SceneFile::Contents> back = SceneFile::parse(bytes, "a.telar", testRegistry());
    ASSERT_TRUE(back.ok()) << back.error().toStdString();
    EXPECT_EQ(back->description.pins, d.pins);
    EXPECT_EQ(back->description.drags, d.drags);
    EXPECT_TRUE(back->warnings.isEmpty()) << back->warnings.join('\n').toStdString();
}

TEST(ManualInput, BrokenPinsAndDragsInAFileAreRefusedWithTheirPath) {
    const QByteArray base = SceneFile::serialize(cloth(), testRegistry());
    auto withKey = [&](const char* key, const char* json) {
        QByteArray b = base;
        const qsizetype brace = b.lastIndexOf('}');
        b.insert(brace, QByteArray(",\n\"") + key + "\": " + json + "\n");
        const Result<SceneFile::Contents> r = SceneFile::parse(b, "a.telar", testRegistry());
        return r ? QString() : r.error();
    };
    EXPECT_EQ(withKey("pins", "{}"), "a.telar: pins: an object is not a list");
    EXPECT_EQ(withKey("pins", "[{\"cloth\": 0, \"column\": -1, \"row\": 0}]"),
              "a.telar: pins[0].column: -1 is not a whole number >= 0");
    EXPECT_EQ(withKey("pins", "[{\"cloth\": 0, \"column\": 1.5, \"row\": 0}]"),
              "a.telar: pins[0].column: 1.5 is not a whole number >= 0");
    EXPECT_EQ(withKey("pins", "[{\"cloth\": 0, \"row\": 0}]"),
              "a.telar: pins[0].column: missing (expected a whole number >= 0)");
    EXPECT_EQ(withKey("pins", "[{\"cloth\": 0, \"column\": 0, \"row\": 0, \"pinned\": 1}]"),
              "a.telar: pins[0].pinned: 1 is not true or false");
    EXPECT_EQ(withKey("drags", "[{\"event\": \"pull\", \"time\": 0}]"),
              "a.telar: drags[0].event: \"pull\" is not \"grab\", \"move\" or "
              "\"release\"");
    EXPECT_EQ(withKey("drags", "[{\"event\": \"move\", \"time\": 1}]"),
              "a.telar: drags[0].target: missing (expected [x, y, z] in m)");
    EXPECT_EQ(withKey("drags", "[{\"event\": \"release\", \"time\": 1}, "
                               "{\"event\": \"release\", \"time\": 0.5}]"),
              "a.telar: drags[1].time: 0.5 s comes before the previous drag event (1 s): drags "
              "are listed in time order");
    EXPECT_EQ(withKey("drags", "[{\"event\": \"release\"}]"),
              "a.telar: drags[0].time: missing (expected a time >= 0 s)");
    // Particles the scene does not have: refused when the file is loaded into a run.
    const QString file = withKey("pins", "[{\"cloth\": 0, \"column\": 40, \"row\": 0}]");
    EXPECT_TRUE(file.isEmpty()) << "the file itself is sound: " << file.toStdString();
}

TEST(ManualInput, ARecordingKeepsTheDragsAndReSimulatesToTheSameBytes) {
    Runner runner(testRegistry());
    ASSERT_TRUE(runner.load(cloth(QStringLiteral("xpbd"))).ok());
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    RunRecorder rec;
    ASSERT_TRUE(rec.start(runner, testRegistry(), &buf, 30.0).ok());
    auto until = [&](double t) {
        while (runner.time() < t - 1e-9) {
            runner.step();
            ASSERT_TRUE(rec.afterStep(runner));
        }
    };
    until(0.2);
    ASSERT_TRUE(runner.grab(0, 2, 0, Vec3(0.4, 1.2, 0.6)).ok());
    until(0.4);
    ASSERT_TRUE(runner.moveGrab(Vec3(-0.3, 1.4, 0.2)).ok());
    until(0.6);
    runner.release();
    until(1.0);
    ASSERT_TRUE(rec.finish(runner).ok());

    RecordingReader reader;
    ASSERT_TRUE(reader.openBytes(bytes, "drag.telarrec").ok());
    ASSERT_EQ(reader.drags().size(), 3u);
    EXPECT_EQ(reader.drags()[0].kind, DragEvent::Kind::Grab);
    EXPECT_EQ(reader.drags()[0].column, 2);
    EXPECT_EQ(reader.drags()[1].target, Vec3(-0.3, 1.4, 0.2));
    EXPECT_EQ(reader.drags()[2].kind, DragEvent::Kind::Release);

    QByteArray again;
    QBuffer out(&again);
    out.open(QIODevice::WriteOnly);
    const Status s = RunRecorder::resimulate(reader, testRegistry(), &out);
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
    EXPECT_EQ(again, bytes) << "the replayed drags steer exactly as the run did";
}
