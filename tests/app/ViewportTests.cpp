// The viewport renders a physics::World built by hand (no plugins): run under Xvfb, Qt3D
// needs a real X server (Mesa llvmpipe).
#include "SceneInfo.h"
#include "Viewport.h"

#include "physics/ClothBuilder.h"
#include "physics/World.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QTimer>

#include <optional>

using namespace telar;
using namespace telar::desktop;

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
