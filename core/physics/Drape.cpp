#include "Drape.h"

#include "ClothBuilder.h"
#include "Integrator.h"
#include "StandardForces.h"
#include "World.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace telar::physics {

namespace {

/// Coverage of the projected triangles on a square pixel grid centred on the origin.
struct Raster {
    double pixel = 0.001, half = 0.0; // m; the grid spans [−half, half]²
    int n = 0;
    std::vector<std::uint8_t> covered;

    Raster(std::span<const Vec3> x, std::span<const std::array<Index, 3>> tris, double px)
        : pixel(px) {
        double extent = 0.0;
        for (const auto& t : tris)
            for (const Index k : t)
                extent = std::max({extent, std::abs(x[k].x()), std::abs(x[k].z())});
        half = extent + 2.0 * pixel;
        n = static_cast<int>(std::ceil(2.0 * half / pixel));
        covered.assign(static_cast<std::size_t>(n) * n, 0);
        for (const auto& t : tris) {
            const double ax = x[t[0]].x(), az = x[t[0]].z(), bx = x[t[1]].x(), bz = x[t[1]].z(),
                         cx = x[t[2]].x(), cz = x[t[2]].z();
            const double area2 = (bx - ax) * (cz - az) - (cx - ax) * (bz - az);
            if (std::abs(area2) < 1e-18)
                continue; // seen edge-on: no shadow of its own
            const int i0 = std::max(0, cell(std::min({ax, bx, cx}))),
                      i1 = std::min(n - 1, cell(std::max({ax, bx, cx})));
            const int j0 = std::max(0, cell(std::min({az, bz, cz}))),
                      j1 = std::min(n - 1, cell(std::max({az, bz, cz})));
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i) {
                    const double px0 = centre(i), pz0 = centre(j);
                    const double w0 = ((bx - px0) * (cz - pz0) - (cx - px0) * (bz - pz0)) / area2;
                    const double w1 = ((cx - px0) * (az - pz0) - (ax - px0) * (cz - pz0)) / area2;
                    const double w2 = 1.0 - w0 - w1;
                    if (w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0)
                        covered[static_cast<std::size_t>(j) * n + i] = 1;
                }
        }
    }
    int cell(double v) const { return static_cast<int>(std::floor((v + half) / pixel)); }
    double centre(int i) const { return -half + (i + 0.5) * pixel; }
    bool at(double px, double pz) const {
        const int i = cell(px), j = cell(pz);
        return i >= 0 && j >= 0 && i < n && j < n && covered[static_cast<std::size_t>(j) * n + i];
    }
};

} // namespace

double shadowArea(std::span<const Vec3> x, std::span<const std::array<Index, 3>> triangles,
                  double pixel) {
    const Raster r(x, triangles, pixel);
    const auto count = std::count(r.covered.begin(), r.covered.end(), std::uint8_t{1});
    return static_cast<double>(count) * pixel * pixel;
}

std::vector<double> shadowProfile(std::span<const Vec3> x,
                                  std::span<const std::array<Index, 3>> triangles, double pixel) {
    const Raster r(x, triangles, pixel);
    std::vector<double> profile(360, 0.0);
    const double step = 0.5 * pixel;
    for (int d = 0; d < 360; ++d) {
        const double a = d * std::numbers::pi / 180.0, ca = std::cos(a), sa = std::sin(a);
        for (double rad = 0.0; rad < r.half * 1.5; rad += step)
            if (r.at(rad * ca, rad * sa))
                profile[static_cast<std::size_t>(d)] = rad;
    }
    return profile;
}

int countNodes(std::span<const double> profile, double prominence) {
    const int n = static_cast<int>(profile.size());
    if (n < 8)
        return 0;
    const int half = std::max(1, n * 7 / 360);
    std::vector<double> s(static_cast<std::size_t>(n), 0.0);
    for (int k = 0; k < n; ++k) {
        double sum = 0.0;
        for (int d = -half; d <= half; ++d)
            sum += profile[static_cast<std::size_t>((k + d + n) % n)];
        s[static_cast<std::size_t>(k)] = sum / (2 * half + 1);
    }
    auto at = [&](int k) { return s[static_cast<std::size_t>((k % n + n) % n)]; };
    int nodes = 0;
    for (int k = 0; k < n; ++k) {
        // A maximum (plateaus counted once, at their first sample).
        if (!(at(k) > at(k - 1) && at(k) >= at(k + 1)))
            continue;
        // The lowest point on each side before a higher value: its prominence.
        double leftMin = at(k), rightMin = at(k);
        for (int d = 1; d < n && at(k - d) <= at(k); ++d)
            leftMin = std::min(leftMin, at(k - d));
        for (int d = 1; d < n && at(k + d) <= at(k); ++d)
            rightMin = std::min(rightMin, at(k + d));
        if (at(k) - std::max(leftMin, rightMin) >= prominence)
            ++nodes;
    }
    return nodes;
}

