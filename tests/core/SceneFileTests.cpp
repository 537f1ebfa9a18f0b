// The .telar scene file: round trips, clear errors with file, line:column and JSON path,
// defaults for missing keys, unknown keys kept, version checks, atomic writes.
#include "TestSupport.h"

#include "scene/SceneFile.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <csignal>
#include <functional>
#include <limits>
#include <random>
#include <sys/resource.h>
#include <unistd.h>
#include <utility>

using namespace telar;
using telar::test::testRegistry;

namespace {

SceneDescription defaults() {
    SceneDescription d;
    QString e;
    const Result<SceneDescription> made = makeDefaultDescription(testRegistry(), "test-cloth");
    if (made)
        d = *made;
    EXPECT_TRUE(made.into(&e)) << e.toStdString();
    return d;
}

QByteArray minimal(const QByteArray& extra = {}) {
    return "{\"format\": \"telar-scene\", \"version\": \"1.0\", \"scene\": {\"id\": "
           "\"test-cloth\"}" +
           extra + "}";
}

Result<SceneFile::Contents> parse(const QByteArray& b) {
    return SceneFile::parse(b, QStringLiteral("flag.telar"), testRegistry());
}

/// The JSON of the defaults with one member replaced by path (a.b.c, arrays by index).
QByteArray withValue(const QStringList& path, const QJsonValue& v) {
    QJsonObject root =
        QJsonDocument::fromJson(SceneFile::serialize(defaults(), testRegistry())).object();
    std::function<QJsonValue(QJsonValue, int)> set = [&](QJsonValue node, int k) -> QJsonValue {
        if (k == path.size())
            return v;
        bool isIndex = false;
        const int idx = path[k].toInt(&isIndex);
        if (isIndex) {
            QJsonArray a = node.toArray();
            a[idx] = set(a[idx], k + 1);
            return a;
        }
        QJsonObject o = node.toObject();
        o[path[k]] = set(o.value(path[k]), k + 1);
        return o;
    };
    root = set(root, 0).toObject();
    return QJsonDocument(root).toJson();
}

std::string msg(const Result<SceneFile::Contents>& r) {
    return r.error().toStdString();
}

} // namespace

TEST(SceneFile, DefaultDescriptionHasPluginDefaults) {
    const SceneDescription d = defaults();
    EXPECT_EQ(d.sceneId, "test-cloth");
    EXPECT_EQ(d.sceneVersion, "1.2.0");
    EXPECT_EQ(d.values.value("width").toInt(), 6);
    EXPECT_EQ(d.values.value("height").toInt(), 5);
    ASSERT_EQ(d.forces.size(), 2);
    EXPECT_EQ(d.forces[0].id, "test-push");
    EXPECT_EQ(d.forces[1].values.value("gusts").toBool(), false);       // the scene's override
    EXPECT_EQ(d.forces[1].values.value("velocity").toList().size(), 3); // filled default
    EXPECT_EQ(d.simulation.dt, 0.005);
    EXPECT_EQ(d.simulation.substeps, 2);
    EXPECT_EQ(d.simulation.seed, 7u);
}

TEST(SceneFile, UnknownSceneForDefaultsNamesTheAvailableOnes) {
    SceneDescription d;
    QString e;
    const Result<SceneDescription> made = makeDefaultDescription(testRegistry(), "nope");
    if (made)
        d = *made;
    EXPECT_FALSE(made.into(&e));
    EXPECT_TRUE(e.contains("nope")) << e.toStdString();
    EXPECT_TRUE(e.contains("test-cloth")) << e.toStdString();
}

