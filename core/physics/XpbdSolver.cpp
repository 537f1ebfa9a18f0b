#include "XpbdSolver.h"

#include "Parallel.h"
#include "SpringSet.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace telar::physics {

namespace {
/// Below this many constraints a sweep runs on one thread: a colour then holds too few
/// constraints to pay for a barrier.
constexpr std::size_t kXpbdParallelThreshold = 8192;
} // namespace

XpbdSolver::XpbdSolver(const SolverSettings& s)
    : substeps_(s.substeps > 0 ? s.substeps : 8), iterations_(s.iterations > 0 ? s.iterations : 1),
      longRange_(s.longRange), tetherSlack_(std::max(0.0, s.tetherSlack)) {}

bool XpbdSolver::topologyChanged(const ParticleState& s, const SpringSet& springs) const {
    return s.size() != particleCount_ || springs.size() != cons_.size();
}

void XpbdSolver::rebuild(const ParticleState& s, const SpringSet& springs,
                         std::span<const Cloth> cloths) {
    const std::size_t m = springs.size();
    std::vector<Index> a(m), b(m);
    for (std::size_t k = 0; k < m; ++k) {
        a[k] = springs.endA(k);
        b[k] = springs.endB(k);
    }
    const ConstraintColoring col = ConstraintColoring::build(a, b, s.size(), cloths);
    springOf_ = col.order;
    colourStart_ = col.start;
    cons_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
        const Index sp = springOf_[k];
        cons_[k] = Constraint{a[sp], b[sp], springs.restLength(sp), 0.0, 0.0, 0.0};
    }
    lambda_.assign(m, 0.0);
    particleCount_ = s.size();
    pinned_.clear(); // forces buildTethers()
}

void XpbdSolver::buildTethers(const ParticleState& s, std::span<const Cloth> cloths) {
    const std::size_t n = s.size();
    pinned_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        pinned_[i] = s.invMass[i] == 0.0 ? 1 : 0;
    tethers_.clear();
    if (!longRange_)
        return;
    for (const Cloth& c : cloths) {
        std::vector<std::pair<int, int>> pins;
        for (int j = 0; j < c.height; ++j)
            for (int i = 0; i < c.width; ++i)
                if (pinned_[c.global(i, j)])
                    pins.emplace_back(i, j);
        if (pins.empty())
            continue;
        // The rest cloth is the flat grid, so its geodesic distances are the Euclidean
        // distances of grid coordinates.
        for (int j = 0; j < c.height; ++j)
            for (int i = 0; i < c.width; ++i) {
                const Index p = c.global(i, j);
                if (pinned_[p])
                    continue;
                long best = std::numeric_limits<long>::max();
                std::pair<int, int> at{0, 0};
                for (auto [pi, pj] : pins) {
                    const long d2 = static_cast<long>(pi - i) * (pi - i) +
                                    static_cast<long>(pj - j) * (pj - j);
                    if (d2 < best) {
                        best = d2;
                        at = {pi, pj};
                    }
                }
                const double dist = std::sqrt(static_cast<double>(best)) * c.spacing;
                tethers_.push_back(Tether{p, c.global(at.first, at.second),
                                          dist * (1.0 + tetherSlack_)});
            }
    }
}

void XpbdSolver::refreshParams(const SpringSet& springs, const ParticleState& s, double h) {
    const double* w = s.invMass.data();
    const std::size_t n = cons_.size(); // TELAR_PARALLEL_FOR reads the count from `n`
    TELAR_PARALLEL_FOR(n)
    for (std::size_t k = 0; k < n; ++k) {
        const Index sp = springOf_[k];
        const double stiff = springs.stiffness(sp);
        Constraint& c = cons_[k];
        c.rest = springs.restLength(sp);
        // α̃ = 1/(k h²); k = 0 is no constraint: an enormous compliance makes Δλ vanish.
        c.alphaT = stiff > 0.0 ? 1.0 / (stiff * h * h) : 1e300;
        c.gamma = stiff > 0.0 ? springs.damping(sp) / (stiff * h) : 0.0;
        const double wsum = w[c.a] + w[c.b];
        c.invDenom = wsum > 0.0 ? 1.0 / ((1.0 + c.gamma) * wsum + c.alphaT) : 0.0;
    }
}

