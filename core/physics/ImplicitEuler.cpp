#include "ImplicitEuler.h"

#include "BendingSet.h"

#include "Parallel.h"
#include "SpringSet.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

namespace {
/// Rows per chunk of a reduction: fixed, so sums are thread-count independent.
constexpr std::size_t kChunk = 512;
/// Absolute CG floor: a mass-weighted RMS velocity error of this much is good enough, m/s.
constexpr double kVelocityTolerance = 1e-4;
/// At most this many solves per step while the contact set changes (§5.2).
constexpr int kContactPasses = 4;
/// A free particle ending deeper than this inside an obstacle becomes constrained, m
/// (shallower is left to the colliders after the step, not worth another solve).
constexpr double kActivateDepth = 2e-5;
/// A constrained particle is released when its constraint impulse pulls it in by more
/// than this velocity, m/s. Not 0: the active set's boundary is where these values
/// gather, and a threshold there flips mirror-image particles apart on rounding noise.
constexpr double kReleaseSpeed = 1e-4;
/// Contacts are looked for within this band plus twice the ballistic reach, m; plus
/// kAccelerationBand·h² for what forces add during the step (about 2 g).
constexpr double kContactBand = 5e-3;
constexpr double kAccelerationBand = 20.0;
/// Step-size control: a step may be halved this many times (at most 2^k substeps)...
constexpr int kMaxHalvings = 3;
/// ...when it raises the largest structural strain by more than this.
constexpr double kStrainJump = 0.05;
} // namespace

ImplicitEuler::ImplicitEuler(const SolverSettings& s)
    : maxIterations_(s.iterations > 0 ? s.iterations : 200),
      tolerance_(s.tolerance > 0.0 ? s.tolerance : 1e-3) {}

void ImplicitEuler::rebuild(std::size_t n, const SpringSet& springs) {
    n_ = n;
    m_ = springs.size();
    endA_.resize(m_);
    endB_.resize(m_);
    rowStart_.assign(n + 1, 0);
    for (std::size_t k = 0; k < m_; ++k) {
        endA_[k] = springs.endA(k);
        endB_[k] = springs.endB(k);
        ++rowStart_[endA_[k] + 1];
        ++rowStart_[endB_[k] + 1];
    }
    for (std::size_t p = 0; p < n; ++p)
        rowStart_[p + 1] += rowStart_[p];
    col_.resize(rowStart_.back());
    spr_.resize(rowStart_.back());
    std::vector<Index> fill(rowStart_.begin(), rowStart_.end() - 1);
    for (std::size_t k = 0; k < m_; ++k) {
        const Index a = endA_[k], b = endB_[k];
        col_[fill[a]] = b;
        spr_[fill[a]++] = static_cast<Index>(k);
        col_[fill[b]] = a;
        spr_[fill[b]++] = static_cast<Index>(k);
    }
    // Sort each row by neighbour: x is then read in increasing order.
    for (std::size_t p = 0; p < n; ++p) {
        std::vector<std::pair<Index, Index>> row;
        for (Index e = rowStart_[p]; e < rowStart_[p + 1]; ++e)
            row.emplace_back(col_[e], spr_[e]);
        std::sort(row.begin(), row.end());
        for (std::size_t q = 0; q < row.size(); ++q) {
            col_[rowStart_[p] + q] = row[q].first;
            spr_[rowStart_[p] + q] = row[q].second;
        }
    }
    diag_.resize(n);
    precon_.resize(n);
    free_.resize(n);
    off_.resize(m_);
    kv_.resize(m_);
}

