#pragma once
// Shared helpers of the app tests: the build's own plugins, a check that the scenes a test
// drives are there (a missing plugin fails the test, it does not skip it), a window that asks
// nothing, and a wait that keeps the event loop turning.
#include "MainWindow.h"
#include "Viewport.h"
#include "plugin/PluginRegistry.h"

#include <QMatrix4x4>
#include <QPointF>
#include <QWindow>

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

/// Where the viewport's camera draws point p, in its 3D window's pixels: Qt's own
/// perspective and look-at matrices (what Qt 3D's camera uses), not the picking code's ray.
inline QPointF project(const desktop::Viewport& view, const physics::Vec3& p) {
    const CameraSpec c = view.camera();
    const QSize s = view.window3D()->size();
    QMatrix4x4 m;
    m.perspective(float(c.fovDegrees), float(s.width()) / float(s.height()), 0.05f, 100.0f);
    m.lookAt(QVector3D(float(c.position.x()), float(c.position.y()), float(c.position.z())),
             QVector3D(float(c.target.x()), float(c.target.y()), float(c.target.z())),
             QVector3D(0, 1, 0));
    const QVector3D ndc = m.map(QVector3D(float(p.x()), float(p.y()), float(p.z())));
    return QPointF((ndc.x() + 1.0) / 2.0 * s.width(), (1.0 - ndc.y()) / 2.0 * s.height());
}

} // namespace telar::test

/// Fails the current test (from a TEST body or SetUp) when a scene plugin it needs is missing.
#define TELAR_REQUIRE_SCENES(...)                                                                  \
    if (const QString missing_ = ::telar::test::missingScenes({__VA_ARGS__}); !missing_.isEmpty()) \
    FAIL() << "scene plugin(s) missing from the build: " << missing_.toStdString()
