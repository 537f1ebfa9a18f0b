#include "BendingSet.h"

#include "Cloth.h"
#include "Fabric.h"
#include "Force.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

void BendingSet::addCloth(const Cloth& c, const Fabric& f) {
    const int nu = c.width, nv = c.height;
    auto gap = [&c](int i0, int j0, int i1, int j1) {
        return (c.restPosition(i1, j1) - c.restPosition(i0, j0)).norm();
    };
    // The width a row stands for (between the midlines to its neighbours: half a cell on
    // the edge rows), and the length a column stands for.
    auto rowWidth = [&](int i, int j) {
        return 0.5 *
               ((j > 0 ? gap(i, j - 1, i, j) : 0.0) + (j + 1 < nv ? gap(i, j, i, j + 1) : 0.0));
    };
    auto columnWidth = [&](int i, int j) {
        return 0.5 *
               ((i > 0 ? gap(i - 1, j, i, j) : 0.0) + (i + 1 < nu ? gap(i, j, i + 1, j) : 0.0));
    };
    auto element = [this](std::array<Index, 4> p, std::array<double, 4> k, double stiffness) {
        if (stiffness > 0.0)
            add(Element{p, k, stiffness});
    };
    for (int j = 0; j < nv; ++j) // curvature along u
        for (int i = 1; i + 1 < nu; ++i) {
            if (!c.hasEdgeU(i - 1, j) || !c.hasEdgeU(i, j))
                continue;
            const double hu = 0.5 * gap(i - 1, j, i + 1, j);
            element({c.global(i - 1, j), c.global(i, j), c.global(i + 1, j), c.global(i + 1, j)},
                    {1.0, -2.0, 1.0, 0.0}, f.bendingWarp * rowWidth(i, j) / (hu * hu * hu));
        }
    for (int i = 0; i < nu; ++i) // curvature along v
        for (int j = 1; j + 1 < nv; ++j) {
            if (!c.hasEdgeV(i, j - 1) || !c.hasEdgeV(i, j))
                continue;
            const double hv = 0.5 * gap(i, j - 1, i, j + 1);
            element({c.global(i, j - 1), c.global(i, j), c.global(i, j + 1), c.global(i, j + 1)},
                    {1.0, -2.0, 1.0, 0.0}, f.bendingWeft * columnWidth(i, j) / (hv * hv * hv));
        }
    const double twist = std::sqrt(f.bendingWarp * f.bendingWeft);
    for (int j = 0; j + 1 < nv; ++j)
        for (int i = 0; i + 1 < nu; ++i)
            if (c.hasCell(i, j))
                element({c.global(i, j), c.global(i + 1, j), c.global(i, j + 1),
                         c.global(i + 1, j + 1)},
                        {1.0, -1.0, -1.0, 1.0},
                        2.0 * twist / (gap(i, j, i + 1, j) * gap(i, j, i, j + 1)));
}

void BendingSet::add(const Element& e) {
    ++revision_;
    elems_.push_back(e);
}

void BendingSet::clear() {
    ++revision_;
    elems_.clear();
    start_.clear();
    adj_.clear();
}

void BendingSet::finalize(std::size_t particleCount) {
    start_.assign(particleCount + 1, 0);
    for (const Element& e : elems_)
        for (const Index p : e.p)
            ++start_[p + 1];
    for (std::size_t p = 0; p < particleCount; ++p)
        start_[p + 1] += start_[p];
    adj_.assign(start_.back(), 0);
    std::vector<Index> fill(start_.begin(), start_.end() - 1);
    for (std::size_t e = 0; e < elems_.size(); ++e)
        for (int k = 0; k < 4; ++k)
            adj_[fill[elems_[e].p[k]]++] = static_cast<Index>(e * 4 + k);
    scratch_.resize(elems_.size());
    stiffDiag_.assign(particleCount, 0.0);
    for (const Element& e : elems_)
        for (int k = 0; k < 4; ++k)
            stiffDiag_[e.p[k]] += e.stiffness * e.K[k] * e.K[k];
}

void BendingSet::applyStiffness(const Vec3* in, Vec3* out) const {
    const std::size_t n = elems_.size();
    if (scratch_.size() != n)
        scratch_.resize(n);
    const Element* el = elems_.data();
    Vec3* g = scratch_.data();
    TELAR_PARALLEL_FOR(n)
    for (std::size_t e = 0; e < n; ++e) {
        const Element& E = el[e];
        g[e] = E.stiffness * (E.K[0] * in[E.p[0]] + E.K[1] * in[E.p[1]] + E.K[2] * in[E.p[2]] +
                              E.K[3] * in[E.p[3]]);
    }
    const std::size_t np = start_.empty() ? 0 : start_.size() - 1;
    TELAR_PARALLEL_FOR(np)
    for (std::size_t p = 0; p < np; ++p) {
        Vec3 acc = Vec3::Zero();
        for (Index s = start_[p]; s < start_[p + 1]; ++s) {
            const Index code = adj_[s];
            acc += el[code >> 2].K[code & 3u] * g[code >> 2];
        }
        out[p] = acc;
    }
}