void ImplicitEuler::assemble(const ParticleState& s, double h, const SpringSet& springs) {
    const Vec3* x = s.x.data();
    const Vec3* v = s.v.data();
    const double h2 = h * h;
    // Per spring (Baraff & Witkin §4.2; the damping's ∂/∂x is dropped, as usual):
    // K = ∂f_a/∂x_b = k (d̂d̂ᵀ + max(0, 1 - L0/|d|)(I - d̂d̂ᵀ)), D = ∂f_a/∂v_b = c d̂d̂ᵀ.
    // The transverse term is clamped at compression so that the matrix stays definite.
    const std::size_t n = m_; // TELAR_PARALLEL_FOR reads the loop count from `n`
    TELAR_PARALLEL_FOR(n)
    for (std::size_t k = 0; k < n; ++k) {
        const Index a = endA_[k], b = endB_[k];
        Vec3 d = x[b] - x[a];
        const double len = d.norm();
        if (len <= 0.0) {
            off_[k].setZero();
            kv_[k].setZero();
            continue;
        }
        d /= len;
        const Mat3 dd = d * d.transpose();
        const double tr = std::max(0.0, 1.0 - springs.restLength(k) / len);
        const double stiff = springs.stiffness(k);
        const Mat3 K = stiff * ((1.0 - tr) * dd + tr * Mat3::Identity());
        off_[k] = -(h * springs.damping(k)) * dd - h2 * K;
        kv_[k] = K * (v[b] - v[a]);
    }
    const double* w = s.invMass.data();
    assembleDiagonal(w);
}

void ImplicitEuler::assembleDiagonal(const double* w) {
    const std::size_t n = n_;
    TELAR_PARALLEL_FOR(n)
    for (std::size_t p = 0; p < n; ++p) {
        Mat3 dblk = Mat3::Zero();
        if (w[p] > 0.0)
            dblk.diagonal().setConstant(1.0 / w[p]);
        for (Index e = rowStart_[p]; e < rowStart_[p + 1]; ++e)
            dblk -= off_[spr_[e]];
        diag_[p] = dblk;
    }
}

void ImplicitEuler::multiply(const std::vector<Vec3>& in, std::vector<Vec3>& out) const {
    const Vec3* xi = in.data();
    Vec3* yo = out.data();
    const std::size_t n = n_;
    TELAR_PARALLEL_FOR(n)
    for (std::size_t p = 0; p < n; ++p) {
        if (!free_[p]) {
            yo[p].setZero(); // the filter S: pinned rows and columns are out of the system
            continue;
        }
        Vec3 y = diag_[p] * xi[p];
        for (Index e = rowStart_[p]; e < rowStart_[p + 1]; ++e)
            y.noalias() += off_[spr_[e]] * xi[col_[e]];
        yo[p] = y;
    }
    for (const Block3& blk : extra_)
        if (free_[blk.i])
            yo[blk.i] += blk.m * xi[blk.j];
    filterContacts(out);
}

Vec3 ImplicitEuler::row(std::size_t p, const std::vector<Vec3>& x) const {
    Vec3 y = diag_[p] * x[p];
    for (Index e = rowStart_[p]; e < rowStart_[p + 1]; ++e)
        y.noalias() += off_[spr_[e]] * x[col_[e]];
    return y;
}

void ImplicitEuler::filterContacts(std::vector<Vec3>& a) const {
    for (const Index p : activeList_) {
        const Vec3& nrm = found_[contactOf_[p]].normal;
        a[p] -= nrm.dot(a[p]) * nrm;
    }
}

double ImplicitEuler::dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) const {
    const std::size_t chunks = (n_ + kChunk - 1) / kChunk;
    partial_.resize(chunks);
    const std::size_t n = n_; // the parallel threshold is on rows; the loop is over chunks
    TELAR_PARALLEL_FOR(n)
    for (std::size_t c = 0; c < chunks; ++c) {
        double acc = 0.0;
        const std::size_t e = std::min(n, (c + 1) * kChunk);
        for (std::size_t i = c * kChunk; i < e; ++i)
            acc += a[i].dot(b[i]);
        partial_[c] = acc;
    }
    double sum = 0.0;
    for (double p : partial_)
        sum += p;
    return sum;
}

void ImplicitEuler::step(ParticleState& s, double t, double h, DynamicSystem& sys) {
    lastSubsteps_ = 0;
    lastIterations_ = 0;
    const SpringSet* springs = sys.springSet();
    if (!springs || springs->size() == 0) {
        stepOnce(s, t, h, sys);
        lastSubsteps_ = 1;
        return;
    }
    // Start as finely as the last step ended, less one level: an impact lasts a few steps,
    // and retrying the full step each time it would be split again costs a wasted solve.
    deepest_ = 0;
    const int d0 = std::min(startDepth_, kMaxHalvings);
    const int parts = 1 << d0;
    const double hs = h / parts;
    for (int k = 0; k < parts; ++k)
        substep(s, t + k * hs, hs, sys, *springs, d0);
    startDepth_ = std::max(0, deepest_ - 1);
}

