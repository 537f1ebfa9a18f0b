#include "XpbdSolver.h"

#include "Parallel.h"
#include "SpringSet.h"

#if defined(TELAR_HAVE_OPENMP)
#include <omp.h>
#endif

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
/// Most sweeps of the hard stretch limit per substep; they stop early at the first that
/// shortens nothing, so they cost one sweep of the structural constraints except at an
/// impact (drop N = 128: peak strain 44 % with 1, 25 % with 4, 21 % with 16).
constexpr int kStretchSweeps = 4;
} // namespace

XpbdSolver::XpbdSolver(const SolverSettings& s)
    : substeps_(s.substeps > 0 ? s.substeps : 8), iterations_(s.iterations > 0 ? s.iterations : 1),
      longRange_(s.longRange), multilevel_(s.multilevel), innerContacts_(s.innerContacts),
      tetherSlack_(std::max(0.0, s.tetherSlack)), stretchLimit_(std::max(0.0, s.stretchLimit)) {}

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
        if (kind == SpringKind::Structural)
            firstStructuralColour_ = colourStart_.size() - 1;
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
        cons_[k] = Constraint{a[sp], b[sp], springs.restLength(sp), 0.0, 0.0};
    }
    alphaT_.assign(m, 0.0);
    lambda_.assign(iterations_ > 1 ? m : 0, 0.0);
    paramsRevision_ = ~std::uint64_t{0}; // forces refreshParams()
    particleCount_ = s.size();
    pinned_.clear(); // forces buildTethers()
}

void XpbdSolver::buildTethers(const ParticleState& s, std::span<const Cloth> cloths) {
    const std::size_t n = s.size();
    pinned_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        pinned_[i] = s.invMass[i] == 0.0 ? 1 : 0;
    tethers_.clear();
    // The coarse stretch limits serve every cloth, pinned ones too (issue 13). Long-range
    // attachments bound each particle's distance to its pins but not the distances
    // between particles: a cloth that swings down from two corners becomes a fan of
    // independent pendulums of different lengths and periods, which shear apart along v
    // (swing N = 128, 2 substeps: peak strain 206 % with attachments alone, 27 % with
    // the coarse levels as well; a hanging cloth gains nothing and pays about a quarter
    // of a substep).
    hierarchy_.build(multilevel_ ? cloths : std::span<const Cloth>{}, s.invMass, tetherSlack_);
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
        // Distances are taken in the rest shape (Cloth::rest), never as grid distance ×
        // spacing, which is short along v when cells are taller than wide. For a flat rest
        // shape the Euclidean distance is the geodesic one; for a curved one it would be a
        // lower bound, and so a tether too short: such a cloth would need path lengths.
        std::vector<Vec3> pinRest;
        pinRest.reserve(pins.size());
        for (const auto& [pi, pj] : pins)
            pinRest.push_back(c.restPosition(pi, pj));
        for (int j = 0; j < c.height; ++j)
            for (int i = 0; i < c.width; ++i) {
                const Index p = c.global(i, j);
                if (pinned_[p])
                    continue;
                const Vec3 r = c.restPosition(i, j);
                // The nearest kTethersPerParticle pins, nearest first (ties by index).
                std::array<std::pair<double, std::size_t>, kTethersPerParticle> best;
                best.fill({std::numeric_limits<double>::infinity(), 0});
                for (std::size_t q = 0; q < pins.size(); ++q) {
                    std::pair<double, std::size_t> cand{(pinRest[q] - r).squaredNorm(), q};
                    for (auto& slot : best)
                        if (cand < slot)
                            std::swap(cand, slot);
                }
                if (best[1].first == std::numeric_limits<double>::infinity())
                    best[1] = best[0];
                Tether t{p, {}, {}};
                for (std::size_t q = 0; q < kTethersPerParticle; ++q) {
                    const auto [pi, pj] = pins[best[q].second];
                    t.pin[q] = c.global(pi, pj);
                    t.maxDistance[q] = std::sqrt(best[q].first) * (1.0 + tetherSlack_);
                }
                tethers_.push_back(t);
            }
    }
}

bool XpbdSolver::springsChanged(const SpringSet& springs) const {
    return &springs != paramsSprings_ || springs.revision() != paramsRevision_;
}

bool XpbdSolver::massesChanged(const ParticleState& s) const {
    return !std::equal(s.invMass.begin(), s.invMass.end(), paramsInvMass_.begin(),
                       paramsInvMass_.end());
}