TEST(SceneFile, RoundTripThroughAFile) {
    SceneDescription d = defaults();
    d.values["width"] = 9;
    d.values["offset"] = QVariantList{0.5, 1.25, -3.0};
    d.values["color"] = "#123456";
    d.values["label"] = QString::fromUtf8("tela \"ñ\" 🧵");
    d.forces[1].enabled = false;
    d.forces[0].values["strength"] = 0.1 + 0.2; // not exactly representable in short decimal
    d.simulation.integrator = "verlet";
    d.simulation.dt = 1.0 / 3000.0;
    d.simulation.substeps = 3;
    d.simulation.seed = 9007199254740991ull;
    d.hasCamera = true;
    d.camera.position = physics::Vec3(1, 2, 3);
    d.camera.target = physics::Vec3(0.1, 0.2, 0.3);
    d.camera.fovDegrees = 50;
    QTemporaryDir dir;
    const QString path = dir.filePath("round.telar");
    QString e;
    ASSERT_TRUE(SceneFile::write(path, d, testRegistry()).into(&e)) << e.toStdString();
    const auto r = SceneFile::read(path, testRegistry());
    ASSERT_TRUE(r.ok()) << msg(r);
    EXPECT_TRUE(r->warnings.isEmpty()) << r->warnings.join("; ").toStdString();
    EXPECT_TRUE(r->description == d);
    EXPECT_EQ(r->description.simulation.dt, d.simulation.dt); // bit-exact doubles
    EXPECT_EQ(r->description.forces[0].values["strength"].toDouble(), 0.1 + 0.2);
    // And serializing again gives the same bytes.
    EXPECT_EQ(SceneFile::serialize(r->description, testRegistry()),
              SceneFile::serialize(d, testRegistry()));
}

TEST(SceneFile, WritesTheDocumentedLayout) {
    const QJsonObject o =
        QJsonDocument::fromJson(SceneFile::serialize(defaults(), testRegistry())).object();
    EXPECT_EQ(o["format"].toString(), "telar-scene");
    EXPECT_EQ(o["version"].toString(), "1.3");
    EXPECT_FALSE(o["app"].toString().isEmpty());
    EXPECT_EQ(o["scene"]["id"].toString(), "test-cloth");
    EXPECT_EQ(o["scene"]["version"].toString(), "1.2.0");
    EXPECT_EQ(o["scene"]["values"]["width"].toInt(), 6);
    EXPECT_EQ(o["forces"][1]["id"].toString(), "test-wind");
    EXPECT_EQ(o["forces"][1]["enabled"].toBool(), true);
    EXPECT_EQ(o["forces"][1]["version"].toString(), "1.0.0");
    EXPECT_EQ(o["simulation"]["integrator"].toString(), "rk4");
    EXPECT_EQ(o["simulation"]["substeps"].toInt(), 2);
    EXPECT_EQ(o["simulation"]["seed"].toInt(), 7);
    EXPECT_FALSE(o.contains("camera")); // the scene's own camera unless one was set
}

TEST(SceneFile, MissingKeysTakeDefaults) {
    const auto r = parse(minimal());
    ASSERT_TRUE(r.ok()) << msg(r);
    SceneDescription expected = defaults();
    expected.sceneVersion.clear(); // the file did not say which version wrote it
    EXPECT_TRUE(r->description == expected);
    const auto r2 = parse(minimal(", \"forces\": [], \"simulation\": {\"dt\": 0.01}"));
    ASSERT_TRUE(r2.ok()) << msg(r2);
    EXPECT_TRUE(r2->description.forces.isEmpty()); // an empty list is kept empty
    EXPECT_EQ(r2->description.simulation.dt, 0.01);
    EXPECT_EQ(r2->description.simulation.substeps, 2); // the scene's default
    const auto r3 = parse(minimal(", \"forces\": [{\"id\": \"test-wind\"}]"));
    ASSERT_TRUE(r3.ok()) << msg(r3);
    EXPECT_TRUE(r3->description.forces[0].enabled);
    EXPECT_EQ(r3->description.forces[0].values.value("gusts").toBool(), true); // plugin default
}

TEST(SceneFile, SyntaxErrorsGiveLineAndColumn) {
    // Missing comma after the "format" member, on line 3.
    const QByteArray b = "{\n  \"format\": \"telar-scene\"\n  \"version\": \"1.0\"\n}\n";
    const auto r = parse(b);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(
        QRegularExpression("^flag\\.telar:3:\\d+: expected ','").match(r.error()).hasMatch())
        << msg(r);
    const auto r2 = parse("{\"a\": 1,\n\n   \"b\" 2}");
    ASSERT_FALSE(r2.ok());
    EXPECT_TRUE(r2.error().startsWith("flag.telar:3:")) << msg(r2);
    EXPECT_TRUE(r2.error().contains("expected ':'")) << msg(r2);
}

TEST(SceneFile, TruncatedJsonIsAnErrorAtTheEnd) {
    const QByteArray full = SceneFile::serialize(defaults(), testRegistry());
    for (qsizetype cut :
         {qsizetype(0), qsizetype(1), full.size() / 3, full.size() / 2, full.size() - 3}) {
        const auto r = parse(full.left(cut));
        ASSERT_FALSE(r.ok()) << cut;
        EXPECT_TRUE(QRegularExpression("^flag\\.telar:\\d+:\\d+: ").match(r.error()).hasMatch())
            << msg(r);
    }
}

