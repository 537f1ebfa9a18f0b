// Objects added to a scene (scene/Authoring.h SceneObject): the shapes' distances, the mesh
// collider's hierarchy against brute force, the OBJ reader's refusals, the scene file's
// `objects`, and added bodies and cloths simulated like the scene's own.
#include "TestSupport.h"

#include "io/ObjMesh.h"
#include "physics/ShapeColliders.h"
#include "physics/World.h"
#include "plugin/PluginRegistry.h"
#include "recording/RecordingReader.h"
#include "recording/RunRecorder.h"
#include "runner/RunScene.h"
#include "runner/Runner.h"
#include "scene/SceneFile.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace telar;
using telar::physics::Vec3;
using telar::test::testRegistry;

namespace {

/// A UV sphere of radius r about c: `stacks` bands of `slices` quads (the poles' bands
/// triangles), as OBJ text. 32 × 32 gives 1,984 triangles.
QByteArray sphereObj(double r, const Vec3& c, int stacks, int slices) {
    QByteArray out = "# UV sphere\n";
    for (int i = 0; i <= stacks; ++i) {
        const double theta = std::numbers::pi * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double phi = 2 * std::numbers::pi * j / slices;
            const Vec3 p = c + r * Vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                        std::sin(theta) * std::sin(phi));
            out += QByteArray("v ") + QByteArray::number(p.x(), 'g', 17) + ' ' +
                   QByteArray::number(p.y(), 'g', 17) + ' ' + QByteArray::number(p.z(), 'g', 17) +
                   '\n';
        }
    }
    auto at = [&](int i, int j) { return QByteArray::number(i * slices + (j % slices) + 1); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            if (i > 0)
                out += "f " + at(i, j) + ' ' + at(i, j + 1) + ' ' + at(i + 1, j + 1) + '\n';
            if (i + 1 < stacks)
                out += "f " + at(i, j) + ' ' + at(i + 1, j + 1) + ' ' + at(i + 1, j) + '\n';
        }
    return out;
}

SceneDescription scene() {
    Result<SceneDescription> d = makeDefaultDescription(testRegistry(), "test-cloth");
    EXPECT_TRUE(d.ok());
    d->simulation.integrator = QStringLiteral("xpbd");
    return *d;
}

/// A 1 m × 1 m, 0.5 kg, 21 × 21 horizontal cloth at height y, centred over the origin.
SceneObject clothAt(double y) {
    SceneObject c;
    c.type = SceneObject::Type::Cloth;
    c.center = Vec3(0, y, 0);
    c.columns = c.rows = 21;
    c.mass = 0.5;
    return c;
}

/// The added cloth (the scene's own comes first): its particles' positions.
std::vector<Vec3> addedCloth(const Runner& r) {
    const physics::Cloth& c = r.world().cloths().back();
    return {r.world().state().x.begin() + c.first,
            r.world().state().x.begin() + c.first + c.count()};
}

} // namespace

TEST(ShapeColliders, BoxAndCapsuleDistancesAndNormals) {
    physics::BoxCollider box(Vec3(0, 1, 0), Vec3(0.5, 0.25, 0.5));
    double d = 0;
    Vec3 n;
    ASSERT_TRUE(box.closest(Vec3(0, 1.5, 0), Vec3::Zero(), 1.0, &d, &n));
    EXPECT_NEAR(d, 0.25, 1e-12);
    EXPECT_LT((n - Vec3::UnitY()).norm(), 1e-12);
    ASSERT_TRUE(box.closest(Vec3(0.4, 1.0, 0.0), Vec3::Zero(), 1.0, &d, &n));
    EXPECT_NEAR(d, -0.1, 1e-12) << "inside: out through the nearest face (+x)";
    EXPECT_LT((n - Vec3::UnitX()).norm(), 1e-12);
    ASSERT_TRUE(box.closest(Vec3(0.8, 1.65, 0), Vec3::Zero(), 1.0, &d, &n));
    EXPECT_NEAR(d, 0.5, 1e-12) << "off an edge: to the edge (0.3, 0.4 away)";
    EXPECT_FALSE(box.closest(Vec3(0, 3, 0), Vec3::Zero(), 1.0, &d, &n)) << "beyond reach";

    physics::CapsuleCollider capsule(Vec3(0, 0, 0), Vec3(0, 1, 0), 0.2);
    ASSERT_TRUE(capsule.closest(Vec3(0.5, 0.5, 0), Vec3::Zero(), 1.0, &d, &n));
    EXPECT_NEAR(d, 0.3, 1e-12);
    ASSERT_TRUE(capsule.closest(Vec3(0, 1.5, 0), Vec3::Zero(), 1.0, &d, &n));
    EXPECT_NEAR(d, 0.3, 1e-12) << "past an end: the round cap";
    EXPECT_NEAR(capsule.penetration(Vec3(0.1, 0.5, 0)), 0.1, 1e-12);
}

