// The viewport renders a physics::World built by hand (no plugins): run under Xvfb, Qt3D
// needs a real X server (Mesa llvmpipe).
#include "AppTestSupport.h"
#include "SceneInfo.h"
#include "Viewport.h"

#include "physics/ClothBuilder.h"
#include "physics/World.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QMatrix4x4>
#include <QTimer>
#include <QWindow>

#include <cmath>
#include <optional>
#include <utility>

using namespace telar;
using namespace telar::desktop;
using telar::test::project;

namespace {

/// Waits for the textures, then captures twice (the first capture may predate uploads).
std::optional<QImage> grab(Viewport& view, int timeoutMs = 20000) {
    std::optional<QImage> result;
    QElapsedTimer clock;
    clock.start();
    while (!view.texturesSettled() && clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    int captures = 0;
    bool pending = false;
    while (!result && clock.elapsed() < timeoutMs) {
        if (!pending) {
            pending = true;
            view.capture([&](const QImage& img) {
                pending = false;
                if (++captures >= 2)
                    result = img;
            });
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return result;
}

/// The fraction of pixels farther than `tol` (0..255 per channel) from the sky colours.
double nonSkyFraction(const QImage& img, QColor top, QColor bottom, int tol = 24) {
    const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
    long long off = 0;
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < rgb.width(); ++x) {
            const QColor c = rgb.pixelColor(x, y);
            // distance to the segment top–bottom in RGB
            const double ax = top.red(), ay = top.green(), az = top.blue();
            const double bx = bottom.red() - ax, by = bottom.green() - ay, bz = bottom.blue() - az;
            const double px = c.red() - ax, py = c.green() - ay, pz = c.blue() - az;
            const double len2 = bx * bx + by * by + bz * bz;
            double t = len2 > 0 ? (px * bx + py * by + pz * bz) / len2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            const double dx = px - t * bx, dy = py - t * by, dz = pz - t * bz;
            if (dx * dx + dy * dy + dz * dz > tol * tol)
                ++off;
        }
    return double(off) / double(rgb.width() * rgb.height());
}

} // namespace

TEST(Viewport, RendersHandBuiltClothInFrontOfSky) {
    physics::World w;
    physics::ClothBuilder b;
    b.width = 24;
    b.height = 16;
    b.sizeAlongU(1.5);
    b.origin = physics::Vec3(-0.75, 1.5, 0);
    b.pins = {{0, 0}, {23, 0}};
    b.addTo(w);
    w.finalize();

    SceneLook look;
    look.cloths.push_back(ClothLook{QString(), QStringLiteral("#c02020"), true});
    look.camera.position = physics::Vec3(0, 1.1, 3);
    look.camera.target = physics::Vec3(0, 1.0, 0);
    Prop pole;
    pole.kind = Prop::Kind::Cylinder;
    pole.a = physics::Vec3(-0.8, 0, 0);
    pole.b = physics::Vec3(-0.8, 1.6, 0);
    pole.radius = 0.03;
    look.props.push_back(pole);
    auto info = SceneInfo::fromWorld(w, look, {});
    ASSERT_EQ(info->cloths.size(), 1u);
    EXPECT_EQ(info->cloths[0].triangles.size(), std::size_t(2 * 23 * 15));

    Viewport view;
    view.resize(480, 320);
    view.show();
    view.setScene(info, true);
    view.setFrame(std::make_shared<FrameSnapshot>(snapshotOfWorld(w)));
    const auto image = grab(view);
    ASSERT_TRUE(image.has_value()) << "no capture within the timeout";
    image->save(QStringLiteral("viewport-handbuilt.png"));
    EXPECT_GT(image->width(), 100);
    const double fraction = nonSkyFraction(*image, QColor(look.skyTop), QColor(look.skyBottom));
    // The 1.5 m × 1 m cloth 3 m away at 45° fov covers roughly a quarter of the view.
    EXPECT_GT(fraction, 0.08);
    EXPECT_LT(fraction, 0.7);

    // The camera round-trips through CameraSpec.
    const CameraSpec c = view.camera();
    EXPECT_NEAR(c.position.y(), 1.1, 1e-4);
    EXPECT_NEAR(c.target.z(), 0.0, 1e-6);
}

// --- issue 18: picking, view modes, frame all ------------------------------------------------

namespace {

/// A 20 × 12 cloth of 1 m × 0.55 m hanging at x in [-0.5, 0.5], y in [0.7, 1.25], z = 0,
/// pinned at its two top corners, seen from 2.5 m in front.
struct HandScene {
    physics::World world;
    SceneLook look;
    SceneInfoPtr info;
    HandScene() {
        physics::ClothBuilder b;
        b.width = 20;
        b.height = 12;
        b.sizeAlongU(1.0);
        b.origin = physics::Vec3(-0.5, 1.25, 0);
        b.pins = {{0, 0}, {19, 0}};
        b.addTo(world);
        world.finalize();
        look.cloths.push_back(ClothLook{QString(), QStringLiteral("#c02020"), true});
        look.camera.position = physics::Vec3(0.3, 1.2, 2.5);
        look.camera.target = physics::Vec3(0, 1.0, 0);
        info = SceneInfo::fromWorld(world, look, {});
    }
    physics::Vec3 particle(int i, int j) const {
        return world.state().x[world.cloths()[0].global(i, j)];
    }
};

void showScene(Viewport& view, const HandScene& scene) {
    view.resize(480, 320);
    view.show();
    view.setScene(scene.info, true);
    view.setFrame(std::make_shared<FrameSnapshot>(snapshotOfWorld(scene.world)));
    view.setHomeCamera(scene.look.camera);
    view.resetView();
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < 300)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
}

} // namespace

TEST(Viewport, APixelPicksTheParticleDrawnThereAndAPixelBesideTheClothPicksNothing) {
    HandScene scene;
    Viewport view;
    showScene(view, scene);
    const auto image = grab(view);
    ASSERT_TRUE(image.has_value());
    const QImage rgb = image->convertToFormat(QImage::Format_RGB32);
    int picked = 0;
    for (const auto& [i, j] : {std::pair{3, 2}, {10, 6}, {17, 9}, {1, 10}, {12, 11}}) {
        const QPointF px = project(view, scene.particle(i, j));
        ASSERT_TRUE(QRectF(QPointF(0, 0), QSizeF(view.window3D()->size())).contains(px));
        const std::optional<ClothHit> hit = view.pickAt(px);
        ASSERT_TRUE(hit.has_value())
            << "particle (" << i << ", " << j << ") at " << px.x() << ", " << px.y();
        EXPECT_EQ(hit->cloth, 0);
        EXPECT_EQ(hit->column, i);
        EXPECT_EQ(hit->row, j);
        EXPECT_LT((hit->point - scene.particle(i, j)).norm(), 1e-3);
        // And the capture shows cloth there (red), not sky: picking follows what is drawn.
        // The capture may be scaled from the window (device pixel ratio). On the border a
        // pixel is half sky: inside particles only.
        const double sx = double(rgb.width()) / view.window3D()->width();
        const QColor c = rgb.pixelColor(int(px.x() * sx), int(px.y() * sx));
        if (i > 0 && i < 19 && j > 0 && j < 11) {
            EXPECT_GT(c.red(), c.blue() + 40) << "pixel " << px.x() << ", " << px.y();
        }
        ++picked;
    }
    EXPECT_EQ(picked, 5);
    // Beside the cloth (left of its left edge, at mid height): sky, nothing picked.
    const QPointF beside = project(view, physics::Vec3(-0.8, 1.0, 0.0));
    EXPECT_FALSE(view.pickAt(beside).has_value());
    // The ray through a pixel passes through the point drawn there.
    const physics::Vec3 p = scene.particle(10, 6);
    const Ray ray = view.rayAt(project(view, p));
    EXPECT_LT((p - ray.origin).cross(ray.direction).norm(), 1e-4);
}

TEST(Viewport, ViewModesDrawTheClothDifferently) {
    HandScene scene;
    Viewport view;
    showScene(view, scene);
    auto coverage = [&](ViewMode mode) {
        view.setViewMode(mode);
        const auto image = grab(view);
        EXPECT_TRUE(image.has_value());
        if (image)
            image->save(QStringLiteral("viewport-mode-%1.png").arg(viewModeName(mode)));
        return image
                   ? nonSkyFraction(*image, QColor(scene.look.skyTop), QColor(scene.look.skyBottom))
                   : 0.0;
    };
    const double shaded = coverage(ViewMode::Shaded);
    const double wire = coverage(ViewMode::Wireframe);
    const double points = coverage(ViewMode::Particles);
    const double springs = coverage(ViewMode::Springs);
    const double strain = coverage(ViewMode::Strain);
    // The surface covers the cloth's area; its edges, particles and springs only part of it;
    // the strain map the same area as the surface.
    EXPECT_GT(shaded, 0.05);
    EXPECT_LT(wire, 0.8 * shaded);
    EXPECT_GT(wire, 0.01);
    EXPECT_LT(points, 0.8 * shaded);
    EXPECT_GT(points, 0.002);
    EXPECT_GT(springs, wire) << "the springs add bending lines to the triangles' edges";
    EXPECT_NEAR(strain, shaded, 0.25 * shaded);
    // The cloth at rest is unstrained: the map is blue where the cloth is.
    view.setViewMode(ViewMode::Strain);
    const auto image = grab(view);
    ASSERT_TRUE(image.has_value());
    const QPointF px = project(view, scene.particle(10, 6));
    const double sx = double(image->width()) / view.window3D()->width();
    const QColor c = image->pixelColor(int(px.x() * sx), int(px.y() * sx));
    EXPECT_GT(c.blue(), c.red() + 60) << c.name().toStdString();
    EXPECT_EQ(view.viewMode(), ViewMode::Strain);
}

TEST(Viewport, TheStrainColoursRunFromBlueAtRestToRedAtTheTop) {
    const auto rest = strainColor(0.0), compressed = strainColor(-0.2);
    const auto top = strainColor(kStrainMapTop), over = strainColor(1.0);
    EXPECT_GT(rest[2], rest[0] + 0.5);
    EXPECT_EQ(rest, compressed);
    EXPECT_GT(top[0], top[2] + 0.5);
    EXPECT_EQ(top, over);
    EXPECT_EQ(strainColor(std::nan("")), top) << "a broken value shows as the worst";
    ViewMode m = ViewMode::Shaded;
    for (const char* name : {"shaded", "wireframe", "particles", "springs", "strain"}) {
        ASSERT_TRUE(viewModeFromName(QString::fromLatin1(name), &m));
        EXPECT_EQ(viewModeName(m), QString::fromLatin1(name));
    }
    EXPECT_FALSE(viewModeFromName(QStringLiteral("xray"), &m));
}

TEST(Viewport, FrameAllBringsEveryParticleIntoViewFromFarAndFromInside) {
    HandScene scene;
    Viewport view;
    showScene(view, scene);
    auto allInView = [&] {
        const QSizeF s(view.window3D()->size());
        for (int j = 0; j < 12; ++j)
            for (int i = 0; i < 20; ++i) {
                const QPointF p = project(view, scene.particle(i, j));
                if (p.x() < 0 || p.y() < 0 || p.x() > s.width() || p.y() > s.height())
                    return false;
            }
        return true;
    };
    for (const auto& [position, target] :
         {std::pair{physics::Vec3(40, 30, 60), physics::Vec3(35, 30, 55)},
          std::pair{physics::Vec3(0, 1, 0.1), physics::Vec3(0, 1, -1)}}) {
        CameraSpec c;
        c.position = position;
        c.target = target;
        view.setCamera(c);
        EXPECT_FALSE(allInView());
        const physics::Vec3 dir = (c.position - c.target).normalized();
        view.frameAll();
        EXPECT_TRUE(allInView());
        const CameraSpec after = view.camera();
        EXPECT_LT(((after.position - after.target).normalized() - dir).norm(), 1e-4)
            << "the direction of view is kept";
        EXPECT_LT((after.position - after.target).norm(), 4.0) << "as close as fits";
    }
}

TEST(Viewport, ForcesAreDrawnAsArrowsAWindOneAndAnAttractorSixInward) {
    HandScene scene;
    Viewport view;
    showScene(view, scene);
    SceneDescription d;
    ForceInstance wind;
    wind.id = QStringLiteral("wind");
    wind.values = {{QStringLiteral("velocity"), QVariantList{6.0, 0.0, 0.0}}};
    ForceInstance attractor;
    attractor.id = QStringLiteral("attractor");
    attractor.values = {{QStringLiteral("center"), QVariantList{0.0, 1.0, 0.5}},
                        {QStringLiteral("strength"), -2.0}};
    ForceInstance off = wind;
    off.enabled = false;
    ForceInstance gravity;
    gravity.id = QStringLiteral("gravity");
    d.forces = {wind, attractor, off, gravity};
    const std::vector<Viewport::ForceMarker> markers = Viewport::forceMarkers(d);
    ASSERT_EQ(markers.size(), 2u) << "a disabled force and gravity get none";
    EXPECT_EQ(markers[0].vector, physics::Vec3(6, 0, 0));
    EXPECT_TRUE(markers[1].pushes) << "a negative strength pushes";
    view.setForceMarkers(markers);
    EXPECT_EQ(view.forceArrowCount(), 7u);
    const auto with = grab(view);
    view.setForceMarkersVisible(false);
    const auto without = grab(view);
    ASSERT_TRUE(with && without);
    EXPECT_GT(nonSkyFraction(*with, QColor(scene.look.skyTop), QColor(scene.look.skyBottom)),
              nonSkyFraction(*without, QColor(scene.look.skyTop), QColor(scene.look.skyBottom)))
        << "the arrows are drawn";
}