TEST(SceneFile, NotASceneFile) {
    EXPECT_TRUE(parse("[1, 2]").error().contains("not a Telar scene file"));
    EXPECT_TRUE(parse("{}").error().contains("telar-scene"));
    EXPECT_TRUE(parse("{\"format\": \"other\"}").error().contains("format"));
    EXPECT_TRUE(parse("{\"format\": \"telar-scene\", \"version\": \"1.0\"}")
                    .error()
                    .contains("scene: missing"));
}

TEST(SceneFile, WrongTypesNameTheJsonPath) {
    auto r = parse(withValue({"scene", "values", "width"}, "abc"));
    EXPECT_EQ(r.error(), "flag.telar: scene.values.width: \"abc\" is not a number");
    r = parse(withValue({"forces", "0", "values", "strength"}, "abc"));
    EXPECT_EQ(r.error(), "flag.telar: forces[0].values.strength: \"abc\" is not a number");
    r = parse(withValue({"forces", "1", "values", "velocity"}, QJsonArray{1, "x", 3}));
    EXPECT_EQ(r.error(), "flag.telar: forces[1].values.velocity[1]: \"x\" is not a number");
    r = parse(withValue({"forces", "1", "enabled"}, "yes"));
    EXPECT_TRUE(r.error().contains("forces[1].enabled")) << msg(r);
    r = parse(withValue({"forces"}, QJsonObject{}));
    EXPECT_TRUE(r.error().contains("forces: an object is not a list")) << msg(r);
    r = parse(withValue({"forces", "0"}, 3));
    EXPECT_TRUE(r.error().contains("forces[0]")) << msg(r);
    r = parse(withValue({"scene", "values"}, QJsonArray{}));
    EXPECT_TRUE(r.error().contains("scene.values")) << msg(r);
    r = parse(withValue({"scene", "values", "pinTop"}, 1));
    EXPECT_TRUE(r.error().contains("scene.values.pinTop: 1 is not true or false")) << msg(r);
    r = parse(withValue({"scene", "values", "style"}, "fancy"));
    EXPECT_TRUE(r.error().contains("plain, striped")) << msg(r);
    r = parse(withValue({"scene", "values", "width"}, 2.5));
    EXPECT_TRUE(r.error().contains("not a whole number")) << msg(r);
    r = parse(withValue({"simulation", "substeps"}, "many"));
    EXPECT_TRUE(r.error().contains("simulation.substeps")) << msg(r);
    r = parse(withValue({"simulation", "integrator"}, 4));
    EXPECT_TRUE(r.error().contains("simulation.integrator")) << msg(r);
    r = parse(withValue({"camera"}, QJsonObject{{"position", QJsonArray{1, 2}}}));
    EXPECT_TRUE(r.error().contains("camera.position")) << msg(r);
    r = parse(withValue({"scene", "id"}, 5));
    EXPECT_TRUE(r.error().contains("scene.id")) << msg(r);
}

TEST(SceneFile, NonFiniteNumbersAreRefused) {
    // JSON has no NaN literal; numbers too large for a double are the way in.
    auto r = parse(withValue({"scene", "values", "size"}, QJsonValue(1.0))
                       .replace("\"size\": 1", "\"size\": 1e999"));
    EXPECT_FALSE(r.ok());
    r = parse(minimal(", \"simulation\": {\"dt\": 1e999}"));
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().isEmpty());
    // Through the API: NaN and infinities never get past validation.
    for (double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
        SceneDescription d = defaults();
        d.values["size"] = bad;
        QString e;
        EXPECT_FALSE(validateDescription(testRegistry(), &d).into(&e));
        EXPECT_TRUE(e.contains("scene.values.size")) << e.toStdString();
        d = defaults();
        d.forces[1].values["velocity"] = QVariantList{1.0, bad, 0.0};
        EXPECT_FALSE(validateDescription(testRegistry(), &d).into(&e));
        EXPECT_TRUE(e.contains("forces[1].values.velocity[1]")) << e.toStdString();
        d = defaults();
        d.simulation.dt = bad;
        EXPECT_FALSE(validateDescription(testRegistry(), &d).into(&e));
        EXPECT_TRUE(e.contains("simulation.dt")) << e.toStdString();
        d = defaults();
        d.hasCamera = true;
        d.camera.fovDegrees = bad;
        EXPECT_FALSE(validateDescription(testRegistry(), &d).into(&e));
        EXPECT_TRUE(e.contains("camera.fov")) << e.toStdString();
    }
}

