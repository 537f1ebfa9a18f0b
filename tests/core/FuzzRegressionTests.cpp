// Every seed of the fuzz corpora and every input the fuzzers ever found to crash
// (tests/fuzz/regressions/) goes through the reader / parser here, under the normal test
// build: none may crash, and every refusal must say why.
#include "TestSupport.h"

#include "plugin/PluginRegistry.h"
#include "recording/RecordingReader.h"
#include "scene/SceneFile.h"

#include <QDir>
#include <QFile>

#include <gtest/gtest.h>

using namespace telar;

namespace {
QStringList filesIn(const QStringList& folders) {
    QStringList out;
    for (const QString& f : folders) {
        QDir d(QStringLiteral(TELAR_FUZZ_DIR) + "/" + f);
        for (const QString& name : d.entryList(QDir::Files, QDir::Name))
            if (!name.startsWith('.') && name != "README.md")
                out << d.filePath(name);
    }
    return out;
}
/// The test plugins and the real plugins of this build, as the scene fuzzer has them.
const PluginRegistry& fuzzRegistry() {
    static PluginRegistry* reg = [] {
        auto* r = new PluginRegistry;
        r->scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
        r->scanFolder(QStringLiteral(TELAR_PLUGIN_BUILD_DIR));
        return r;
    }();
    return *reg;
}
QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
} // namespace

TEST(FuzzRegressions, RecordingInputsNeverCrash) {
    const QStringList files = filesIn({"corpus/recording", "regressions/recording"});
    EXPECT_GE(files.size(), 3);
    for (const QString& path : files) {
        SCOPED_TRACE(path.toStdString());
        RecordingReader r;
        if (!r.openBytes(readAll(path), QFileInfo(path).fileName())) {
            EXPECT_FALSE(r.error().isEmpty());
            continue;
        }
        FrameSnapshot f;
        for (std::uint64_t k = 0; k < r.frameCount(); ++k)
            EXPECT_TRUE(r.readFrame(k, &f));
    }
}

TEST(FuzzRegressions, SceneInputsNeverCrash) {
    const QStringList files = filesIn({"corpus/scene", "regressions/scene"});
    EXPECT_GE(files.size(), 3);
    for (const QString& path : files) {
        SCOPED_TRACE(path.toStdString());
        const auto r = SceneFile::parse(readAll(path), QFileInfo(path).fileName(), fuzzRegistry());
        if (!r.ok()) {
            EXPECT_FALSE(r.error().isEmpty());
            continue;
        }
        const QByteArray bytes = SceneFile::serialize(r->description, fuzzRegistry());
        const auto again = SceneFile::parse(bytes, "again.telar", fuzzRegistry());
        ASSERT_TRUE(again.ok()) << again.error().toStdString();
        EXPECT_EQ(SceneFile::serialize(again->description, fuzzRegistry()), bytes);
    }
}