void ImplicitEuler::substep(ParticleState& s, double t, double h, DynamicSystem& sys,
                            const SpringSet& springs, int depth) {
    // Step-size control, in the spirit of Baraff & Witkin's (they cut the step when one
    // stretches the cloth too much): one linearised step cannot follow a large rotation —
    // a spring at rest length has no transverse stiffness, so a particle passing a
    // neighbour that a contact stopped stretches it without resistance. A step that raises
    // the largest structural strain by more than kStrainJump is redone as two halves.
    const bool canSplit = depth < kMaxHalvings;
    double before = 0.0;
    if (canSplit) {
        savedX_.resize(kMaxHalvings);
        savedV_.resize(kMaxHalvings);
        savedX_[depth] = s.x;
        savedV_[depth] = s.v;
        before = springs.maxStrain(s.x, SpringKind::Structural);
    }
    stepOnce(s, t, h, sys);
    // Only steps with contacts: elsewhere (a hanging cloth let go) the strain rises smoothly
    // and a split step would just cost more.
    if (canSplit && !cand_.empty() &&
        springs.maxStrain(s.x, SpringKind::Structural) > before + kStrainJump) {
        s.x = savedX_[depth];
        s.v = savedV_[depth];
        substep(s, t, 0.5 * h, sys, springs, depth + 1);
        substep(s, t + 0.5 * h, 0.5 * h, sys, springs, depth + 1);
        return;
    }
    ++lastSubsteps_;
    deepest_ = std::max(deepest_, depth);
}

