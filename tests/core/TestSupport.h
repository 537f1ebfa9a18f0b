#pragma once
// Shared helpers of the core tests.
#include "plugin/PluginRegistry.h"

#include <QString>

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

} // namespace telar::test
