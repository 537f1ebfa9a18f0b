#include "ImplicitEuler.h"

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

    // Right-hand side b = h (f₀ + h ∂f/∂x v₀), filtered; preconditioner P = diag⁻¹.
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

    // Modified PCG (Baraff & Witkin §5.3), started from the warm Δv; z = 0 (pinned
    // particles keep their velocity).
    auto precondition = [&](const std::vector<Vec3>& in, std::vector<Vec3>& out) {
        TELAR_PARALLEL_FOR(n)
        for (std::size_t p = 0; p < n; ++p)
            out[p] = precon_[p] * in[p];
    };
    for (std::size_t p = 0; p < n; ++p)
        if (!free_[p])
            dv_[p].setZero();
    precondition(b_, z_);
    const double delta0 = dot(b_, z_);
    multiply(dv_, q_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t p = 0; p < n; ++p)
        r_[p] = b_[p] - q_[p]; // S(b - A Δv): multiply() already zeroes pinned rows
    precondition(r_, c_);
    double deltaNew = dot(r_, c_);
    // Stop at the relative tolerance, or once rᵀPr ≈ Σ mᵢ|eᵢ|² (e the velocity error)
    // is below the absolute floor: a cloth at rest has a tiny b, and chasing a relative
    // tolerance of it costs iterations that change nothing visible.
    double mass = 0.0;
    for (std::size_t p = 0; p < n; ++p)
        if (free_[p])
            mass += 1.0 / s.invMass[p];
    const double floor2 = mass * kVelocityTolerance * kVelocityTolerance;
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
        ++it;
    }
    lastIterations_ = it;

    TELAR_PARALLEL_FOR(n)
    for (std::size_t p = 0; p < n; ++p) {
        s.v[p] += dv_[p];
        s.x[p] += h * s.v[p];
    }
}

} // namespace telar::physics