TEST(ShapeColliders, TheMeshHierarchyFindsWhatBruteForceFinds) {
    const Result<TriangleMesh> m = parseObjMesh(sphereObj(0.3, Vec3(0, 0.5, 0), 32, 32), "s.obj");
    ASSERT_TRUE(m.ok()) << m.error().toStdString();
    EXPECT_EQ(m->triangles.size(), 1984u);
    EXPECT_EQ(m->nonManifoldEdges, 0u);
    physics::MeshCollider mesh(m->vertices, m->triangles, 0.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    for (int k = 0; k < 300; ++k) {
        const Vec3 p(u(rng), 0.5 + u(rng), u(rng));
        double best = 1e9;
        for (const auto& t : m->triangles)
            best =
                std::min(best, (p - physics::closestOnTriangle(
                                        p, m->vertices[t[0]], m->vertices[t[1]], m->vertices[t[2]]))
                                   .norm());
        double d = 0;
        Vec3 n;
        ASSERT_TRUE(mesh.closest(p, p, 10.0, &d, &n));
        EXPECT_NEAR(std::abs(d), best, 1e-12);
        // A sphere of 32 × 32 of radius 0.3 m: its faces sag at most r (1 − cos(π/32)
        // cos(π/64)) ≈ 1.8 mm inside the true sphere.
        EXPECT_NEAR(best, std::abs((p - Vec3(0, 0.5, 0)).norm() - 0.3), 1.9e-3);
    }
}

TEST(ObjMesh, BrokenFilesAreRefusedWithTheLine) {
    auto error = [](const char* text) {
        const Result<TriangleMesh> r = parseObjMesh(QByteArray(text), "m.obj");
        return r ? QString() : r.error();
    };
    EXPECT_EQ(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
              "m.obj:4: corner '4' names no vertex defined so far (there are 3)");
    EXPECT_EQ(error("v 0 0 0\nv 1 nan 0\n"), "m.obj:2: 'nan' is not a finite number");
    EXPECT_EQ(error("v 0 0\n"), "m.obj:1: a vertex needs three coordinates");
    EXPECT_EQ(error("v 0 0 0\nv 1 0 0\nf 1 2\n"), "m.obj:3: a face needs at least three corners");
    EXPECT_EQ(error("# nothing\nv 0 0 0\n"),
              "m.obj: no faces (a mesh collider needs triangles: 'f' lines)");
    EXPECT_EQ(error("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"),
              "m.obj: every face has zero area (1 faces)");
    // Quads become two triangles; v/vt/vn corners and negative indices are read.
    const Result<TriangleMesh> quad = parseObjMesh(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 -2//1 -1//1\n", "q");
    ASSERT_TRUE(quad.ok());
    EXPECT_EQ(quad->triangles.size(), 2u);
    EXPECT_EQ(quad->boundaryEdges, 4u);
    // Three triangles on one edge: counted as non-manifold (a shell collider does not mind).
    const Result<TriangleMesh> fin = parseObjMesh(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n", "fin");
    ASSERT_TRUE(fin.ok());
    EXPECT_EQ(fin->nonManifoldEdges, 1u);
}

TEST(SceneObjects, AnAddedSphereStopsAnAddedCloth) {
    SceneDescription d = scene();
    SceneObject ball;
    ball.type = SceneObject::Type::Sphere;
    ball.center = Vec3(0, 0.3, 0);
    ball.radius = 0.3;
    d.objects = {ball, clothAt(1.0)};
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(d).ok());
    EXPECT_EQ(r.world().cloths().size(), 2u) << "the scene's cloth and the added one";
    EXPECT_EQ(r.world().bodies().size(), 1u);
    r.advanceTo(2.0);
    ASSERT_TRUE(r.healthy());
    const std::vector<Vec3> x = addedCloth(r);
    const Vec3 middle = x[10 * 21 + 10];
    EXPECT_NEAR(middle.y(), 0.6, 0.01) << "resting on top of the sphere";
    for (const Vec3& p : x)
        EXPECT_GT((p - ball.center).norm(), ball.radius - 1e-3);
    // Without the sphere it falls on through.
    d.objects = {clothAt(1.0)};
    Runner free(testRegistry());
    ASSERT_TRUE(free.load(d).ok());
    free.advanceTo(0.6);
    EXPECT_LT(addedCloth(free)[10 * 21 + 10].y(), 0.0);
}

TEST(SceneObjects, AMeshSphereOf2000TrianglesStopsTheClothLikeTheAnalyticSphere) {
    QTemporaryDir dir;
    const double radius = 0.3;
    const Vec3 c(0, 0.3, 0);
    QFile obj(dir.filePath("ball.obj"));
    ASSERT_TRUE(obj.open(QIODevice::WriteOnly));
    obj.write(sphereObj(radius, Vec3::Zero(), 32, 32));
    obj.close();

    for (const char* integrator : {"xpbd", "implicit", "rk4"}) {
        SCOPED_TRACE(integrator);
        SceneDescription d = scene();
        d.simulation.integrator = QString::fromLatin1(integrator);
        SceneObject ball;
        ball.type = SceneObject::Type::Sphere;
        ball.center = c;
        ball.radius = radius;
        d.objects = {ball, clothAt(1.0)};
        Runner analytic(testRegistry());
        ASSERT_TRUE(analytic.load(d).ok());
        analytic.advanceTo(2.0);

        SceneObject mesh;
        mesh.type = SceneObject::Type::Mesh;
        mesh.file = QStringLiteral("ball.obj");
        mesh.center = c;
        d.objects = {mesh, clothAt(1.0)};
        d.folder = dir.path(); // relative to the scene file's folder
        Runner meshed(testRegistry());
        const Status loaded = meshed.load(d);
        ASSERT_TRUE(loaded.ok()) << loaded.error().toStdString();
        meshed.advanceTo(2.0);
        ASSERT_TRUE(meshed.healthy());
        const std::vector<Vec3> a = addedCloth(analytic), m = addedCloth(meshed);
        // The cloth on the mesh rests `thickness` (4 mm) farther out, give or take the
        // facets (under 1.9 mm): the top of the drape within that of the analytic one.
        EXPECT_NEAR(m[10 * 21 + 10].y(), a[10 * 21 + 10].y() + mesh.thickness, 2.5e-3);
        double closest = 1e9;
        for (const Vec3& p : m)
            closest = std::min(closest, (p - c).norm());
        EXPECT_GT(closest, radius - 1.9e-3) << "no particle inside the mesh";
    }
}

TEST(SceneObjects, AnAddedClothOfAFabricWeighsItsArealDensityAndRoundTrips) {
    SceneDescription d = scene();
    SceneObject cloth = clothAt(1.0);
    cloth.fabric = QStringLiteral("denim");
    d.objects = {cloth};
    const Result<SceneFile::Contents> back =
        SceneFile::parse(SceneFile::serialize(d, testRegistry()), "o.telar", testRegistry());
    ASSERT_TRUE(back.ok()) << back.error().toStdString();
    EXPECT_EQ(back->description.objects, d.objects);
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(back->description).ok());
    const physics::Cloth& c = r.world().cloths().back();
    ASSERT_TRUE(c.fabric.has_value());
    double m = 0.0;
    for (physics::Index p = 0; p < c.count(); ++p)
        m += 1.0 / r.world().state().invMass[c.first + p];
    EXPECT_NEAR(m, 0.246 * 1.0 * 1.0, 1e-9) << "246 g/m² × 1 m², not its 0.5 kg";
    r.advanceTo(0.5);
    EXPECT_TRUE(r.healthy());
    // An unknown preset is refused with its path.
    QByteArray bytes = SceneFile::serialize(d, testRegistry());
    bytes.replace("\"denim\"", "\"cardboard\"");
    const Result<SceneFile::Contents> bad = SceneFile::parse(bytes, "o.telar", testRegistry());
    ASSERT_FALSE(bad.ok());
    EXPECT_TRUE(bad.error().startsWith("o.telar: objects[0].fabric: \"cardboard\""))
        << bad.error().toStdString();
}

TEST(SceneObjects, ObjectsRoundTripThroughTheFileAndBrokenOnesNameTheirPath) {
    SceneDescription d = scene();
    SceneObject box;
    box.type = SceneObject::Type::Box;
    box.name = QStringLiteral("crate");
    box.center = Vec3(0.5, 0.2, -0.25);
    box.half = Vec3(0.2, 0.2, 0.3);
    box.friction = 0.6;
    SceneObject capsule;
    capsule.type = SceneObject::Type::Capsule;
    capsule.a = Vec3(-1, 0.2, 0);
    capsule.b = Vec3(1, 0.2, 0);
    capsule.radius = 0.05;
    SceneObject cloth = clothAt(1.5);
    cloth.horizontal = false;
    cloth.pinTop = true;
    cloth.color = QStringLiteral("#aa3344");
    d.objects = {box, capsule, cloth};
    const Result<SceneFile::Contents> back =
        SceneFile::parse(SceneFile::serialize(d, testRegistry()), "o.telar", testRegistry());
    ASSERT_TRUE(back.ok()) << back.error().toStdString();
    EXPECT_EQ(back->description.objects, d.objects);
    Runner r(testRegistry());
    ASSERT_TRUE(r.load(back->description).ok());
    EXPECT_EQ(r.world().cloths().size(), 2u);
    EXPECT_EQ(r.look().props.size(), 4u) << "the box, and the capsule as a cylinder and two caps";

    const QByteArray base = SceneFile::serialize(scene(), testRegistry());
    auto withObjects = [&](const char* json) {
        QByteArray b = base;
        b.insert(b.lastIndexOf('}'), QByteArray(",\n\"objects\": ") + json + "\n");
        const Result<SceneFile::Contents> c = SceneFile::parse(b, "o.telar", testRegistry());
        return c ? QString() : c.error();
    };
    EXPECT_EQ(withObjects("[{\"type\": \"cone\"}]"),
              "o.telar: objects[0].type: \"cone\" is not sphere, box, capsule, mesh or cloth");
    EXPECT_EQ(withObjects("[{\"type\": \"sphere\", \"radius\": 0}]"),
              "o.telar: objects[0].radius: 0 is out of range (0.001 to 100 m)");
    EXPECT_EQ(withObjects("[{\"type\": \"sphere\"}, {\"type\": \"box\", \"half\": [1, 0, 1]}]"),
              "o.telar: objects[1].half: every half extent must be at least 1 mm");
    EXPECT_EQ(withObjects("[{\"type\": \"mesh\"}]"),
              "o.telar: objects[0].file: missing (expected the path of an OBJ file)");
    EXPECT_EQ(withObjects("[{\"type\": \"cloth\", \"columns\": 2.5}]"),
              "o.telar: objects[0]: columns and rows are whole numbers");
    EXPECT_EQ(withObjects("[{\"type\": \"sphere\", \"color\": \"red\"}]"),
              "o.telar: objects[0].color: \"red\" is not a colour like \"#8fb3d9\"");
    // A mesh file that is not there: the run refuses it, naming the object and the file.
    SceneDescription missing = scene();
    SceneObject mesh;
    mesh.type = SceneObject::Type::Mesh;
    mesh.file = QStringLiteral("/nonexistent/ball.obj");
    missing.objects = {mesh};
    Runner none(testRegistry());
    const Status s = none.load(missing);
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(s.error().startsWith("objects[0].file: ")) << s.error().toStdString();
    EXPECT_TRUE(s.error().contains("ball.obj")) << s.error().toStdString();
}

TEST(SceneObjects, AFileWithObjectsPinsAndDragsRecordsAndReSimulatesToTheSameBytes) {
    SceneDescription d = scene();
    SceneObject ball;
    ball.type = SceneObject::Type::Sphere;
    ball.center = Vec3(0, 0.3, 0);
    ball.radius = 0.3;
    SceneObject box;
    box.type = SceneObject::Type::Box;
    box.center = Vec3(0.6, 0.2, 0);
    box.half = Vec3(0.2, 0.2, 0.2);
    d.objects = {ball, box, clothAt(1.0)};
    d.pins = {PinEdit{1, 0, 0, true}};
    DragEvent grab;
    grab.time = 0.3;
    grab.cloth = 1;
    grab.column = 20;
    grab.row = 20;
    grab.target = Vec3(0.7, 1.2, 0.6);
    DragEvent off;
    off.kind = DragEvent::Kind::Release;
    off.time = 0.6;
    d.drags = {grab, off};
    // Through the file first, as telar-cli run FILE reads it.
    const Result<SceneFile::Contents> read =
        SceneFile::parse(SceneFile::serialize(d, testRegistry()), "a.telar", testRegistry());
    ASSERT_TRUE(read.ok()) << read.error().toStdString();
    Runner runner(testRegistry());
    ASSERT_TRUE(runner.load(read->description).ok());
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    RunRecorder rec;
    ASSERT_TRUE(rec.start(runner, testRegistry(), &buf, 30.0).ok());
    runScene(runner, 1.0, [&](const Runner& r) { EXPECT_TRUE(rec.afterStep(r)); });
    ASSERT_TRUE(rec.finish(runner).ok());
    EXPECT_TRUE(runner.healthy());
    // The pinned corner of the added cloth stayed where it was built.
    const physics::Cloth& added = runner.world().cloths().back();
    EXPECT_EQ(runner.world().state().invMass[added.global(0, 0)], 0.0);

    RecordingReader reader;
    ASSERT_TRUE(reader.openBytes(bytes, "a.telarrec").ok());
    QByteArray again;
    QBuffer out(&again);
    out.open(QIODevice::WriteOnly);
    const Status s = RunRecorder::resimulate(reader, testRegistry(), &out);
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
    EXPECT_EQ(again, bytes);
}
