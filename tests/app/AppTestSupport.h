#pragma once
// Shared helpers of the app tests: the build's own plugins, a check that the scenes a test
// drives are there (a missing plugin fails the test, it does not skip it), a window that asks
// nothing, and a wait that keeps the event loop turning.
#include "MainWindow.h"
#include "plugin/PluginRegistry.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QStringList>

#include <gtest/gtest.h>

#include <initializer_list>

namespace telar::test {

/// The registry over the build tree's plugin folders (scanDefault), scanned once.
inline const PluginRegistry& registry() {
    static PluginRegistry* reg = [] {
        auto* r = new PluginRegistry;
        r->scanDefault();
        return r;
    }();
    return *reg;
}

/// The scene ids among `ids` that the registry lacks, joined with ", " ("" when none).
inline QString missingScenes(std::initializer_list<const char*> ids) {
    QStringList missing;
    for (const char* id : ids)
        if (!registry().scene(QString::fromLatin1(id)))
            missing << QString::fromLatin1(id);
    return missing.join(QStringLiteral(", "));
}

/// The window with its questions answered by the test (nothing modal opens): unsaved
/// changes are discarded, messages are collected instead of shown.
class QuietWindow : public desktop::MainWindow {
public:
    using desktop::MainWindow::MainWindow;
    QStringList messages;

protected:
    SaveChoice askSaveChanges() override { return SaveChoice::Discard; }
    void showMessage(const QString& title, const QString& text) override {
        messages << title + QStringLiteral(": ") + text;
    }
};

/// Turns the event loop for `ms` milliseconds (timers, queued frames, repaints).
inline void waitMs(int ms) {
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
}

} // namespace telar::test

/// Fails the current test (from a TEST body or SetUp) when a scene plugin it needs is missing.
#define TELAR_REQUIRE_SCENES(...)                                                                  \
    if (const QString missing_ = ::telar::test::missingScenes({__VA_ARGS__}); !missing_.isEmpty()) \
    FAIL() << "scene plugin(s) missing from the build: " << missing_.toStdString()
