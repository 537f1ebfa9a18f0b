#include "XpbdSolver.h"

#include "Parallel.h"
#include "SpringSet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace telar::physics {

namespace {
/// Below this many constraints a sweep runs on one thread: a colour then holds too few
/// constraints to pay for a barrier.
constexpr std::size_t kXpbdParallelThreshold = 8192;
/// Pins each particle is tethered to. Two, not one: with a single nearest pin, the
/// particles either side of the line halfway between two pins are pulled towards
/// different pins, which tears the cloth apart along that line.
constexpr std::size_t kTethersPerParticle = 2; // Tether::pin holds two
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
    // Each family is coloured on its own and swept in the order bend, shear, structural:
    // the constraints projected last are the best satisfied at the end of a sweep, and
    // the structural ones are the stretch the eye (and the strain limit) cares about.
    springOf_.clear();
    colourStart_.assign(1, 0);
    for (SpringKind kind : {SpringKind::Bend, SpringKind::Shear, SpringKind::Structural}) {
        std::vector<Index> fa, fb, which;
        for (std::size_t k = 0; k < m; ++k)
            if (springs.kind(k) == kind) {
                fa.push_back(a[k]);
                fb.push_back(b[k]);
                which.push_back(static_cast<Index>(k));
            }
        const ConstraintColoring col = ConstraintColoring::build(fa, fb, s.size(), cloths);
        for (std::size_t c = 0; c < col.colours(); ++c) {
            for (Index q = col.start[c]; q < col.start[c + 1]; ++q)
                springOf_.push_back(which[col.order[q]]);
            colourStart_.push_back(static_cast<Index>(springOf_.size()));
        }
    }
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
                // The nearest kTethersPerParticle pins, nearest first (ties by index).
                std::array<std::pair<long, std::size_t>, kTethersPerParticle> best;
                best.fill({std::numeric_limits<long>::max(), 0});
                for (std::size_t q = 0; q < pins.size(); ++q) {
                    const auto [pi, pj] = pins[q];
                    const long d2 =
                        static_cast<long>(pi - i) * (pi - i) + static_cast<long>(pj - j) * (pj - j);
                    std::pair<long, std::size_t> cand{d2, q};
                    for (auto& slot : best)
                        if (cand < slot)
                            std::swap(cand, slot);
                }
                if (best[1].first == std::numeric_limits<long>::max())
                    best[1] = best[0];
                Tether t{p, {}, {}};
                for (std::size_t q = 0; q < kTethersPerParticle; ++q) {
                    const auto [pi, pj] = pins[best[q].second];
                    t.pin[q] = c.global(pi, pj);
                    t.maxDistance[q] = std::sqrt(static_cast<double>(best[q].first)) * c.spacing *
                                       (1.0 + tetherSlack_);
                }
                tethers_.push_back(t);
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
        for (int q = 0; q < 2; ++q) {
            const Vec3 d = x[t.particle] - x[t.pin[q]];
            const double len2 = d.squaredNorm();
            if (len2 > t.maxDistance[q] * t.maxDistance[q])
                x[t.particle] = x[t.pin[q]] + (t.maxDistance[q] / std::sqrt(len2)) * d;
        }
    };

    [[maybe_unused]] const bool parallel =
        threadCount() > 1 && cons_.size() >= kXpbdParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
    // One parallel region per sweep; within it a work-shared loop per colour, whose
    // implicit barrier orders the colours. A colour's constraints share no particle.
#pragma omp parallel if (parallel) num_threads(threadCount())
    {
        for (int it = 0; it < iterations; ++it) {
#pragma omp for schedule(static)
            for (std::size_t k = 0; k < nt; ++k)
                tether(k);
            for (std::size_t c = 0; c < colours; ++c) {
                const std::size_t b = cstart[c], e = cstart[c + 1];
#pragma omp for schedule(static)
                for (std::size_t k = b; k < e; ++k)
                    solve(k);
            }
        }
    }
#else
    for (int it = 0; it < iterations; ++it) {
        for (std::size_t k = 0; k < nt; ++k)
            tether(k);
        for (std::size_t c = 0; c < colours; ++c)
            for (std::size_t k = cstart[c]; k < cstart[c + 1]; ++k)
                solve(k);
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
