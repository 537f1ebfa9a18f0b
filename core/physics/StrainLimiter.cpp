#include "StrainLimiter.h"

#include "ConstraintColoring.h"
#include "Parallel.h"
#include "SpringSet.h"

#include <cmath>

namespace telar::physics {

void StrainLimiter::rebuild(const SpringSet& springs, std::size_t particleCount,
                            std::span<const Cloth> cloths) {
    std::vector<Index> a, b, which;
    for (std::size_t k = 0; k < springs.size(); ++k)
        if (springs.kind(k) == SpringKind::Structural && springs.restLength(k) > 0.0) {
            a.push_back(springs.endA(k));
            b.push_back(springs.endB(k));
            which.push_back(static_cast<Index>(k));
        }
    const ConstraintColoring col = ConstraintColoring::build(a, b, particleCount, cloths);
    links_.resize(col.order.size());
    for (std::size_t q = 0; q < col.order.size(); ++q) {
        const Index k = col.order[q];
        links_[q] = Link{a[k], b[k], springs.restLength(which[k])};
    }
    colourStart_ = col.start;
    springCount_ = springs.size();
    particleCount_ = particleCount;
}

std::size_t StrainLimiter::apply(ParticleState& s, const SpringSet& springs,
                                 std::span<const Cloth> cloths, double limit, double h,
                                 int maxSweeps) {
    if (springs.size() != springCount_ || s.size() != particleCount_)
        rebuild(springs, s.size(), cloths);
    const std::size_t n = s.size();
    x0_ = s.x;
    Vec3* x = s.x.data();
    const double* w = s.invMass.data();
    const Link* links = links_.data();
    const double ratio = 1.0 + limit;
    std::size_t total = 0;
    for (int sweep = 0; sweep < maxSweeps; ++sweep) {
        std::size_t fixes = 0; // an integer sum: exact in any order
        for (std::size_t c = 0; c + 1 < colourStart_.size(); ++c) {
            const std::size_t b = colourStart_[c], e = colourStart_[c + 1];
            [[maybe_unused]] const bool parallel = e - b >= kParallelThreshold && threadCount() > 1;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) reduction(+ : fixes) if (parallel)                     \
    num_threads(threadCount())
#endif
            for (std::size_t q = b; q < e; ++q) {
                const Link& l = links[q];
                const double wsum = w[l.a] + w[l.b];
                if (wsum == 0.0)
                    continue;
                const Vec3 d = x[l.b] - x[l.a];
                const double len = d.norm();
                const double maxLen = ratio * l.rest;
                if (len <= maxLen)
                    continue;
                const Vec3 corr = ((len - maxLen) / (len * wsum)) * d;
                x[l.a] += w[l.a] * corr;
                x[l.b] -= w[l.b] * corr;
                ++fixes;
            }
        }
        total += fixes;
        if (fixes == 0) // nothing was over the limit: done
            break;
    }
    if (h > 0.0) {
        const double invH = 1.0 / h;
        TELAR_PARALLEL_FOR(n)
        for (std::size_t i = 0; i < n; ++i)
            if (w[i] > 0.0)
                s.v[i] += invH * (x[i] - x0_[i]);
    }
    return total;
}

} // namespace telar::physics