DrapeResult measureDrape(const DrapeSetup& s) {
    if (const std::string why = s.fabric.check(); !why.empty())
        throw std::invalid_argument("fabric: " + why);
    if (!(s.spacing >= 0.002 && s.spacing <= 0.03))
        throw std::invalid_argument("spacing must be between 2 and 30 mm");
    if (!(s.discDiameter > 0.0) || !(s.specimenDiameter > s.discDiameter + 4.0 * s.spacing))
        throw std::invalid_argument("the specimen must reach beyond the disc by a few spacings");
    if (!(s.gravity > 0.0) || !std::isfinite(s.gravity) || !(s.duration >= 0.0))
        throw std::invalid_argument("gravity must be > 0 and the duration ≥ 0");
    if (!makeIntegrator(s.solver))
        throw std::invalid_argument("unknown solver '" + s.solver + "'");
    if (!s.model.empty()) {
        if (!s.modelForce)
            throw std::invalid_argument("model '" + s.model + "': no force to make it");
        if (!isExplicitIntegrator(s.solver))
            throw std::invalid_argument("model '" + s.model +
                                        "' needs an explicit solver (rk4), not '" + s.solver + "'");
    }
    const double R = 0.5 * s.specimenDiameter, Rd = 0.5 * s.discDiameter, h = s.spacing;
    // An even number of cells across, centred: the grid is symmetric about both axes.
    const int cellsAcross = 2 * static_cast<int>(std::ceil(R / h));
    const int n = cellsAcross + 1;
    ClothBuilder b;
    b.name = "specimen";
    b.width = b.height = n;
    b.spacing = h;
    b.origin = Vec3(-0.5 * cellsAcross * h, 0.0, -0.5 * cellsAcross * h);
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, 0, 1);
    b.fabric = s.fabric;
    b.model = s.model;
    b.keepCells.assign(static_cast<std::size_t>(cellsAcross) * cellsAcross, 0);
    int kept = 0;
    for (int j = 0; j < cellsAcross; ++j)
        for (int i = 0; i < cellsAcross; ++i) {
            const double cx = (i + 0.5) * h - 0.5 * cellsAcross * h;
            const double cz = (j + 0.5) * h - 0.5 * cellsAcross * h;
            if (cx * cx + cz * cz <= R * R) {
                b.keepCells[static_cast<std::size_t>(j) * cellsAcross + i] = 1;
                ++kept;
            }
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double px = i * h - 0.5 * cellsAcross * h, pz = j * h - 0.5 * cellsAcross * h;
            if (px * px + pz * pz <= Rd * Rd)
                b.pins.emplace_back(i, j);
        }
    World w;
    b.addTo(w);
    // A real specimen is never perfectly flat: a seeded ±0.05 mm jitter of the free
    // particles' heights keeps a symmetric start (a symmetric integrator, such as the
    // explicit ones, from the exact flat grid) from keeping the grid's four-fold symmetry and
    // settling into four folds. The same on every run and thread count.
    std::uint64_t z = 0x9E3779B97F4A7C15ull; // xorshift64
    for (std::size_t p = 0; p < w.state().x.size(); ++p) {
        z ^= z << 13;
        z ^= z >> 7;
        z ^= z << 17;
        if (w.state().invMass[p] > 0.0)
            w.state().x[p].y() += 1e-4 * (static_cast<double>(z >> 11) * 0x1p-53 - 0.5);
    }
    if (!s.model.empty())
        w.addForce(s.modelForce());
    w.addForce(std::make_unique<GravityForce>(Vec3(0, -s.gravity, 0)));
    // The overhang beyond the disc as a cantilever: its first mode ω = 3.52 √(B / (ρ L⁴)),
    // damped near critically.
    const double overhang = R - Rd;
    const double bMin = std::max(1e-9, std::min(s.fabric.bendingWarp, s.fabric.bendingWeft));
    const double omega = 3.516 * std::sqrt(bMin / (s.fabric.arealDensity * std::pow(overhang, 4)));
    w.addForce(std::make_unique<DragForce>(std::max(2.0 * omega, 2.0), true));
    SolverSettings settings;
    settings.substeps = 8;
    settings.longRange = false; // the particles outside the cut are held: no tethers to them
    settings.multilevel = false;
    w.setIntegrator(makeIntegrator(s.solver, settings));
    w.finalize();
    const double period = 2.0 * std::numbers::pi / std::max(omega, 1.0);
    const double duration = s.duration > 0.0 ? s.duration : std::clamp(6.0 * period, 3.0, 12.0);
    double dt = 1.0 / 120.0;
    if (isExplicitIntegrator(s.solver))
        dt = std::min(dt, explicitStepBound(s.fabric, h, !s.model.empty()));
    DrapeResult r;
    const int steps = static_cast<int>(std::ceil(duration / dt));
    for (int k = 0; k < steps; ++k) {
        if (const std::optional<HealthIssue> bad = w.step(dt)) {
            r.healthy = false;
            r.issue = bad->message();
            break;
        }
        r.simulated += dt;
        ++r.steps;
    }
    const Cloth& c = w.cloths()[0];
    std::vector<std::array<Index, 3>> tris;
    tris.reserve(c.triangles.size());
    for (const auto& t : c.triangles)
        tris.push_back({c.first + t[0], c.first + t[1], c.first + t[2]});
    const double pixel = std::min(0.001, 0.25 * h);
    r.shadowArea = shadowArea(w.state().x, tris, pixel);
    r.specimenArea = kept * h * h;
    r.discArea = std::numbers::pi * Rd * Rd;
    r.drapeCoefficient = (r.shadowArea - r.discArea) / (r.specimenArea - r.discArea);
    r.profile = shadowProfile(w.state().x, tris, pixel);
    // A fold stands out of the outline by more than a spacing and 2 % of the overhang.
    r.nodes = countNodes(r.profile, std::max(h, 0.02 * overhang));
    return r;
}

} // namespace telar::physics