TEST(SceneFile, HugeGridIsRefusedBeforeBuilding) {
    const auto r = parse(withValue({"scene", "values", "width"}, 100000));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), "flag.telar: scene.values.width: 100000 is above the maximum 64");
    const auto r2 = parse(withValue({"scene", "values", "height"}, 1e300));
    EXPECT_FALSE(r2.ok());
}

TEST(SceneFile, DtMustBePositiveAndSmall) {
    for (double dt : {0.0, -0.001, 0.5, 1e-7}) {
        const auto r = parse(withValue({"simulation", "dt"}, dt));
        ASSERT_FALSE(r.ok()) << dt;
        EXPECT_TRUE(r.error().contains("simulation.dt")) << msg(r);
        EXPECT_TRUE(r.error().contains("(seconds, 1e-06 to 0.1)")) << msg(r);
    }
    for (double dt : {1e-6, 0.1})
        EXPECT_TRUE(parse(withValue({"simulation", "dt"}, dt)).ok()) << dt;
    auto r = parse(withValue({"simulation", "substeps"}, 0));
    EXPECT_TRUE(r.error().contains("simulation.substeps: 0 is out of range (1 to 1000)")) << msg(r);
    r = parse(withValue({"simulation", "seed"}, -1));
    EXPECT_TRUE(r.error().contains("simulation.seed")) << msg(r);
    r = parse(withValue({"simulation", "integrator"}, "magic"));
    EXPECT_TRUE(r.error().contains("unknown integrator \"magic\"")) << msg(r);
    EXPECT_TRUE(r.error().contains("rk4")) << msg(r);
}

TEST(SceneFile, UnknownPluginIds) {
    auto r = parse(withValue({"scene", "id"}, "no-such-scene"));
    EXPECT_EQ(r.error(), "flag.telar: scene.id: unknown scene \"no-such-scene\" (available: "
                         "test-cloth)");
    r = parse(withValue({"forces", "1", "id"}, "no-such-force"));
    EXPECT_EQ(r.error(), "flag.telar: forces[1].id: unknown force \"no-such-force\" (available: "
                         "test-push, test-wind)");
}

TEST(SceneFile, FutureVersionIsRefused) {
    auto r = parse(withValue({"version"}, "2.0"));
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.error().contains("newer Telar")) << msg(r);
    EXPECT_TRUE(r.error().contains("2.0")) << msg(r);
    // A newer minor version of the same major is read.
    r = parse(withValue({"version"}, "1.7"));
    EXPECT_TRUE(r.ok()) << msg(r);
    r = parse(withValue({"version"}, "banana"));
    EXPECT_TRUE(r.error().contains("version")) << msg(r);
}

TEST(SceneFile, UnknownKeysWithDotsAndBracketsRoundTripExactly) {
    // Found by the fuzzer: a key "camera....tra" was kept as a dotted path and written back
    // as nested objects. Key names are escaped in the paths, so they come back unchanged.
    QJsonObject o =
        QJsonDocument::fromJson(SceneFile::serialize(defaults(), testRegistry())).object();
    o["a.b"] = 1;
    o["x[2]"] = 2;
    o["back\\slash."] = 3;
    o[""] = 4;
    QJsonObject scene = o["scene"].toObject();
    QJsonObject values = scene["values"].toObject();
    values["v.1"] = 5;
    scene["values"] = values;
    o["scene"] = scene;
    QJsonObject sim = o["simulation"].toObject();
    sim["s]"] = 6;
    o["simulation"] = sim;
    const auto r = parse(QJsonDocument(o).toJson());
    ASSERT_TRUE(r.ok()) << msg(r);
    EXPECT_EQ(r->warnings.size(), 6) << r->warnings.join("\n").toStdString();
    EXPECT_TRUE(r->description.unknown.contains("a\\.b"));
    EXPECT_TRUE(r->description.unknown.contains("scene.values.v\\.1"));
    const QJsonObject back =
        QJsonDocument::fromJson(SceneFile::serialize(r->description, testRegistry())).object();
    EXPECT_EQ(back["a.b"], QJsonValue(1));
    EXPECT_EQ(back["x[2]"], QJsonValue(2));
    EXPECT_EQ(back["back\\slash."], QJsonValue(3));
    EXPECT_EQ(back[""], QJsonValue(4));
    EXPECT_EQ(back["scene"].toObject()["values"].toObject()["v.1"], QJsonValue(5));
    EXPECT_EQ(back["simulation"].toObject()["s]"], QJsonValue(6));
    EXPECT_FALSE(back.contains("a"));
}

