#pragma once
// Shared helpers of the core tests.
#include "plugin/PluginRegistry.h"
#include "scene/SceneDescription.h"

#include <gtest/gtest.h>

#include <QString>

#include <string>

namespace telar::test {

/// A registry with the test plugins only (test-cloth, test-push, test-wind).
inline const PluginRegistry& testRegistry() {
    static PluginRegistry* reg = [] {
        auto* r = new PluginRegistry;
        r->scanFolder(QStringLiteral(TELAR_TEST_PLUGIN_DIR));
        return r;
    }();
    return *reg;
}

/// gtest prints a QString as bytes: compare and print std::string.
inline std::string str(const QString& s) {
    return s.toStdString();
}

/// The test-cloth scene at its defaults (with test-push and test-wind).
inline SceneDescription testClothDefaults() {
    SceneDescription d;
    QString e;
    const Result<SceneDescription> made =
        makeDefaultDescription(testRegistry(), QStringLiteral("test-cloth"));
    if (made)
        d = *made;
    EXPECT_TRUE(made.into(&e)) << e.toStdString();
    return d;
}

/// The build tree's plugin folder: the first of the default folders.
inline const QString& realPluginFolder() {
    static const QString f = PluginRegistry::defaultFolders().value(0);
    return f;
}

/// A registry with the project's own plugins from the build tree (the six scenes, the five
/// forces); a test that needs one fails when it is missing, it does not skip.
inline const PluginRegistry& realRegistry() {
    static PluginRegistry* reg = [] {
        auto* r = new PluginRegistry;
        r->scanFolder(realPluginFolder());
        return r;
    }();
    return *reg;
}

} // namespace telar::test
