// libFuzzer target: SceneFile::parse on arbitrary bytes with a registry of the test
// plugins (and this build's real plugins). A parsed description must serialize to bytes
// that parse and serialize to the same bytes again.
#include "plugin/PluginRegistry.h"
#include "scene/SceneFile.h"

#include <QByteArray>
#include <QCoreApplication>

#include <cstdint>
#include <cstdio>

using namespace telar;

namespace {
PluginRegistry* gRegistry = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    static QCoreApplication app(*argc, *argv); // plugin loading wants an application
    gRegistry = new PluginRegistry;
    gRegistry->scanFolder(QStringLiteral(TELAR_FUZZ_PLUGIN_DIR));
    gRegistry->scanFolder(QStringLiteral(TELAR_PLUGIN_BUILD_DIR));
    if (gRegistry->scenes().isEmpty()) {
        std::fprintf(stderr, "fuzz_scene_file: no scene plugin found in %s\n",
                     TELAR_FUZZ_PLUGIN_DIR);
        return 1;
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), qsizetype(size));
    const Result<SceneFile::Contents> r =
        SceneFile::parse(bytes, QStringLiteral("fuzz.telar"), *gRegistry);
    if (!r.ok()) {
        if (r.error().isEmpty())
            __builtin_trap(); // a refusal must say why
        return 0;
    }
    // serialize() fills what the input left out (the plugin's version, defaults), so the
    // property is a fixed point: what it writes reads back to a description that writes
    // the same bytes again.
    const QByteArray again = SceneFile::serialize(r->description, *gRegistry);
    const Result<SceneFile::Contents> r2 =
        SceneFile::parse(again, QStringLiteral("again.telar"), *gRegistry);
    if (!r2.ok() || SceneFile::serialize(r2->description, *gRegistry) != again) {
        std::fprintf(stderr, "round trip failed: %s\n%s\n", qPrintable(r2.error()),
                     again.constData());
        __builtin_trap();
    }
    return 0;
}