void XpbdSolver::refreshParams(const SpringSet& springs, const ParticleState& s, double h) {
    const double* w = s.invMass.data();
    double* alphaT = alphaT_.data();
    const std::size_t n = cons_.size(); // TELAR_PARALLEL_FOR reads the count from `n`
    TELAR_PARALLEL_FOR(n)
    for (std::size_t k = 0; k < n; ++k) {
        const Index sp = springOf_[k];
        const double stiff = springs.stiffness(sp);
        Constraint& c = cons_[k];
        c.rest = springs.restLength(sp);
        // α̃ = 1/(k h²); k = 0 is no constraint: an enormous compliance makes Δλ vanish.
        alphaT[k] = stiff > 0.0 ? 1.0 / (stiff * h * h) : 1e300;
        c.gamma = stiff > 0.0 ? springs.damping(sp) / (stiff * h) : 0.0;
        const double wsum = w[c.a] + w[c.b];
        c.invDenom = wsum > 0.0 ? 1.0 / ((1.0 + c.gamma) * wsum + alphaT[k]) : 0.0;
    }
    paramsH_ = h;
    paramsSprings_ = &springs;
    paramsRevision_ = springs.revision();
    paramsInvMass_.assign(s.invMass.begin(), s.invMass.end());
}

namespace {
/// Projects constraints [b, e) of one colour (Macklin 2016 eq. 18 with the damping of
/// eq. 26): Δλ = (-C - α̃ λ - γ ∇C·(x - xₙ)) / ((1 + γ) ∇C M⁻¹ ∇Cᵀ + α̃), Δx = M⁻¹ ∇Cᵀ Δλ.
/// First: the substep's first iteration, which starts from λ = 0 (no α̃ λ term);
/// KeepLambda: λ is stored for later iterations (not needed with a single one). A
/// template, so that the loop is one tight, inlined body per case.
template <typename C, bool First, bool KeepLambda>
inline void sweepRange(const C* cons, std::size_t b, std::size_t e, Vec3* x, const Vec3* xp,
                       const double* w, const double* alphaT, double* lam) {
    for (std::size_t k = b; k < e; ++k) {
        const C& c = cons[k];
        const double wa = w[c.a], wb = w[c.b];
        Vec3 d = x[c.b] - x[c.a];
        const double len = d.norm();
        if (len <= 1e-12)
            continue;
        d *= 1.0 / len; // one division, not three
        const double damp = c.gamma * d.dot((x[c.b] - xp[c.b]) - (x[c.a] - xp[c.a]));
        double dl;
        if constexpr (First) {
            dl = (c.rest - len - damp) * c.invDenom;
            if constexpr (KeepLambda)
                lam[k] = dl;
        } else {
            dl = (c.rest - len - alphaT[k] * lam[k] - damp) * c.invDenom;
            lam[k] += dl;
        }
        x[c.a] -= (wa * dl) * d;
        x[c.b] += (wb * dl) * d;
    }
}
} // namespace

void XpbdSolver::project(ParticleState& s) {
    Vec3* x = s.x.data();
    const Vec3* xp = xPrev_.data();
    const double* w = s.invMass.data();
    const Constraint* cons = cons_.data();
    const double* alphaT = alphaT_.data();
    double* lam = lambda_.data();
    const Tether* teth = tethers_.data();
    const std::size_t nt = tethers_.size();
    const std::size_t colours = colourStart_.empty() ? 0 : colourStart_.size() - 1;
    const Index* cstart = colourStart_.data();
    const int iterations = iterations_;
    const bool keepLambda = iterations > 1;

    auto sweep = [=](std::size_t b, std::size_t e, bool first) {
        if (first && keepLambda)
            sweepRange<Constraint, true, true>(cons, b, e, x, xp, w, alphaT, lam);
        else if (first)
            sweepRange<Constraint, true, false>(cons, b, e, x, xp, w, alphaT, lam);
        else
            sweepRange<Constraint, false, true>(cons, b, e, x, xp, w, alphaT, lam);
    };
    // Kim et al. 2012: the particle is pulled back onto the sphere around its pin.
    auto tethers = [=](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
            const Tether& t = teth[k];
            for (int q = 0; q < 2; ++q) {
                const Vec3 d = x[t.particle] - x[t.pin[q]];
                const double len2 = d.squaredNorm();
                if (len2 > t.maxDistance[q] * t.maxDistance[q])
                    x[t.particle] = x[t.pin[q]] + (t.maxDistance[q] / std::sqrt(len2)) * d;
            }
        }
    };

    [[maybe_unused]] const bool parallel =
        threadCount() > 1 && cons_.size() >= kXpbdParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
    // One parallel region per projection. Each thread takes a fixed contiguous share of
    // every colour (what schedule(static) would give it) and the threads meet at a
    // barrier between colours. A colour's constraints share no particle, so the shares
    // commute and the result is the same for any thread count.
#pragma omp parallel if (parallel) num_threads(threadCount())
    {
        const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t nth = static_cast<std::size_t>(omp_get_num_threads());
        auto share = [tid, nth](std::size_t b, std::size_t e) {
            const std::size_t len = e - b;
            return std::pair{b + len * tid / nth, b + len * (tid + 1) / nth};
        };
        for (int it = 0; it < iterations; ++it) {
            const auto [tb, te] = share(0, nt);
            tethers(tb, te);
#pragma omp barrier
            for (std::size_t c = 0; c < colours; ++c) {
                const auto [b, e] = share(cstart[c], cstart[c + 1]);
                sweep(b, e, it == 0);
#pragma omp barrier
            }
        }
    }