TEST(SceneFile, UnknownKeysAreKeptAndWarned) {
    QJsonObject o =
        QJsonDocument::fromJson(SceneFile::serialize(defaults(), testRegistry())).object();
    o["futureFeature"] = QJsonObject{{"a", 1}};
    QJsonObject scene = o["scene"].toObject();
    QJsonObject values = scene["values"].toObject();
    values["sparkle"] = 0.5;
    scene["values"] = values;
    scene["note"] = "hi";
    o["scene"] = scene;
    QJsonArray forces = o["forces"].toArray();
    QJsonObject f1 = forces[1].toObject();
    QJsonObject f1v = f1["values"].toObject();
    f1v["swirl"] = QJsonArray{1, 2};
    f1["values"] = f1v;
    forces[1] = f1;
    o["forces"] = forces;
    QJsonObject sim = o["simulation"].toObject();
    sim["gpu"] = true;
    o["simulation"] = sim;
    const auto r = parse(QJsonDocument(o).toJson());
    ASSERT_TRUE(r.ok()) << msg(r);
    EXPECT_EQ(r->warnings.size(), 5) << r->warnings.join("\n").toStdString();
    for (const char* p : {"futureFeature", "scene.values.sparkle", "scene.note",
                          "forces[1].values.swirl", "simulation.gpu"}) {
        EXPECT_TRUE(r->description.unknown.contains(p)) << p;
        EXPECT_TRUE(
            r->warnings.join("\n").contains(QStringLiteral("flag.telar: %1: unknown").arg(p)))
            << p;
    }
    EXPECT_FALSE(r->description.values.contains("sparkle")); // not handed to the plugin
    // Written back where they were.
    const QJsonObject back =
        QJsonDocument::fromJson(SceneFile::serialize(r->description, testRegistry())).object();
    EXPECT_EQ(back["futureFeature"]["a"].toInt(), 1);
    EXPECT_EQ(back["scene"]["values"]["sparkle"].toDouble(), 0.5);
    EXPECT_EQ(back["scene"]["note"].toString(), "hi");
    EXPECT_EQ(back["forces"][1]["values"]["swirl"][1].toInt(), 2);
    EXPECT_EQ(back["simulation"]["gpu"].toBool(), true);
    const auto again = parse(SceneFile::serialize(r->description, testRegistry()));
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(again->description == r->description);
}

TEST(SceneFile, WriteIsAtomicWhenTheDiskRefuses) {
    QTemporaryDir dir;
    const QString path = dir.filePath("keep.telar");
    QString e;
    ASSERT_TRUE(SceneFile::write(path, defaults(), testRegistry()).into(&e));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();

    // A file-size limit makes the write fail even for root (where a read-only folder would
    // not): the old file must stay as it was.
    SceneDescription big = defaults();
    big.values["label"] = QString(4000, QLatin1Char('x'));
    auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit small = old;
    small.rlim_cur = 512;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    const bool ok = SceneFile::write(path, big, testRegistry()).into(&e);
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_FALSE(ok);
    EXPECT_TRUE(e.contains("keep.telar")) << e.toStdString();
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), before);
    f.close();
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files).size(), 1); // no temporary left behind
}

TEST(SceneFile, WriteIntoAReadOnlyFolderKeepsTheOldFile) {
    if (geteuid() == 0)
        GTEST_SKIP() << "root may write into read-only folders (the size-limit test covers it)";
    QTemporaryDir dir;
    const QString path = dir.filePath("keep.telar");
    QString e;
    ASSERT_TRUE(SceneFile::write(path, defaults(), testRegistry()).into(&e));
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
    SceneDescription d = defaults();
    d.values["width"] = 12;
    EXPECT_FALSE(SceneFile::write(path, d, testRegistry()).into(&e));
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    const auto r = SceneFile::read(path, testRegistry());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->description.values["width"].toInt(), 6);
}