void BendingSet::accumulate(std::span<const Vec3> x, std::span<Vec3> f) const {
    if (elems_.empty())
        return;
    const std::size_t np = start_.empty() ? 0 : start_.size() - 1;
    q_.resize(np);
    applyStiffness(x.data(), q_.data());
    for (std::size_t p = 0; p < np; ++p)
        f[p] -= q_[p];
}

void BendingSet::addJacobians(JacobianBlocks& j) const {
    j.dfdx.reserve(j.dfdx.size() + 16 * elems_.size());
    for (const Element& e : elems_)
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                if (e.K[a] != 0.0 && e.K[b] != 0.0)
                    j.dfdx.push_back(
                        {e.p[a], e.p[b], Mat3::Identity() * (-e.stiffness * e.K[a] * e.K[b])});
}

double BendingSet::potentialEnergy(std::span<const Vec3> x) const {
    double sum = 0.0;
    for (const Element& e : elems_) {
        const Vec3 c =
            e.K[0] * x[e.p[0]] + e.K[1] * x[e.p[1]] + e.K[2] * x[e.p[2]] + e.K[3] * x[e.p[3]];
        sum += 0.5 * e.stiffness * c.squaredNorm();
    }
    return sum;
}

namespace {

/// Σ a_i · b_i over the particles, in index order (the same on every thread count).
double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        sum += a[i].dot(b[i]);
    return sum;
}

} // namespace

int BendingSet::implicitStep(std::span<Vec3> x, std::span<const double> invMass, double h,
                             double tolerance, int maxIterations) const {
    const std::size_t np = start_.empty() ? 0 : start_.size() - 1;
    if (elems_.empty() || np == 0)
        return 0;
    const double invH2 = 1.0 / (h * h);
    // Jacobi preconditioner: m/h² + Σ k_e K_i² (the same for x, y and z); 0 marks a row held
    // still (pinned, or no bending element at it: Δx = 0). inertia_ is m/h² on the free rows.
    diag_.resize(np);
    inertia_.resize(np);
    bool anyFree = false;
    for (std::size_t p = 0; p < np; ++p) {
        const bool free = invMass[p] > 0.0 && stiffDiag_[p] > 0.0;
        inertia_[p] = free ? invH2 / invMass[p] : 0.0;
        diag_[p] = free ? stiffDiag_[p] + inertia_[p] : 0.0;
        anyFree = anyFree || free;
    }
    if (!anyFree)
        return 0;
    dx_.assign(np, Vec3::Zero());
    r_.resize(np);
    z_.resize(np);
    p_.resize(np);
    q_.resize(np);
    // r = −K x̃ − A·0 on the free rows.
    applyStiffness(x.data(), r_.data());
    for (std::size_t i = 0; i < np; ++i)
        r_[i] = diag_[i] > 0.0 ? Vec3(-r_[i]) : Vec3::Zero();
    for (std::size_t i = 0; i < np; ++i)
        z_[i] = diag_[i] > 0.0 ? Vec3(r_[i] / diag_[i]) : Vec3::Zero();
    p_ = z_;
    double rz = dot(r_, z_);
    const double stop = tolerance * tolerance * rz;
    int it = 0;
    while (it < maxIterations && rz > stop && rz > 0.0) {
        ++it;
        applyStiffness(p_.data(), q_.data()); // q = A p = (M/h² + K) p on the free rows
        for (std::size_t i = 0; i < np; ++i)
            q_[i] = diag_[i] > 0.0 ? Vec3(q_[i] + inertia_[i] * p_[i]) : Vec3::Zero();
        const double pq = dot(p_, q_);
        if (!(pq > 0.0))
            break;
        const double alpha = rz / pq;
        for (std::size_t i = 0; i < np; ++i) {
            dx_[i] += alpha * p_[i];
            r_[i] -= alpha * q_[i];
            z_[i] = diag_[i] > 0.0 ? Vec3(r_[i] / diag_[i]) : Vec3::Zero();
        }
        const double rzNew = dot(r_, z_);
        const double beta = rzNew / rz;
        rz = rzNew;
        for (std::size_t i = 0; i < np; ++i)
            p_[i] = z_[i] + beta * p_[i];
    }
    for (std::size_t i = 0; i < np; ++i)
        x[i] += dx_[i];
    return it;
}

} // namespace telar::physics