#else
    for (int it = 0; it < iterations; ++it) {
        tethers(0, nt);
        for (std::size_t c = 0; c < colours; ++c)
            sweep(cstart[c], cstart[c + 1], it == 0);
    }
#endif
}

void XpbdSolver::limitStretch(ParticleState& s) {
    Vec3* x = s.x.data();
    const double* w = s.invMass.data();
    const Constraint* cons = cons_.data();
    const Index* cstart = colourStart_.data();
    const std::size_t colours = colourStart_.empty() ? 0 : colourStart_.size() - 1;
    const std::size_t first = firstStructuralColour_;
    const double ratio = 1.0 + stretchLimit_;
    // Returns how many constraints it shortened.
    auto sweep = [=](std::size_t b, std::size_t e) {
        std::size_t fixes = 0;
        for (std::size_t k = b; k < e; ++k) {
            const Constraint& c = cons[k];
            const double wa = w[c.a], wb = w[c.b];
            const Vec3 d = x[c.b] - x[c.a];
            const double len2 = d.squaredNorm();
            const double maxLen = ratio * c.rest;
            if (len2 <= maxLen * maxLen || wa + wb <= 0.0)
                continue;
            const double len = std::sqrt(len2);
            const Vec3 corr = ((len - maxLen) / (len * (wa + wb))) * d;
            x[c.a] += wa * corr;
            x[c.b] -= wb * corr;
            ++fixes;
        }
        return fixes;
    };
    [[maybe_unused]] const bool parallel =
        threadCount() > 1 && cons_.size() >= kXpbdParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
    // The sweeps stop after one that shortened nothing. The count is an integer sum over
    // the threads' shares, the same for any thread count, so every thread takes the same
    // decision and the result does not depend on the thread count.
    constexpr int kMaxThreads = 64;
    std::array<std::size_t, kMaxThreads> counts{};
#pragma omp parallel if (parallel) num_threads(std::min(threadCount(), kMaxThreads))
    {
        const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t nth = static_cast<std::size_t>(omp_get_num_threads());
        for (int it = 0; it < kStretchSweeps; ++it) {
            std::size_t mine = 0;
            for (std::size_t c = first; c < colours; ++c) {
                const std::size_t b = cstart[c], len = cstart[c + 1] - b;
                mine += sweep(b + len * tid / nth, b + len * (tid + 1) / nth);
#pragma omp barrier
            }
            counts[tid] = mine;
#pragma omp barrier
            std::size_t total = 0;
            for (std::size_t q = 0; q < nth; ++q)
                total += counts[q];
#pragma omp barrier
            if (total == 0)
                break;
        }
    }
#else
    for (int it = 0; it < kStretchSweeps; ++it) {
        std::size_t total = 0;
        for (std::size_t c = first; c < colours; ++c)
            total += sweep(cstart[c], cstart[c + 1]);
        if (total == 0)
            break;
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
    // Changes are detected once per step from the spring set's revision and the masses;
    // only then are the constraints' ends and the pins compared one by one.
    const bool springsNew = springsChanged(*springs);
    if (springsNew) // springs replaced by others of the same count: colour them again
        for (std::size_t k = 0; k < cons_.size(); ++k)
            if (cons_[k].a != springs->endA(springOf_[k]) ||
                cons_[k].b != springs->endB(springOf_[k])) {
                rebuild(s, *springs, cloths);
                break;
            }
    const std::size_t n = s.size();
    const bool massesNew = massesChanged(s);
    bool pinsChanged = pinned_.size() != n;
    for (std::size_t i = 0; i < n && !pinsChanged && massesNew; ++i)
        pinsChanged = pinned_[i] != (s.invMass[i] == 0.0 ? 1 : 0);
    if (pinsChanged)
        buildTethers(s, cloths);

    const double h = dt / substeps_;
    if (h != paramsH_ || springsNew || massesNew || springsChanged(*springs))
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
        // Contacts first, so that the constraints answer them within this substep.
        const double alpha = static_cast<double>(sub + 1) / substeps_;
        if (innerContacts_)
            sys.projectContacts(s.x, xPrev_, s.invMass, h, alpha);
        // Coarse stretch limits first, then the local sweep smooths what they leave.
        hierarchy_.apply(s.x, s.invMass);
        project(s);
        // The hard limits last but for the contacts, which win: a substep never ends
        // inside an obstacle (before, the springs pulled the drop's cloth up to 35 mm
        // into the sphere at impact, which the colliders then pushed out).
        if (stretchLimit_ > 0.0)
            limitStretch(s);
        if (innerContacts_)
            sys.projectContacts(s.x, xPrev_, s.invMass, h, alpha);
        const double invH = 1.0 / h;
        TELAR_PARALLEL_FOR(n)
        for (std::size_t i = 0; i < n; ++i)
            if (w[i] > 0.0)
                v[i] = invH * (x[i] - xp[i]);
        sys.collide(s, xPrev_, h, alpha);
    }
}

} // namespace telar::physics