TEST(SceneFile, WriteIntoAMissingFolderFails) {
    QString e;
    EXPECT_FALSE(SceneFile::write("/nonexistent/dir/x.telar", defaults(), testRegistry()).into(&e));
    EXPECT_TRUE(e.contains("/nonexistent/dir/x.telar")) << e.toStdString();
}

TEST(SceneFile, ReadErrorsNameTheFile) {
    auto r = SceneFile::read("/nonexistent/flag.telar", testRegistry());
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.error().contains("/nonexistent/flag.telar")) << msg(r);
    QTemporaryDir dir;
    r = SceneFile::read(dir.path(), testRegistry());
    EXPECT_TRUE(r.error().contains("folder")) << msg(r);
}

TEST(SceneFile, MutatedInputsNeverCrash) {
    // A small in-test fuzzer (the real one lives with the recording tests): flips, cuts and
    // splices of a valid file must each give either a description or one error line.
    // Start from a file with unknown keys of awkward shapes (dots, brackets, empty).
    QJsonObject seed =
        QJsonDocument::fromJson(SceneFile::serialize(defaults(), testRegistry())).object();
    seed["a.b"] = 1;
    seed["a"] = QJsonObject{{"c", 2}};
    seed["forces[0]"] = 3;
    seed[""] = "empty";
    QJsonObject sc = seed["scene"].toObject();
    QJsonObject vals = sc["values"].toObject();
    vals["x[1]"] = 4;
    vals["width.z"] = 5;
    sc["values"] = vals;
    seed["scene"] = sc;
    const QByteArray good = QJsonDocument(seed).toJson();
    ASSERT_TRUE(parse(good).ok()) << msg(parse(good));
    std::mt19937 rng(1234);
    const char pieces[] = "{}[]\",:0123456789.eE-+ tfnul\\\n";
    int ok = 0, bad = 0;
    for (int it = 0; it < 3000; ++it) {
        QByteArray b = good;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < edits; ++k) {
            const auto pos = static_cast<qsizetype>(rng() % static_cast<unsigned>(b.size() + 1));
            switch (rng() % 4) {
            case 0:
                if (pos < b.size())
                    b[pos] = pieces[rng() % (sizeof(pieces) - 1)];
                break;
            case 1:
                b.insert(pos, pieces[rng() % (sizeof(pieces) - 1)]);
                break;
            case 2:
                b.remove(pos, static_cast<qsizetype>(rng() % 8));
                break;
            case 3:
                if (pos < b.size())
                    b[pos] = static_cast<char>(rng() % 256);
                break;
            }
        }
        const auto r = parse(b);
        if (r.ok()) {
            ++ok;
            QString e;
            SceneDescription d = r->description;
            EXPECT_TRUE(validateDescription(testRegistry(), &d).into(&e)) << e.toStdString();
            // What it writes reads back and writes the same bytes again (a fixed point).
            const QByteArray again = SceneFile::serialize(r->description, testRegistry());
            const auto r2 = parse(again);
            ASSERT_TRUE(r2.ok()) << msg(r2) << "\n" << again.toStdString();
            EXPECT_EQ(SceneFile::serialize(r2->description, testRegistry()), again);
        } else {
            ++bad;
            EXPECT_FALSE(r.error().isEmpty());
            EXPECT_FALSE(r.error().contains('\n')) << msg(r);
        }
    }
    EXPECT_GT(ok, 0);
    EXPECT_GT(bad, 0);
}

// --- the solver knobs (format 1.1) ------------------------------------------------------

TEST(SceneFile, SolverKnobsRoundTrip) {
    SceneDescription d = defaults();
    d.simulation.integrator = QStringLiteral("xpbd");
    d.simulation.solverSubsteps = 3;
    d.simulation.solverIterations = 5;
    d.simulation.longRange = false;
    d.simulation.multilevel = false;
    d.simulation.strainLimit = 0.125;
    const QByteArray bytes = SceneFile::serialize(d, testRegistry());
    const QJsonObject sim = QJsonDocument::fromJson(bytes).object()["simulation"].toObject();
    EXPECT_EQ(sim["solverSubsteps"].toInt(), 3);
    EXPECT_EQ(sim["solverIterations"].toInt(), 5);
    EXPECT_EQ(sim["longRange"], QJsonValue(false));
    EXPECT_EQ(sim["multilevel"], QJsonValue(false));
    EXPECT_EQ(sim["strainLimit"].toDouble(), 0.125);
    const auto r = parse(bytes);
    ASSERT_TRUE(r.ok()) << msg(r);
    EXPECT_TRUE(r->warnings.isEmpty()) << r->warnings.join('\n').toStdString();
    EXPECT_TRUE(r->description == d);
    EXPECT_EQ(r->description.simulation.solverSubsteps, 3);
    EXPECT_EQ(r->description.simulation.solverIterations, 5);
    EXPECT_FALSE(r->description.simulation.longRange);
    EXPECT_FALSE(r->description.simulation.multilevel);
    EXPECT_EQ(r->description.simulation.strainLimit, 0.125);
    EXPECT_EQ(SceneFile::serialize(r->description, testRegistry()), bytes);
}