void XpbdSolver::project(ParticleState& s) {
    Vec3* x = s.x.data();
    const Vec3* xp = xPrev_.data();
    const double* w = s.invMass.data();
    const Constraint* cons = cons_.data();
    double* lam = lambda_.data();
    const Tether* teth = tethers_.data();
    const std::size_t nt = tethers_.size();
    const std::size_t colours = colourStart_.empty() ? 0 : colourStart_.size() - 1;
    const Index* cstart = colourStart_.data();
    const int iterations = iterations_;

    // Macklin 2016 eq. 18 with the damping of eq. 26:
    // Δλ = (-C - α̃ λ - γ ∇C·(x - xₙ)) / ((1 + γ) ∇C M⁻¹ ∇Cᵀ + α̃), Δx = M⁻¹ ∇Cᵀ Δλ.
    auto solve = [=](std::size_t k) {
        const Constraint& c = cons[k];
        const double wa = w[c.a], wb = w[c.b];
        Vec3 d = x[c.b] - x[c.a];
        const double len = d.norm();
        if (len <= 1e-12)
            return;
        d *= 1.0 / len; // one division, not three
        const double C = len - c.rest;
        const double damp = c.gamma * d.dot((x[c.b] - xp[c.b]) - (x[c.a] - xp[c.a]));
        const double dl = (-C - c.alphaT * lam[k] - damp) * c.invDenom;
        lam[k] += dl;
        x[c.a] -= (wa * dl) * d;
        x[c.b] += (wb * dl) * d;
    };
    // Kim et al. 2012: the particle is pulled back onto the sphere around its pin.
    auto tether = [=](std::size_t k) {
        const Tether& t = teth[k];
        const Vec3 d = x[t.particle] - x[t.pin];
        const double len2 = d.squaredNorm();
        if (len2 > t.maxDistance * t.maxDistance)
            x[t.particle] = x[t.pin] + (t.maxDistance / std::sqrt(len2)) * d;
    };

    [[maybe_unused]] const bool parallel =
        threadCount() > 1 && cons_.size() >= kXpbdParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
    // One parallel region per sweep; within it a work-shared loop per colour, whose
    // implicit barrier orders the colours. A colour's constraints share no particle.
#pragma omp parallel if (parallel) num_threads(threadCount())
    {
        for (int it = 0; it < iterations; ++it) {
            for (std::size_t c = 0; c < colours; ++c) {
                const std::size_t b = cstart[c], e = cstart[c + 1];
#pragma omp for schedule(static)
                for (std::size_t k = b; k < e; ++k)
                    solve(k);
            }
#pragma omp for schedule(static)
            for (std::size_t k = 0; k < nt; ++k)
                tether(k);
        }
    }
#else
    for (int it = 0; it < iterations; ++it) {
        for (std::size_t c = 0; c < colours; ++c)
            for (std::size_t k = cstart[c]; k < cstart[c + 1]; ++k)
                solve(k);
        for (std::size_t k = 0; k < nt; ++k)
            tether(k);
    }
#endif
}

void XpbdSolver::step(ParticleState& s, double t, double dt, DynamicSystem& sys) {
    const SpringSet* springs = sys.springSet();
    static const SpringSet kNoSprings;
    if (!springs)
        springs = &kNoSprings;
    const std::span<const Cloth> cloths = sys.clothTopology();
    if (topologyChanged(s, *springs))
        rebuild(s, *springs, cloths);
    // Rebuild the colouring if the springs were replaced by others of the same count.
    for (std::size_t k = 0; k < cons_.size(); ++k)
        if (cons_[k].a != springs->endA(springOf_[k]) ||
            cons_[k].b != springs->endB(springOf_[k])) {
            rebuild(s, *springs, cloths);
            break;
        }
    const std::size_t n = s.size();
    bool pinsChanged = pinned_.size() != n;
    for (std::size_t i = 0; i < n && !pinsChanged; ++i)
        pinsChanged = pinned_[i] != (s.invMass[i] == 0.0 ? 1 : 0);
    if (pinsChanged)
        buildTethers(s, cloths);

    const double h = dt / substeps_;
    refreshParams(*springs, s, h);
    xPrev_.resize(n);
    f_.resize(n);
    Vec3* x = s.x.data();
    Vec3* v = s.v.data();
    Vec3* xp = xPrev_.data();
    const double* w = s.invMass.data();
    const Vec3* f = f_.data();
    for (int sub = 0; sub < substeps_; ++sub) {
        sys.externalForces(StateView{s.x, s.v, s.invMass, t + sub * h}, f_);
        TELAR_PARALLEL_FOR(n)
        for (std::size_t i = 0; i < n; ++i) {
            v[i] += (h * w[i]) * f[i]; // pinned (w = 0) keep their prescribed velocity
            xp[i] = x[i];
            x[i] += h * v[i];
        }
        std::fill(lambda_.begin(), lambda_.end(), 0.0);
        project(s);
        const double invH = 1.0 / h;
        TELAR_PARALLEL_FOR(n)
        for (std::size_t i = 0; i < n; ++i)
            if (w[i] > 0.0)
                v[i] = invH * (x[i] - xp[i]);
        sys.collide(s, xPrev_, h, static_cast<double>(sub + 1) / substeps_);
    }
}

} // namespace telar::physics
