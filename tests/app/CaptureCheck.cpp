// telar_capture_check --scene ID EARLY.png LATE.png [EMPTY.png]
// Checks two viewport captures of a scene: in each, the share of pixels off the sky
// gradient (the cloth, its props and the floor) is plausible, and the two differ (the
// cloth moved). With EMPTY (EARLY's scene and time rendered without the cloths, telar
// --hide-cloths) it also checks the share of the image the cloth itself covers.
// Prints the figures; exit 0 pass, 1 fail, 2 bad input.
#include "plugin/PluginRegistry.h"
#include "runner/Runner.h"
#include "scene/SceneDescription.h"

#include <QColor>
#include <QCoreApplication>
#include <QImage>

#include <algorithm>
#include <cstdio>

using namespace telar;

namespace {
/// Distance in RGB from c to the segment between the sky's two colours.
double skyDistance(QColor c, QColor top, QColor bottom) {
    const double ax = top.red(), ay = top.green(), az = top.blue();
    const double bx = bottom.red() - ax, by = bottom.green() - ay, bz = bottom.blue() - az;
    const double px = c.red() - ax, py = c.green() - ay, pz = c.blue() - az;
    const double len2 = bx * bx + by * by + bz * bz;
    const double t = std::clamp(len2 > 0 ? (px * bx + py * by + pz * bz) / len2 : 0.0, 0.0, 1.0);
    const double dx = px - t * bx, dy = py - t * by, dz = pz - t * bz;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double offSkyFraction(const QImage& img, QColor top, QColor bottom) {
    long long off = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (skyDistance(img.pixelColor(x, y), top, bottom) > 24.0)
                ++off;
    return double(off) / double(img.width() * img.height());
}

/// Share of pixels whose colour changed by more than 24 (max channel).
double changedFraction(const QImage& a, const QImage& b) {
    long long changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            const int d = std::max({std::abs(p.red() - q.red()), std::abs(p.green() - q.green()),
                                    std::abs(p.blue() - q.blue())});
            if (d > 24)
                ++changed;
        }
    return double(changed) / double(a.width() * a.height());
}
} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv); // QImage needs no display
    const QStringList args = app.arguments().mid(1);
    if ((args.size() != 4 && args.size() != 5) || args[0] != "--scene") {
        std::fprintf(stderr,
                     "usage: telar_capture_check --scene ID EARLY.png LATE.png [EMPTY.png]\n");
        return 2;
    }
    PluginRegistry reg;
    reg.scanDefault();
    QString error;
    Runner runner(reg);
    const Result<SceneDescription> d = makeDefaultDescription(reg, args[1]);
    if (!d.into(&error) || !runner.load(*d).into(&error)) {
        std::fprintf(stderr, "telar_capture_check: %s\n", qPrintable(error));
        return 2;
    }
    const QColor top(runner.look().skyTop), bottom(runner.look().skyBottom);
    const int count = int(args.size()) - 2;
    QImage images[3];
    for (int i = 0; i < count; ++i) {
        images[i] = QImage(args[2 + i]).convertToFormat(QImage::Format_RGB32);
        if (images[i].isNull()) {
            std::fprintf(stderr, "telar_capture_check: cannot read %s\n", qPrintable(args[2 + i]));
            return 2;
        }
    }
    if (images[0].size() != images[1].size() ||
        (count == 3 && images[2].size() != images[0].size())) {
        std::fprintf(stderr, "telar_capture_check: the captures differ in size\n");
        return 1;
    }
    bool ok = true;
    for (int i = 0; i < 2; ++i) {
        const double f = offSkyFraction(images[i], top, bottom);
        const bool plausible = f > 0.03 && f < 0.97;
        std::printf("%s: %.1f%% of pixels off the sky%s\n", qPrintable(args[2 + i]), 100 * f,
                    plausible ? "" : "  <-- implausible (expected 3%..97%)");
        ok = ok && plausible;
    }
    const double changed = changedFraction(images[0], images[1]);
    const bool moved = changed > 0.002;
    std::printf("changed between the captures: %.2f%% of pixels%s\n", 100 * changed,
                moved ? "" : "  <-- the captures are (nearly) identical");
    if (count == 3) {
        const double cloth = changedFraction(images[0], images[2]);
        const bool plausible = cloth > 0.005 && cloth < 0.9;
        std::printf("the cloth covers %.2f%% of the image%s\n", 100 * cloth,
                    plausible ? "" : "  <-- implausible (expected 0.5%..90%)");
        ok = ok && plausible;
    }
    return ok && moved ? 0 : 1;
}