TEST(SceneFile, SolverKnobsOutOfRangeNameTheKey) {
    auto r = parse(withValue({"simulation", "solverSubsteps"}, 0));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), "flag.telar: simulation.solverSubsteps: 0 is out of range (1 to 1000)");
    r = parse(withValue({"simulation", "solverSubsteps"}, 2.5));
    EXPECT_EQ(r.error(),
              "flag.telar: simulation.solverSubsteps: 2.5 is not a whole number (1 to 1000)");
    r = parse(withValue({"simulation", "solverIterations"}, -1));
    EXPECT_EQ(r.error(),
              "flag.telar: simulation.solverIterations: -1 is out of range (0 to 10000)");
    r = parse(withValue({"simulation", "strainLimit"}, 1.5));
    EXPECT_EQ(r.error(),
              "flag.telar: simulation.strainLimit: 1.5 is out of range (0 = off, up to 1)");
    r = parse(withValue({"simulation", "strainLimit"}, "0.1"));
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.error().contains("simulation.strainLimit")) << msg(r);
    r = parse(withValue({"simulation", "longRange"}, 1));
    EXPECT_EQ(r.error(), "flag.telar: simulation.longRange: 1 is not true or false");
    r = parse(withValue({"simulation", "longRange"}, "yes"));
    EXPECT_EQ(r.error(), "flag.telar: simulation.longRange: \"yes\" is not true or false");
}

TEST(SceneFile, OldFileWithoutSolverKnobsLoadsWithDefaults) {
    // A format 1.0 file, as Telar wrote it before the knobs existed.
    const auto r = parse(minimal(", \"simulation\": {\"integrator\": \"xpbd\", \"dt\": 0.01, "
                                 "\"substeps\": 2, \"seed\": 7}"));
    ASSERT_TRUE(r.ok()) << msg(r);
    EXPECT_TRUE(r->warnings.isEmpty()) << r->warnings.join('\n').toStdString();
    const SimulationSettings& s = r->description.simulation;
    EXPECT_EQ(s.integrator, "xpbd");
    EXPECT_EQ(s.substeps, 2);
    EXPECT_EQ(s.seed, 7u);
    const SimulationSettings def;
    EXPECT_EQ(s.solverSubsteps, 8);
    EXPECT_EQ(s.solverSubsteps, def.solverSubsteps);
    EXPECT_EQ(s.solverIterations, 0);
    EXPECT_TRUE(s.longRange);
    EXPECT_EQ(s.strainLimit, 0.0);
    // The defaults are the solvers' own defaults (SolverSettings{} = 8 substeps, 1 sweep,
    // long range on), so an old xpbd scene runs exactly as before.
    const physics::SolverSettings p = solverSettings(s);
    EXPECT_EQ(p.substeps, 8);
    EXPECT_EQ(p.iterations, 0);
    EXPECT_TRUE(p.longRange);
}

// --- cloth contact (format 1.3) --------------------------------------------------------

TEST(SceneFile, ClothContactSwitchesRoundTrip) {
    const QJsonObject off =
        QJsonDocument::fromJson(SceneFile::serialize(defaults(), testRegistry()))
            .object()["simulation"]
            .toObject();
    EXPECT_EQ(off["selfCollision"], QJsonValue(false)) << "written even when off";
    EXPECT_EQ(off["clothCollision"], QJsonValue(false));
    const std::pair<bool, bool> cases[] = {{true, false}, {false, true}, {true, true}};
    for (const auto& [self, between] : cases) {
        SceneDescription d = defaults();
        d.simulation.selfCollision = self;
        d.simulation.clothCollision = between;
        const QByteArray bytes = SceneFile::serialize(d, testRegistry());
        const QJsonObject sim = QJsonDocument::fromJson(bytes).object()["simulation"].toObject();
        EXPECT_EQ(sim["selfCollision"], QJsonValue(self));
        EXPECT_EQ(sim["clothCollision"], QJsonValue(between));
        const auto r = parse(bytes);
        ASSERT_TRUE(r.ok()) << msg(r);
        EXPECT_TRUE(r->warnings.isEmpty()) << r->warnings.join('\n').toStdString();
        EXPECT_TRUE(r->description == d);
        EXPECT_EQ(r->description.simulation.selfCollision, self);
        EXPECT_EQ(r->description.simulation.clothCollision, between);
        EXPECT_EQ(SceneFile::serialize(r->description, testRegistry()), bytes);
    }
}

