#include "Cantilever.h"

#include "ClothBuilder.h"
#include "Integrator.h"
#include "StandardForces.h"
#include "World.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace telar::physics {

namespace {

double weightPerArea(const CantileverSetup& s) {
    return s.fabric.arealDensity * s.gravity;
}

double bendingRigidity(const CantileverSetup& s) {
    return s.alongWeft ? s.fabric.bendingWeft : s.fabric.bendingWarp;
}

void validate(const CantileverSetup& s) {
    if (const std::string why = s.fabric.check(); !why.empty())
        throw std::invalid_argument("fabric: " + why);
    if (!(bendingRigidity(s) > 0.0))
        throw std::invalid_argument("fabric: the cantilever needs a bending rigidity > 0");
    if (!(s.spacing >= 5e-4 && s.spacing <= 0.05))
        throw std::invalid_argument("spacing must be between 0.5 and 50 mm");
    if (!(s.stripWidth > 0.0) || !std::isfinite(s.stripWidth))
        throw std::invalid_argument("strip width must be > 0");
    if (!(s.angleDegrees > 5.0 && s.angleDegrees < 80.0))
        throw std::invalid_argument("angle must be between 5° and 80°");
    if (!(s.gravity > 0.0) || !std::isfinite(s.gravity))
        throw std::invalid_argument("gravity must be > 0");
    if (!makeIntegrator(s.solver))
        throw std::invalid_argument("unknown solver '" + s.solver + "'");
    if (!s.model.empty()) {
        if (!s.modelForce)
            throw std::invalid_argument("model '" + s.model + "': no force to make it");
        if (!isExplicitIntegrator(s.solver))
            throw std::invalid_argument("model '" + s.model +
                                        "' needs an explicit solver (rk4), not '" + s.solver + "'");
    }
}

} // namespace

double cantileverTipAngle(const CantileverSetup& s, double overhang, long* stepsTaken) {
    // Columns at x = (i − 1/2) h: the pinned pair at ∓h/2 holds the slope 0 at the edge
    // x = 0, and the tip at (n − 3/2) h = the overhang.
    const int n = std::max(4, static_cast<int>(std::lround(overhang / s.spacing + 1.5)));
    const double h = overhang / (n - 1.5);
    const int rows = std::max(2, static_cast<int>(std::lround(s.stripWidth / s.spacing)) + 1);
    const double hv = s.stripWidth / (rows - 1);
    World w;
    ClothBuilder b;
    b.name = "strip";
    Fabric f = s.fabric;
    if (s.alongWeft) { // the strip's length along the weft: swap the directions
        std::swap(f.tensileWarp, f.tensileWeft);
        std::swap(f.bendingWarp, f.bendingWeft);
    }
    b.fabric = f;
    b.model = s.model;
    b.width = n;
    b.height = rows;
    b.spacing = h;
    b.spacingV = hv;
    b.origin = Vec3(-0.5 * h, 0.0, -0.5 * s.stripWidth);
    b.u = Vec3(1, 0, 0);
    b.v = Vec3(0, 0, 1);
    for (int j = 0; j < rows; ++j) {
        b.pins.emplace_back(0, j);
        b.pins.emplace_back(1, j);
    }
    b.addTo(w);
    if (!s.model.empty())
        w.addForce(s.modelForce());
    w.addForce(std::make_unique<GravityForce>(Vec3(0, -s.gravity, 0)));
    // Its first bending mode (a uniform cantilever, small deflection): ω = 3.52 √(B / (ρ l⁴));
    // damped near critically, so that it settles well within the run.
    const double omega =
        3.516 * std::sqrt(bendingRigidity(s) / (s.fabric.arealDensity * std::pow(overhang, 4)));
    w.addForce(std::make_unique<DragForce>(2.0 * omega, true));
    SolverSettings settings;
    settings.substeps = 8;
    w.setIntegrator(makeIntegrator(s.solver, settings));
    w.finalize();
    const double period = 2.0 * std::numbers::pi / omega;
    double dt = std::min(1.0 / 120.0, period / 40.0);
    if (isExplicitIntegrator(s.solver))
        dt = std::min(dt, explicitStepBound(f, std::min(h, hv), !s.model.empty()));
    const int steps = static_cast<int>(std::ceil(6.0 * period / dt)) + 60;
    for (int k = 0; k < steps; ++k) {
        if (stepsTaken)
            ++*stepsTaken;
        if (w.step(dt))
            return std::nan("");
    }
    double tx = 0.0, ty = 0.0;
    const Cloth& c = w.cloths()[0];
    for (int j = 0; j < rows; ++j) {
        tx += w.state().x[c.global(n - 1, j)].x();
        ty += w.state().x[c.global(n - 1, j)].y();
    }
    return std::atan2(-ty, tx) * 180.0 / std::numbers::pi;
}

CantileverResult measureCantilever(const CantileverSetup& s) {
    validate(s);
    CantileverResult r;
    const double wgt = weightPerArea(s);
    r.expectedLength = std::cbrt(bendingRigidity(s) / wgt);
    // The tip's angle grows with the overhang: bracket it around Peirce's l = 2c, then bisect.
    double lo = 0.8 * r.expectedLength, hi = 3.0 * r.expectedLength;
    auto angle = [&](double l) {
        ++r.simulations;
        const double a = cantileverTipAngle(s, l, &r.steps);
        if (std::isnan(a))
            r.healthy = false;
        return a;
    };
    double aLo = angle(lo), aHi = angle(hi);
    for (int k = 0; k < 8 && r.healthy && aLo > s.angleDegrees; ++k)
        aLo = angle(lo *= 0.6);
    for (int k = 0; k < 8 && r.healthy && aHi < s.angleDegrees; ++k)
        aHi = angle(hi *= 1.5);
    while (r.healthy && hi - lo > s.tolerance && r.simulations < 60) {
        const double mid = 0.5 * (lo + hi);
        const double a = angle(mid);
        (a < s.angleDegrees ? lo : hi) = mid;
        (a < s.angleDegrees ? aLo : aHi) = a;
    }
    // Linear interpolation within the last bracket.
    const double t = aHi > aLo ? (s.angleDegrees - aLo) / (aHi - aLo) : 0.5;
    r.overhang = lo + std::clamp(t, 0.0, 1.0) * (hi - lo);
    r.tipAngleDegrees = aLo + std::clamp(t, 0.0, 1.0) * (aHi - aLo);
    r.bendingLength = 0.5 * r.overhang;
    r.flexuralRigidity = wgt * std::pow(r.bendingLength, 3);
    return r;
}

} // namespace telar::physics
