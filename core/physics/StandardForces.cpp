#include "StandardForces.h"

#include "Cloth.h"
#include "Normals.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace telar::physics {

namespace {
double massOf(double invMass) {
    return invMass > 0.0 ? 1.0 / invMass : 0.0;
}
} // namespace

// --- GravityForce ---------------------------------------------------------------------

void GravityForce::accumulate(const StateView& s, const ForceContext& ctx,
                              std::span<Vec3> f) const {
    forEachRange(ctx, s.x.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
            f[i] += massOf(s.invMass[i]) * g_;
    });
}

// --- DragForce ------------------------------------------------------------------------

void DragForce::accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const {
    forEachRange(ctx, s.x.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
            f[i] -= (massProportional_ ? c_ * massOf(s.invMass[i]) : c_) * s.v[i];
    });
}

void DragForce::addJacobians(const StateView& s, const ForceContext& ctx, JacobianBlocks& j) const {
    forEachRange(ctx, s.x.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
            const double c = massProportional_ ? c_ * massOf(s.invMass[i]) : c_;
            j.dfdv.push_back({static_cast<Index>(i), static_cast<Index>(i), -c * Mat3::Identity()});
        }
    });
}

// --- ConstantForce ----------------------------------------------------------------------

void ConstantForce::accumulate(const StateView& s, const ForceContext& ctx,
                               std::span<Vec3> f) const {
    forEachRange(ctx, s.x.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
            f[i] += perMass_ ? Vec3(massOf(s.invMass[i]) * f_) : f_;
    });
}

// --- AttractorForce ---------------------------------------------------------------------

void AttractorForce::accumulate(const StateView& s, const ForceContext& ctx,
                                std::span<Vec3> f) const {
    const double eps2 = p_.softening * p_.softening;
    forEachRange(ctx, s.x.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
            const Vec3 r = p_.center - s.x[i];
            const double len = r.norm();
            if (len <= 0.0 || len > p_.maxRadius)
                continue;
            const double mag =
                p_.strength * massOf(s.invMass[i]) / std::pow(len * len + eps2, 0.5 * p_.falloff);
            f[i] += (mag / len) * r;
        }
    });
}

// --- WindForce --------------------------------------------------------------------------

void WindForce::setParams(const Params& p) {
    const bool scheduleChanged = p.seed != p_.seed || p.gusts != p_.gusts ||
                                 p.gustMeanInterval != p_.gustMeanInterval ||
                                 p.gustDuration != p_.gustDuration;
    p_ = p;
    if (scheduleChanged) {
        lulls_.clear();
        rngs_.clear();
        generatedUntil_.clear();
    }
}

bool WindForce::setControl(std::string_view key, double value) {
    if (key != "rampStart")
        return false;
    if (p_.rampStart != value) {
        Params p = p_;
        p.rampStart = value;
        setParams(p);
    }
    return true;
}

const std::vector<WindForce::Lull>& WindForce::schedule(int cloth, double t) const {
    const auto c = static_cast<std::size_t>(cloth);
    while (lulls_.size() <= c) {
        const std::uint64_t k = lulls_.size();
        lulls_.emplace_back();
        rngs_.emplace_back(p_.seed * 0x9E3779B97F4A7C15ull + (k + 1) * 0xD1B54A32D192ED03ull);
        generatedUntil_.push_back(0.0);
    }
    auto& list = lulls_[c];
    auto& rng = rngs_[c];
    const double mean = std::max(0.05, p_.gustMeanInterval);
    const double dur = std::max(0.05, p_.gustDuration);
    while (generatedUntil_[c] <= t + 10.0) {
        // gap ~ 0.3 s + exponential; lull length uniform in [0.5, 1.5]·duration
        const double gap = 0.3 - std::log(1.0 - rng.uniform()) * mean;
        const double len = dur * rng.uniform(0.5, 1.5);
        const double start = generatedUntil_[c] + gap;
        list.push_back({start, start + len});
        generatedUntil_[c] = start + len;
    }
    return list;
}

double WindForce::gustFactor(int cloth, double t) const {
    if (!p_.gusts)
        return 1.0;
    const auto& list = schedule(cloth, t);
    // binary search the lull containing t
    auto it = std::upper_bound(list.begin(), list.end(), t,
                               [](double tt, const Lull& l) { return tt < l.end; });
    if (it == list.end() || t < it->start)
        return 1.0;
    const double phase = (t - it->start) / (it->end - it->start); // 0..1
    // smooth dip: 1 → floor → 1 with a raised-cosine window, quick fall and recovery
    const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * phase);
    return 1.0 - (1.0 - p_.gustFloor) * w;
}

Vec3 WindForce::windAt(int cloth, double t) const {
    double ramp = 1.0;
    const double since = t - p_.rampStart;
    if (since < 0.0) {
        ramp = 0.0;
    } else if (p_.rampTime > 0.0 && since < p_.rampTime) {
        const double u = since / p_.rampTime;
        ramp = u * u * (3.0 - 2.0 * u);
    }
    Vec3 w = p_.velocity * (ramp * gustFactor(cloth, t));
    if (p_.turbulence > 0.0) {
        // Smooth, seeded wobble of speed and direction: a few incommensurate sines.
        const double ph = static_cast<double>((p_.seed + 7919u * (cloth + 1)) % 1000) * 0.00628;
        const double a = std::sin(1.3 * t + ph) + 0.5 * std::sin(3.1 * t + 2.0 * ph);
        const double b = std::sin(0.7 * t + 3.0 * ph) + 0.5 * std::sin(2.3 * t + ph);
        const double speed = w.norm();
        if (speed > 0.0) {
            Vec3 side = w.cross(Vec3::UnitY());
            if (side.norm() < 1e-9 * speed)
                side = w.cross(Vec3::UnitX());
            side.normalize();
            const Vec3 up = side.cross(w).normalized();
            w = w * (1.0 + 0.5 * p_.turbulence * a) +
                speed * p_.turbulence * (0.5 * b * side + 0.25 * a * up);
        }
    }
    return w;
}

void WindForce::accumulate(const StateView& s, const ForceContext& ctx, std::span<Vec3> f) const {
    for (std::size_t ci = 0; ci < ctx.cloths.size(); ++ci) {
        if (!affects(static_cast<int>(ci)))
            continue;
        const Cloth& cloth = ctx.cloths[ci];
        const Index n = cloth.count();
        normals_.resize(n);
        areas_.resize(n);
        computeNormals(cloth, s.x, normals_);
        computeVertexAreas(cloth, s.x, areas_);
        const Vec3 w = windAt(static_cast<int>(ci), s.t);
        for (Index k = 0; k < n; ++k) {
            const Index gi = cloth.first + k;
            const Vec3 rel = w - s.v[gi];
            const Vec3& nn = normals_[k];
            const double wn = rel.dot(nn);
            const Vec3 wt = rel - wn * nn;
            // quadratic pressure along the normal + quadratic skin friction along the surface
            f[gi] += areas_[k] *
                     (p_.normalCoeff * std::abs(wn) * wn * nn + p_.tangentCoeff * wt.norm() * wt);
        }
    }
}

} // namespace telar::physics
