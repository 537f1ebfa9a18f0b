#include "SpringSet.h"

#include "Force.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

void SpringSet::add(Index a, Index b, double restLength, SpringKind kind, const SpringParams& p) {
    ++revision_;
    a_.push_back(a);
    b_.push_back(b);
    rest_.push_back(restLength);
    k_.push_back(p.stiffness);
    c_.push_back(p.damping);
    kind_.push_back(kind);
}

void SpringSet::clear() {
    ++revision_;
    a_.clear();
    b_.clear();
    rest_.clear();
    k_.clear();
    c_.clear();
    kind_.clear();
    start_.clear();
    adj_.clear();
}

void SpringSet::finalize(std::size_t particleCount) {
    start_.assign(particleCount + 1, 0);
    for (std::size_t s = 0; s < a_.size(); ++s) {
        ++start_[a_[s] + 1];
        ++start_[b_[s] + 1];
    }
    for (std::size_t p = 0; p < particleCount; ++p)
        start_[p + 1] += start_[p];
    adj_.assign(start_.back(), 0);
    std::vector<Index> fill(start_.begin(), start_.end() - 1);
    for (std::size_t s = 0; s < a_.size(); ++s) {
        adj_[fill[a_[s]]++] = static_cast<Index>(s << 1);
        adj_[fill[b_[s]]++] = static_cast<Index>((s << 1) | 1u);
    }
    scratch_.resize(a_.size());
}

void SpringSet::accumulate(const StateView& s, std::span<Vec3> f) const {
    const std::size_t n = a_.size();
    if (scratch_.size() != n)
        scratch_.resize(n);
    const Vec3* x = s.x.data();
    const Vec3* v = s.v.data();
    Vec3* out = scratch_.data();
    TELAR_PARALLEL_FOR(n)
    for (std::size_t k = 0; k < n; ++k) {
        const Index a = a_[k], b = b_[k];
        Vec3 d = x[b] - x[a];
        const double len = d.norm();
        if (len > 0.0)
            d /= len;
        else
            d.setZero();
        const double fs = k_[k] * (len - rest_[k]) + c_[k] * d.dot(v[b] - v[a]);
        out[k] = fs * d; // force on a; b gets the opposite
    }
    const std::size_t np = start_.empty() ? 0 : start_.size() - 1;
    Vec3* fo = f.data();
    TELAR_PARALLEL_FOR(np)
    for (std::size_t p = 0; p < np; ++p) {
        Vec3 acc = Vec3::Zero();
        for (Index e = start_[p]; e < start_[p + 1]; ++e) {
            const Index code = adj_[e];
            const Vec3& fk = out[code >> 1];
            if (code & 1u)
                acc -= fk;
            else
                acc += fk;
        }
        fo[p] += acc;
    }
}

void SpringSet::addJacobians(const StateView& s, JacobianBlocks& j) const {
    // Baraff & Witkin 1998 §4.2 for f_a = k(|d|-L0) d̂ + c (d̂·(v_b - v_a)) d̂, d = x_b - x_a:
    // ∂f_a/∂x_b = k (d̂d̂ᵀ + (1 - L0/|d|)(I - d̂d̂ᵀ)) (damping's ∂/∂x is dropped, as usual),
    // ∂f_a/∂v_b = c d̂d̂ᵀ; ∂f_a/∂x_a = -∂f_a/∂x_b, and symmetric for b.
    const std::size_t n = a_.size();
    j.dfdx.reserve(j.dfdx.size() + 4 * n);
    j.dfdv.reserve(j.dfdv.size() + 4 * n);
    for (std::size_t k = 0; k < n; ++k) {
        const Index a = a_[k], b = b_[k];
        Vec3 d = s.x[b] - s.x[a];
        const double len = d.norm();
        if (len <= 0.0)
            continue;
        d /= len;
        const Mat3 dd = d * d.transpose();
        // Clamp the transverse term at compression (keeps the matrix definite).
        const double tr = std::max(0.0, 1.0 - rest_[k] / len);
        const Mat3 kx = k_[k] * (dd + tr * (Mat3::Identity() - dd));
        const Mat3 kv = c_[k] * dd;
        j.dfdx.push_back({a, b, kx});
        j.dfdx.push_back({b, a, kx});
        j.dfdx.push_back({a, a, -kx});
        j.dfdx.push_back({b, b, -kx});
        j.dfdv.push_back({a, b, kv});
        j.dfdv.push_back({b, a, kv});
        j.dfdv.push_back({a, a, -kv});
        j.dfdv.push_back({b, b, -kv});
    }
}

void SpringSet::setParams(SpringKind kind, const SpringParams& p) {
    ++revision_;
    for (std::size_t k = 0; k < a_.size(); ++k)
        if (kind_[k] == kind) {
            k_[k] = p.stiffness;
            c_[k] = p.damping;
        }
}

double SpringSet::maxStrain(std::span<const Vec3> x, SpringKind kind, Index* springIndex) const {
    double best = 0.0;
    Index where = 0;
    for (std::size_t k = 0; k < a_.size(); ++k) {
        if (kind_[k] != kind || rest_[k] <= 0.0)
            continue;
        const double strain = ((x[b_[k]] - x[a_[k]]).norm() - rest_[k]) / rest_[k];
        if (!(strain <= best)) { // also catches NaN
            best = strain;
            where = static_cast<Index>(k);
        }
    }
    if (springIndex)
        *springIndex = where;
    return best;
}

double SpringSet::potentialEnergy(std::span<const Vec3> x) const {
    double e = 0.0;
    for (std::size_t k = 0; k < a_.size(); ++k) {
        const double ext = (x[b_[k]] - x[a_[k]]).norm() - rest_[k];
        e += 0.5 * k_[k] * ext * ext;
    }
    return e;
}

} // namespace telar::physics
