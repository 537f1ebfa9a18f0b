#include "XpbdSolver.h"

#include "BendingSet.h"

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
/// A spring within (1 + (1 + kLimitTolerance) × limit) of its rest length counts as
/// within the hard limit when the rounds decide whether to go on: each substep's gravity
/// and spring sweep push some springs a little over the limit again, which one more sweep
/// takes back, so demanding exactly the limit would run every round at rest.
constexpr double kLimitTolerance = 0.2;
/// Sweeps of one global round of the hard limit, and of one round near the hot springs.
constexpr int kRoundSweeps = 2;
constexpr int kNearHotSweeps = 8;
/// At most this many hot springs go to a round near them; more to a global round (with
/// the contacts and the coarse levels, which carry a correction across the cloth).
constexpr std::size_t kNearHotMax = 512;
/// Rings of particles around the ends of a hot spring whose springs a near round sweeps.
constexpr int kNearHotRings = 3;
} // namespace

XpbdSolver::XpbdSolver(const SolverSettings& s)
    : substeps_(s.substeps > 0 ? s.substeps : 8), iterations_(s.iterations > 0 ? s.iterations : 1),
      longRange_(s.longRange), multilevel_(s.multilevel), innerContacts_(s.innerContacts),
      tetherSlack_(std::max(0.0, s.tetherSlack)), stretchLimit_(std::max(0.0, s.stretchLimit)),
      limitRounds_(std::max(0, s.limitRounds)) {}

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
    if (limitRounds_ > 0)
        buildNearHotIndex(s.size());
    paramsRevision_ = ~std::uint64_t{0}; // forces refreshParams()
    particleCount_ = s.size();
    pinned_.clear(); // forces buildTethers()
}