void ImplicitEuler::stepOnce(ParticleState& s, double t, double h, DynamicSystem& sys) {
    const std::size_t n = s.size();
    const SpringSet* springs = sys.springSet();
    static const SpringSet kNoSprings;
    if (!springs)
        springs = &kNoSprings;
    bool changed = n != n_ || springs->size() != m_;
    for (std::size_t k = 0; k < m_ && !changed; ++k)
        changed = endA_[k] != springs->endA(k) || endB_[k] != springs->endB(k);
    if (changed)
        rebuild(n, *springs);

    const StateView view{s.x, s.v, s.invMass, t};
    f_.resize(n);
    sys.forces(view, f_); // springs and everything else
    assemble(s, h, *springs);
    for (std::size_t p = 0; p < n; ++p)
        free_[p] = s.invMass[p] > 0.0 ? 1 : 0;

    // Jacobians of the other forces: diagonal blocks fold into diag_, the rest go to extra_.
    sys.externalJacobians(view, ext_);
    if (const BendingSet* bending = sys.bendingSet()) // constant blocks, coupling 4 particles
        bending->addJacobians(ext_);
    extra_.clear();
    std::vector<Vec3> extKv; // ∂f/∂x v₀ of the other forces
    if (!ext_.dfdx.empty())
        extKv.assign(n, Vec3::Zero());
    for (const Block3& blk : ext_.dfdx) {
        extKv[blk.i] += blk.m * s.v[blk.j];
        if (blk.i == blk.j)
            diag_[blk.i] -= (h * h) * blk.m;
        else
            extra_.push_back({blk.i, blk.j, -(h * h) * blk.m});
    }
    for (const Block3& blk : ext_.dfdv) {
        if (blk.i == blk.j)
            diag_[blk.i] -= h * blk.m;
        else
            extra_.push_back({blk.i, blk.j, -h * blk.m});
    }

    // Right-hand side b = h (f₀ + h ∂f/∂x v₀) (zero for pinned rows; solve() filters the
    // contact rows); preconditioner P = diag⁻¹.
    b_.resize(n);
    // Warm start from the previous step's Δv (a steady fall or rest repeats it); the
    // filter keeps pinned particles at Δv = 0.
    if (dv_.size() != n)
        dv_.assign(n, Vec3::Zero());
    r_.resize(n);
    c_.resize(n);
    q_.resize(n);
    z_.resize(n);
    const double h2 = h * h;
    TELAR_PARALLEL_FOR(n)
    for (std::size_t p = 0; p < n; ++p) {
        if (!free_[p]) {
            b_[p].setZero();
            precon_[p].setZero();
            continue;
        }
        Vec3 kv = Vec3::Zero();
        for (Index e = rowStart_[p]; e < rowStart_[p + 1]; ++e) {
            const Index k = spr_[e];
            kv += endA_[k] == p ? kv_[k] : Vec3(-kv_[k]);
        }
        b_[p] = h * f_[p] + h2 * kv;
        precon_[p] = diag_[p].inverse();
    }
    if (!extKv.empty())
        for (std::size_t p = 0; p < n; ++p)
            if (free_[p])
                b_[p] += h2 * extKv[p];

    double mass = 0.0;
    for (std::size_t p = 0; p < n; ++p)
        if (free_[p])
            mass += 1.0 / s.invMass[p];
    const double floor2 = mass * kVelocityTolerance * kVelocityTolerance;
    for (std::size_t p = 0; p < n; ++p)
        if (!free_[p])
            dv_[p].setZero();

    // Contacts (§5.1–5.2): constrain, solve, release the pulling ones and catch the
    // penetrating ones, solve again from there.
    gatherContacts(s, h, sys);
    int iterations = 0, pass = 0;
    for (;;) {
        activeList_.clear();
        for (const Index p : cand_)
            if (active_[p]) {
                activeList_.push_back(p);
                // Δv = S Δv_warm + (I − S) z: the normal part is prescribed so that
                // x₀ + h v₁ lands on the moving surface, (v₁ − v_obs)·n = −gap/h.
                const Contact& c = found_[contactOf_[p]];
                const double zn = c.velocity.dot(c.normal) - c.gap / h - s.v[p].dot(c.normal);
                dv_[p] += (zn - dv_[p].dot(c.normal)) * c.normal;
            }
        iterations += solve(floor2);
        ++pass;
        if (pass >= kContactPasses || cand_.empty())
            break;
        bool setChanged = false;
        for (const Index p : cand_) {
            const Contact& c = found_[contactOf_[p]];
            if (active_[p]) {
                // The constraint impulse e = A Δv − b along n; < 0 pulls the particle in.
                Vec3 e = row(p, dv_) - b_[p];
                for (const Block3& blk : extra_)
                    if (blk.i == p)
                        e += blk.m * dv_[blk.j];
                if (e.dot(c.normal) * s.invMass[p] < -kReleaseSpeed) {
                    active_[p] = 0;
                    setChanged = true;
                }
            } else {
                const double gap1 = c.gap + h * (s.v[p] + dv_[p] - c.velocity).dot(c.normal);
                if (gap1 < -kActivateDepth) {
                    active_[p] = 1;
                    setChanged = true;
                }
            }
        }
        if (!setChanged)
            break;
    }
    lastIterations_ += iterations;
    lastPasses_ = pass;
    lastContacts_ = activeList_.size();

    // Coulomb friction with the constraint's normal impulse (per unit mass) plus the
    // inward normal velocity removed at the end: the colliders after the step then find
    // these particles on the surface at rest along n and do nothing more.
    for (const Index p : activeList_) {
        const Contact& c = found_[contactOf_[p]];
        Vec3 e = row(p, dv_) - b_[p];
        for (const Block3& blk : extra_)
            if (blk.i == p)
                e += blk.m * dv_[blk.j];
        const Vec3 v1 = s.v[p] + dv_[p];
        const double removed = std::max(0.0, -(v1 - c.velocity).dot(c.normal));
        const double impulse = std::max(0.0, e.dot(c.normal)) * s.invMass[p] + removed;
        if (c.friction > 0.0 && impulse > 0.0) {
            const Vec3 rel = v1 - c.velocity;
            const Vec3 vt = rel - rel.dot(c.normal) * c.normal;
            const double vtl = vt.norm();
            if (vtl > 0.0)
                dv_[p] -= std::min(1.0, c.friction * impulse / vtl) * vt;
        }
    }

    TELAR_PARALLEL_FOR(n)
    for (std::size_t p = 0; p < n; ++p) {
        s.v[p] += dv_[p];
        s.x[p] += h * s.v[p];
    }
    for (const Index p : activeList_) {
        const Contact& c = found_[contactOf_[p]];
        const double vn = (s.v[p] - c.velocity).dot(c.normal);
        if (vn < 0.0)
            s.v[p] -= vn * c.normal; // it arrived: inelastic, like the colliders
    }
    // The next step starts from this contact set.
    for (const Index p : cand_)
        touched_[p] = 0;
    for (const Index p : activeList_)
        touched_[p] = 1;
}