TEST(SceneFile, AFileFromBeforeClothContactLoadsWithItOff) {
    // A format 1.2 file as Telar wrote it before the switches existed: every other
    // simulation key, none of these.
    QJsonObject root =
        QJsonDocument::fromJson(SceneFile::serialize(defaults(), testRegistry())).object();
    root["version"] = QStringLiteral("1.2");
    QJsonObject sim = root["simulation"].toObject();
    sim.remove(QStringLiteral("selfCollision"));
    sim.remove(QStringLiteral("clothCollision"));
    sim["integrator"] = QStringLiteral("xpbd");
    root["simulation"] = sim;
    const auto r = parse(QJsonDocument(root).toJson());
    ASSERT_TRUE(r.ok()) << msg(r);
    EXPECT_TRUE(r->warnings.isEmpty()) << r->warnings.join('\n').toStdString();
    EXPECT_EQ(r->description.simulation.integrator, "xpbd");
    EXPECT_FALSE(r->description.simulation.selfCollision);
    EXPECT_FALSE(r->description.simulation.clothCollision);
    // A 1.0 file without a simulation block, too.
    const auto old = parse(minimal());
    ASSERT_TRUE(old.ok()) << msg(old);
    EXPECT_FALSE(old->description.simulation.selfCollision);
    EXPECT_FALSE(old->description.simulation.clothCollision);
    // Written by hand into an older file, the keys still count.
    sim["selfCollision"] = true;
    root["simulation"] = sim;
    const auto by = parse(QJsonDocument(root).toJson());
    ASSERT_TRUE(by.ok()) << msg(by);
    EXPECT_TRUE(by->description.simulation.selfCollision);
    EXPECT_FALSE(by->description.simulation.clothCollision);
}

TEST(SceneFile, ClothContactSwitchesThatAreNotTrueOrFalseNameTheKey) {
    auto r = parse(withValue({"simulation", "selfCollision"}, "on"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), "flag.telar: simulation.selfCollision: \"on\" is not true or false");
    r = parse(withValue({"simulation", "clothCollision"}, 1));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), "flag.telar: simulation.clothCollision: 1 is not true or false");
}

TEST(SceneFile, SolverKnobsFromCommandLineText) {
    SimulationSettings s;
    QString e;
    ASSERT_TRUE(parseSimulationValue(&s, "solverSubsteps", "16").into(&e)) << e.toStdString();
    ASSERT_TRUE(parseSimulationValue(&s, "solverIterations", "4").into(&e)) << e.toStdString();
    ASSERT_TRUE(parseSimulationValue(&s, "longRange", "off").into(&e)) << e.toStdString();
    ASSERT_TRUE(parseSimulationValue(&s, "strainLimit", "0.1").into(&e)) << e.toStdString();
    EXPECT_EQ(s.solverSubsteps, 16);
    EXPECT_EQ(s.solverIterations, 4);
    EXPECT_FALSE(s.longRange);
    EXPECT_EQ(s.strainLimit, 0.1);
    EXPECT_FALSE(parseSimulationValue(&s, "longRange", "maybe").into(&e));
    EXPECT_EQ(e, "simulation.longRange: \"maybe\" is not true or false");
    EXPECT_FALSE(parseSimulationValue(&s, "solverSubsteps", "1001").into(&e));
    EXPECT_EQ(e, "simulation.solverSubsteps: 1001 is out of range (1 to 1000)");
    EXPECT_TRUE(simulationKeyApplies("solverSubsteps", "xpbd"));
    EXPECT_FALSE(simulationKeyApplies("solverSubsteps", "rk4"));
    EXPECT_TRUE(simulationKeyApplies("solverIterations", "implicit"));
    EXPECT_TRUE(simulationKeyApplies("strainLimit", "euler"));
}