void XpbdSolver::buildNearHotIndex(std::size_t particles) {
    // The structural constraints at each particle (CSR), for the rounds near hot springs.
    const std::size_t m = cons_.size();
    const std::size_t firstS = colourStart_[firstStructuralColour_];
    hot_.assign(m - firstS, 0);
    atStart_.assign(particles + 1, 0);
    for (std::size_t k = firstS; k < m; ++k) {
        ++atStart_[cons_[k].a + 1];
        ++atStart_[cons_[k].b + 1];
    }
    for (std::size_t i = 0; i < particles; ++i)
        atStart_[i + 1] += atStart_[i];
    atCons_.resize(atStart_.back());
    std::vector<Index> fill(atStart_.begin(), atStart_.end() - 1);
    for (std::size_t k = firstS; k < m; ++k) {
        atCons_[fill[cons_[k].a]++] = static_cast<Index>(k);
        atCons_[fill[cons_[k].b]++] = static_cast<Index>(k);
    }
    consStamp_.assign(m, 0);
    particleStamp_.assign(particles, 0);
    stamp_ = 0;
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

namespace {
/// One unilateral stretch limit: shortens c to maxLen = ratio × rest if it is longer.
/// Returns 0 when it was not, 1 when it was, 3 when it was longer than tolerated × rest
/// (bit 1: still counts as hot).
[[gnu::always_inline]] inline std::uint8_t
limitOne(Index a, Index b, double rest, Vec3* x, const double* w, double ratio, double tolerated) {
    const double wa = w[a], wb = w[b];
    const Vec3 d = x[b] - x[a];
    const double len2 = d.squaredNorm();
    const double maxLen = ratio * rest;
    if (len2 <= maxLen * maxLen || wa + wb <= 0.0)
        return 0;
    const double len = std::sqrt(len2);
    const Vec3 corr = ((len - maxLen) / (len * (wa + wb))) * d;
    x[a] += wa * corr;
    x[b] -= wb * corr;
    return len > tolerated * rest ? 3 : 1;
}
} // namespace

std::size_t XpbdSolver::limitStretch(ParticleState& s, int maxSweeps) {
    Vec3* x = s.x.data();
    const double* w = s.invMass.data();
    const Constraint* cons = cons_.data();
    const Index* cstart = colourStart_.data();
    const std::size_t colours = colourStart_.empty() ? 0 : colourStart_.size() - 1;
    const std::size_t first = firstStructuralColour_;
    const std::size_t firstS = cstart[first];
    const double ratio = 1.0 + stretchLimit_;
    const double tolerated = 1.0 + (1.0 + kLimitTolerance) * stretchLimit_;
    std::uint8_t* hot = hot_.data(); // by k - firstS
    // Returns how many constraints it shortened and how many of them were beyond the
    // tolerance; marks the latter in hot.
    // Without rounds to follow, nothing reads the marks: the plain sweep skips them.
    const bool mark = limitRounds_ > 0;
    auto sweep = [=](std::size_t b, std::size_t e) {
        std::array<std::size_t, 2> fixes{};
        if (!mark) {
            for (std::size_t k = b; k < e; ++k) {
                const Constraint& c = cons[k];
                fixes[0] += limitOne(c.a, c.b, c.rest, x, w, ratio, tolerated) & 1;
            }
            return fixes;
        }
        for (std::size_t k = b; k < e; ++k) {
            const Constraint& c = cons[k];
            const std::uint8_t r = limitOne(c.a, c.b, c.rest, x, w, ratio, tolerated);
            hot[k - firstS] = r >> 1;
            fixes[0] += r & 1;
            fixes[1] += r >> 1;
        }
        return fixes;
    };
    [[maybe_unused]] const bool parallel =
        threadCount() > 1 && cons_.size() >= kXpbdParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
    // The sweeps stop after one that shortened nothing. The counts are integer sums over
    // the threads' shares, the same for any thread count, so every thread takes the same
    // decision and the result does not depend on the thread count.
    constexpr int kMaxThreads = 64;
    std::array<std::array<std::size_t, 2>, kMaxThreads> counts{};
    std::size_t lastHot = 0;
#pragma omp parallel if (parallel) num_threads(std::min(threadCount(), kMaxThreads))
    {
        const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t nth = static_cast<std::size_t>(omp_get_num_threads());
        for (int it = 0; it < maxSweeps; ++it) {
            std::array<std::size_t, 2> mine{};
            for (std::size_t c = first; c < colours; ++c) {
                const std::size_t b = cstart[c], len = cstart[c + 1] - b;
                const auto f = sweep(b + len * tid / nth, b + len * (tid + 1) / nth);
                mine[0] += f[0];
                mine[1] += f[1];
#pragma omp barrier
            }
            counts[tid] = mine;
#pragma omp barrier
            std::size_t total = 0, hotTotal = 0;
            for (std::size_t q = 0; q < nth; ++q) {
                total += counts[q][0];
                hotTotal += counts[q][1];
            }
            if (tid == 0)
                lastHot = hotTotal;
#pragma omp barrier
            if (total == 0)
                break;
        }
    }
#else
    std::size_t lastHot = 0;
    for (int it = 0; it < maxSweeps; ++it) {
        std::size_t total = 0, hotTotal = 0;
        for (std::size_t c = first; c < colours; ++c) {
            const auto f = sweep(cstart[c], cstart[c + 1]);
            total += f[0];
            hotTotal += f[1];
        }
        lastHot = hotTotal;
        if (total == 0)
            break;
    }
#endif
    return lastHot;
}

std::size_t XpbdSolver::limitNearHot(ParticleState& s, int maxSweeps) {
    const std::size_t firstS = colourStart_[firstStructuralColour_];
    const std::size_t m = cons_.size();
    // The particles within kNearHotRings of a hot spring's ends, then every structural
    // spring at one of them, in colour order (ascending index): the same list, and so the
    // same result, for any thread count.
    if (++stamp_ == 0) { // wrapped: clear the stamps
        std::fill(consStamp_.begin(), consStamp_.end(), 0);
        std::fill(particleStamp_.begin(), particleStamp_.end(), 0);
        stamp_ = 1;
    }
    ring_.clear();
    auto addParticle = [this](Index p) {
        if (particleStamp_[p] != stamp_) {
            particleStamp_[p] = stamp_;
            ring_.push_back(p);
        }
    };
    for (std::size_t k = firstS; k < m; ++k)
        if (hot_[k - firstS]) {
            addParticle(cons_[k].a);
            addParticle(cons_[k].b);
        }
    std::size_t begin = 0;
    for (int r = 1; r < kNearHotRings; ++r) {
        const std::size_t end = ring_.size();
        for (std::size_t q = begin; q < end; ++q)
            for (Index e = atStart_[ring_[q]]; e < atStart_[ring_[q] + 1]; ++e) {
                const Constraint& c = cons_[atCons_[e]];
                addParticle(c.a);
                addParticle(c.b);
            }
        begin = end;
    }
    nearHot_.clear();
    for (const Index p : ring_)
        for (Index e = atStart_[p]; e < atStart_[p + 1]; ++e)
            if (consStamp_[atCons_[e]] != stamp_) {
                consStamp_[atCons_[e]] = stamp_;
                nearHot_.push_back(atCons_[e]);
            }
    std::sort(nearHot_.begin(), nearHot_.end());

    Vec3* x = s.x.data();
    const double* w = s.invMass.data();
    const double ratio = 1.0 + stretchLimit_;
    const double tolerated = 1.0 + (1.0 + kLimitTolerance) * stretchLimit_;
    std::size_t total = 0;
    for (int it = 0; it < maxSweeps; ++it) {
        total = 0;
        for (const Index k : nearHot_) {
            const Constraint& c = cons_[k];
            const std::uint8_t h = limitOne(c.a, c.b, c.rest, x, w, ratio, tolerated) >> 1;
            hot_[k - firstS] = h;
            total += h;
        }
        if (total == 0)
            break;
    }
    return total;
}

void XpbdSolver::step(ParticleState& s, double t, double dt, DynamicSystem& sys) {
    const SpringSet* springs = sys.springSet();
    static const SpringSet kNoSprings;
    if (!springs)
        springs = &kNoSprings;
    const BendingSet* bending = sys.bendingSet();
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
    const bool clothContacts = sys.findClothContacts(s, dt);
    for (int sub = 0; sub < substeps_; ++sub) {
        sys.externalForces(StateView{s.x, s.v, s.invMass, t + sub * h}, f_);
        TELAR_PARALLEL_FOR(n)
        for (std::size_t i = 0; i < n; ++i) {
            v[i] += (h * w[i]) * f[i]; // pinned (w = 0) keep their prescribed velocity
            xp[i] = x[i];
            x[i] += h * v[i];
        }
        // Bending as an implicit step of its own on the prediction (BendingSet).
        if (bending && bending->size() > 0)
            bending->implicitStep(s.x, s.invMass, h);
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
        if (stretchLimit_ > 0.0) {
            // While springs stay over the limit, more rounds: with many, the contacts, the
            // coarse levels and sweeps over the whole cloth (an impact, where the
            // correction has to cross the cloth); with a few, sweeps near them only
            // (a cloth at rest, where a spring or two go over again in every substep).
            std::size_t hot = limitStretch(s, kStretchSweeps);
            for (int r = 0; r < limitRounds_ && hot > 0; ++r) {
                if (hot <= kNearHotMax) {
                    hot = limitNearHot(s, kNearHotSweeps);
                    continue;
                }
                if (innerContacts_)
                    sys.projectContacts(s.x, xPrev_, s.invMass, h, alpha);
                hierarchy_.apply(s.x, s.invMass);
                hot = limitStretch(s, kRoundSweeps);
            }
        }
        // Cloth on cloth after the springs and limits, before the obstacles (which win).
        if (clothContacts) {
            // Obstacles first; what they hold does not move for the cloth contacts (they
            // would push it into the obstacle, and the obstacle back through the cloth).
            held_.assign(n, Vec3::Zero());
            if (innerContacts_) {
                xContact_.assign(s.x.begin(), s.x.end());
                sys.projectContacts(s.x, xPrev_, s.invMass, h, alpha);
                for (std::size_t i = 0; i < n; ++i)
                    if (x[i] != xContact_[i])
                        held_[i] = (x[i] - xContact_[i]).normalized();
            }
            sys.projectClothContacts(s.x, xPrev_, s.invMass, held_);
        }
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