void ImplicitEuler::gatherContacts(const ParticleState& s, double h, DynamicSystem& sys) {
    const std::size_t n = s.size();
    sys.contacts(s, h, kContactBand + kAccelerationBand * h * h, found_);
    if (contactOf_.size() != n) {
        cand_.clear();
        contactOf_.assign(n, -1);
        active_.assign(n, 0);
        touched_.assign(n, 0);
    }
    for (const Index p : cand_) {
        contactOf_[p] = -1;
        active_[p] = 0;
    }
    cand_.clear();
    activeList_.clear();
    // One contact per particle, the deepest (touching two obstacles at once is left to the
    // colliders after the step).
    for (std::size_t k = 0; k < found_.size(); ++k) {
        const Index p = found_[k].particle;
        if (p >= n || !free_[p])
            continue;
        if (contactOf_[p] < 0)
            cand_.push_back(p);
        else if (found_[k].gap >= found_[contactOf_[p]].gap)
            continue;
        contactOf_[p] = static_cast<int>(k);
    }
    std::sort(cand_.begin(), cand_.end());
    // First active set: in contact at the end of the last step, or heading inside on the
    // current velocity. The passes in step() correct it.
    for (const Index p : cand_) {
        const Contact& c = found_[contactOf_[p]];
        const double gap1 = c.gap + h * (s.v[p] - c.velocity).dot(c.normal);
        active_[p] = (touched_[p] && c.gap < kContactBand) || gap1 < -kActivateDepth ? 1 : 0;
    }
    for (std::size_t p = 0; p < n; ++p)
        if (touched_[p] && contactOf_[p] < 0)
            touched_[p] = 0;
}

int ImplicitEuler::solve(double floor2) {
    // Modified PCG (Baraff & Witkin §5.3) from dv_: the residual and the search direction
    // are filtered, so the constrained components of Δv stay as prescribed.
    const std::size_t n = n_;
    auto precondition = [&](const std::vector<Vec3>& in, std::vector<Vec3>& out) {
        TELAR_PARALLEL_FOR(n)
        for (std::size_t p = 0; p < n; ++p)
            out[p] = precon_[p] * in[p];
    };
    c_ = b_;
    filterContacts(c_);
    precondition(c_, z_);
    const double delta0 = dot(c_, z_); // (S b)ᵀ P (S b)
    multiply(dv_, q_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t p = 0; p < n; ++p)
        r_[p] = b_[p] - q_[p];
    filterContacts(r_); // S(b − A Δv): multiply() already zeroes pinned rows
    precondition(r_, c_);
    filterContacts(c_);
    double deltaNew = dot(r_, c_);
    // Stop at the relative tolerance, or once rᵀPr ≈ Σ mᵢ|eᵢ|² (e the velocity error)
    // is below the absolute floor: a cloth at rest has a tiny b, and chasing a relative
    // tolerance of it costs iterations that change nothing visible.
    const double eps2 = tolerance_ * tolerance_;
    int it = 0;
    while (it < maxIterations_ && deltaNew > std::max(eps2 * delta0, floor2)) {
        multiply(c_, q_);
        const double cq = dot(c_, q_);
        if (!(cq > 0.0))
            break; // not positive definite along c: keep what we have
        const double alpha = deltaNew / cq;
        TELAR_PARALLEL_FOR(n)
        for (std::size_t p = 0; p < n; ++p) {
            dv_[p] += alpha * c_[p];
            r_[p] -= alpha * q_[p];
            z_[p] = precon_[p] * r_[p];
        }
        const double deltaOld = deltaNew;
        deltaNew = dot(r_, z_);
        const double beta = deltaNew / deltaOld;
        TELAR_PARALLEL_FOR(n)
        for (std::size_t p = 0; p < n; ++p)
            c_[p] = z_[p] + beta * c_[p];
        filterContacts(c_);
        ++it;
    }
    return it;
}

} // namespace telar::physics
