#include "ClothContact.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(TELAR_HAVE_OPENMP)
#include <omp.h>
#endif

namespace telar::physics {

namespace {

/// A particle and a triangle (or two edges) of one cloth whose rest distance is under
/// this many thicknesses are never a pair. In a flat cloth a particle is at least 0.7 ×
/// the rest distance to the nearest corner from any triangle not at it (the diagonal of a
/// cell passes that close), so 1.7 thicknesses keep every pair of a flat or smoothly bent
/// cloth outside the thickness at any resolution, while a crease that brings the cloth
/// back onto itself meets it.
constexpr double kExcludeThicknesses = 1.7;
/// (Excluding the first ring of neighbours too, 1.5 spacings, was tried: it halves the
/// search at 16,000 particles, but a coarse grid folding over a sphere then passes through
/// itself within a cell: bench drop N = 64 had 189 intersecting pairs after 0.5 s, against 0.)

/// Closest point to p on triangle (a, b, c) as barycentric weights (Ericson, Real-Time
/// Collision Detection, §5.1.5).
Vec3 closestBarycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return {1, 0, 0};
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
        return {0, 1, 0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
        return {0, 0, 1};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const double denom = 1.0 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return {1 - v - w, v, w};
}

/// Whether segment p–q passes through triangle (a, b, c) (Möller & Trumbore 1997, with
/// the ray parameter bounded to the segment). Coplanar segments do not count.
bool segmentHitsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                         const Vec3& c) {
    const Vec3 dir = q - p;
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 h = dir.cross(e2);
    const double det = e1.dot(h);
    const double scale = e1.squaredNorm() * dir.norm() * 1e-12 + 1e-300;
    if (std::abs(det) < scale)
        return false;
    const double inv = 1.0 / det;
    const Vec3 s = p - a;
    const double u = inv * s.dot(h);
    if (u < 0.0 || u > 1.0)
        return false;
    const Vec3 qv = s.cross(e1);
    const double v = inv * dir.dot(qv);
    if (v < 0.0 || u + v > 1.0)
        return false;
    const double t = inv * e2.dot(qv);
    return t >= 0.0 && t <= 1.0;
}

/// A uniform grid hashed into buckets: items are boxes, inserted into every cell they
/// cover; a query visits the items of the cells a box covers (items of other cells that
/// share a bucket too: the caller tests the boxes).
struct BoxHash {
    double cell = 1.0;
    Vec3 origin = Vec3::Zero();
    std::size_t buckets = 1;

    std::int64_t coord(double v, double o) const {
        return static_cast<std::int64_t>(std::floor((v - o) / cell));
    }
    std::size_t bucket(std::int64_t i, std::int64_t j, std::int64_t k) const {
        const auto h = static_cast<std::uint64_t>(i) * 73856093ULL ^
                       static_cast<std::uint64_t>(j) * 19349663ULL ^
                       static_cast<std::uint64_t>(k) * 83492791ULL;
        return static_cast<std::size_t>(h % buckets);
    }
    /// Calls f(bucket) for every cell of [lo, hi] (at most maxCells, else for every
    /// bucket: a box that large is rare and correctness comes first).
    template <class F> void forCells(const Vec3& lo, const Vec3& hi, F&& f) const {
        const std::int64_t i0 = coord(lo.x(), origin.x()), i1 = coord(hi.x(), origin.x());
        const std::int64_t j0 = coord(lo.y(), origin.y()), j1 = coord(hi.y(), origin.y());
        const std::int64_t k0 = coord(lo.z(), origin.z()), k1 = coord(hi.z(), origin.z());
        const double cells = double(i1 - i0 + 1) * double(j1 - j0 + 1) * double(k1 - k0 + 1);
        if (cells > static_cast<double>(buckets)) {
            for (std::size_t b = 0; b < buckets; ++b)
                f(b);
            return;
        }
        for (std::int64_t i = i0; i <= i1; ++i)
            for (std::int64_t j = j0; j <= j1; ++j)
                for (std::int64_t k = k0; k <= k1; ++k)
                    f(bucket(i, j, k));
    }
};

/// Fills start/items with the boxes [lo[t], hi[t]] bucketed by h (counting sort, in place:
/// bucket b's items are items[start[b], start[b + 1]); no allocation once the vectors have
/// grown, since this runs every substep).
void fillBuckets(const BoxHash& h, std::span<const Vec3> lo, std::span<const Vec3> hi,
                 std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& items) {
    start.assign(h.buckets + 1, 0);
    for (std::size_t t = 0; t < lo.size(); ++t)
        h.forCells(lo[t], hi[t], [&](std::size_t b) { ++start[b + 1]; });
    for (std::size_t b = 0; b < h.buckets; ++b)
        start[b + 1] += start[b]; // start[b + 1]: the end of bucket b
    items.resize(start.back());
    // Filled from each bucket's end down, start[b + 1] ends at bucket b's beginning; shifted
    // back by one afterwards. (The order within a bucket does not matter: every search
    // sorts its pairs.)
    for (std::size_t t = 0; t < lo.size(); ++t)
        h.forCells(lo[t], hi[t],
                   [&](std::size_t b) { items[--start[b + 1]] = static_cast<std::uint32_t>(t); });
    std::copy(start.begin() + 1, start.end(), start.begin());
    start.back() = static_cast<std::uint32_t>(items.size());
}

/// A hash whose cells are about the size of a typical box (`sizes`: scratch).
BoxHash makeHash(std::span<const Vec3> lo, std::span<const Vec3> hi, double minCell,
                 std::vector<double>& sizes) {
    BoxHash h;
    if (lo.empty())
        return h;
    sizes.resize(lo.size());
    Vec3 origin = lo[0];
    for (std::size_t t = 0; t < lo.size(); ++t) {
        sizes[t] = (hi[t] - lo[t]).maxCoeff();
        origin = origin.cwiseMin(lo[t]);
    }
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    h.cell = std::max({sizes[sizes.size() / 2], minCell, 1e-6});
    h.origin = origin;
    h.buckets = std::max<std::size_t>(64, 2 * lo.size());
    return h;
}

bool overlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
    return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

/// Pair searches cost microseconds per item: worth two threads from a few hundred.
constexpr std::size_t kContactParallelThreshold = 512;

/// Calls body(share, begin, end) for contiguous shares of [0, n), one per thread, in
/// parallel when worth it; the shares a serial run does not use stay untouched.
template <class F> void forShares(std::size_t n, F&& body) {
#if defined(TELAR_HAVE_OPENMP)
    [[maybe_unused]] const bool parallel = threadCount() > 1 && n >= kContactParallelThreshold;
#pragma omp parallel if (parallel) num_threads(threadCount())
    {
        const auto tid = static_cast<std::size_t>(omp_get_thread_num());
        const auto nth = static_cast<std::size_t>(omp_get_num_threads());
        body(tid, n * tid / nth, n * (tid + 1) / nth);
    }
#else
    body(std::size_t{0}, std::size_t{0}, n);
#endif
}

/// one(k, out, seen, stamp) for every k of [0, n), in contiguous shares, each thread into its
/// own buffer with its own visited stamps (`seen`, over `items` items), then the buffers
/// appended to `all` in order: the order of k, whatever the thread count.
template <class T, class F>
void gatherInShares(std::size_t n, std::size_t items, std::vector<std::vector<T>>& buffers,
                    std::vector<std::vector<std::uint32_t>>& seen, std::vector<T>& all, F&& one) {
    const auto threads = static_cast<std::size_t>(std::max(1, threadCount()));
    buffers.resize(threads);
    seen.resize(threads);
    for (auto& v : buffers)
        v.clear();
    forShares(n, [&](std::size_t tid, std::size_t b, std::size_t e) {
        seen[tid].assign(items, 0);
        std::uint32_t stamp = 0;
        for (std::size_t k = b; k < e; ++k)
            one(k, buffers[tid], seen[tid], stamp);
    });
    for (const auto& v : buffers)
        all.insert(all.end(), v.begin(), v.end());
}

} // namespace

void ClothContact::configure(std::span<const Cloth> cloths, const ClothContactSettings& s) {
    settings_ = s;
    tris_ = clothTriangles(cloths);
    Index particles = 0;
    for (const Cloth& c : cloths)
        particles = std::max<Index>(particles, c.first + c.count());
    clothOf_.assign(particles, -1);
    rest_.assign(particles, Vec3::Zero());
    thickness_.clear();
    exclude_.clear();
    for (std::size_t k = 0; k < cloths.size(); ++k) {
        const Cloth& c = cloths[k];
        for (int j = 0; j < c.height; ++j)
            for (int i = 0; i < c.width; ++i) {
                clothOf_[c.global(i, j)] = static_cast<int>(k);
                rest_[c.global(i, j)] = c.restPosition(i, j);
            }
        thickness_.push_back(c.thickness);
        exclude_.push_back(kExcludeThicknesses * c.thickness);
    }
    pairs_.clear();
    edgePairs_.clear();
    edges_.clear();
    edgeCloth_.clear();
    std::vector<std::pair<std::array<Index, 2>, int>> all;
    for (const ContactTriangle& t : tris_)
        for (int e = 0; e < 3; ++e) {
            Index a = t.v[e], b = t.v[(e + 1) % 3];
            if (a > b)
                std::swap(a, b);
            all.push_back({{a, b}, t.cloth});
        }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    for (const auto& [e, c] : all) {
        edges_.push_back(e);
        edgeCloth_.push_back(c);
    }
}

void ClothContact::find(std::span<const Vec3> x0, std::span<const Vec3> x1,
                        std::span<const double> invMass, double widen) {
    pairs_.clear();
    const std::size_t np = clothOf_.size();
    plo_.resize(np);
    phi_.resize(np);
    TELAR_PARALLEL_FOR(np)
    for (std::size_t p = 0; p < np; ++p) {
        plo_[p] = x0[p].cwiseMin(x1[p]);
        phi_[p] = x0[p].cwiseMax(x1[p]);
    }
    if (tris_.empty())
        return;
    const double maxThickness = this->maxThickness();
    const double grow = maxThickness + widen;
    const std::size_t nt = tris_.size();
    lo_.resize(nt);
    hi_.resize(nt);
    TELAR_PARALLEL_FOR(nt)
    for (std::size_t t = 0; t < nt; ++t) {
        Vec3 lo = plo_[tris_[t].v[0]], hi = phi_[tris_[t].v[0]];
        for (Index p : tris_[t].v) {
            lo = lo.cwiseMin(plo_[p]);
            hi = hi.cwiseMax(phi_[p]);
        }
        lo_[t] = lo.array() - grow;
        hi_[t] = hi.array() + grow;
    }
    const BoxHash h = makeHash(lo_, hi_, 2.0 * maxThickness, sizeScratch_);
    fillBuckets(h, lo_, hi_, bucketStart_, bucketItems_);
    // The pairs of one particle, in triangle order (whatever order the buckets gave).
    auto one = [&](std::size_t p, std::vector<Pair>& out, std::vector<std::uint32_t>& seen,
                   std::uint32_t& stamp) {
        const int cp = clothOf_[p];
        if (cp < 0)
            return;
        const Vec3 &plo = plo_[p], &phi = phi_[p];
        ++stamp;
        const std::size_t firstPair = out.size();
        h.forCells(plo, phi, [&](std::size_t bucket) {
            for (std::uint32_t q = bucketStart_[bucket]; q < bucketStart_[bucket + 1]; ++q) {
                const std::uint32_t t = bucketItems_[q];
                if (seen[t] == stamp)
                    continue;
                seen[t] = stamp;
                const ContactTriangle& tri = tris_[t];
                if (tri.v[0] == p || tri.v[1] == p || tri.v[2] == p)
                    continue;
                if (tri.cloth == cp ? !settings_.self : !settings_.between)
                    continue;
                if (!overlap(plo, phi, lo_[t], hi_[t]))
                    continue;
                if (invMass[p] == 0.0 && invMass[tri.v[0]] == 0.0 && invMass[tri.v[1]] == 0.0 &&
                    invMass[tri.v[2]] == 0.0)
                    continue;
                // Neighbours in the cloth's rest shape first: the cheapest test that
                // removes a pair.
                if (tri.cloth == cp) {
                    double nearest = std::numeric_limits<double>::infinity();
                    for (Index c : tri.v)
                        nearest = std::min(nearest, (rest_[c] - rest_[p]).norm());
                    if (nearest < exclude_[static_cast<std::size_t>(cp)])
                        continue;
                }
                // Farther from the triangle at both ends of the motion than the thickness
                // plus how far they moved against each other (and the widening of a
                // predicted end): no contact in this motion.
                {
                    const Vec3 &e0 = x1[tri.v[0]], &e1 = x1[tri.v[1]], &e2 = x1[tri.v[2]];
                    const Vec3 we = closestBarycentric(x1[p], e0, e1, e2);
                    const double far = (x1[p] - (we[0] * e0 + we[1] * e1 + we[2] * e2)).norm();
                    double motion = (x1[p] - x0[p]).norm();
                    for (Index c : tri.v)
                        motion = std::max(motion, (x1[p] - x0[p] - (x1[c] - x0[c])).norm());
                    if (far > maxThickness + motion + widen)
                        continue;
                }
                // The side the particle starts on: of the triangle's normal at the start.
                const Vec3 &ta = x0[tri.v[0]], &tb = x0[tri.v[1]], &tc = x0[tri.v[2]];
                const Vec3 n = (tb - ta).cross(tc - ta);
                const Vec3 w = closestBarycentric(x0[p], ta, tb, tc);
                const Vec3 qp = w[0] * ta + w[1] * tb + w[2] * tc;
                const double thick = 0.5 * (thickness_[static_cast<std::size_t>(cp)] +
                                            thickness_[static_cast<std::size_t>(tri.cloth)]);
                // The side means something only for a particle over the triangle (within
                // the thickness of its rim): one beside it, level with it, takes the side
                // it is on when it first comes over it (project()).
                const double nl = n.norm();
                float side = 0.0f;
                if (nl > 0.0) {
                    const Vec3 nn = n / nl;
                    const double d0 = (x0[p] - qp).dot(nn);
                    if ((x0[p] - qp - d0 * nn).squaredNorm() <= thick * thick)
                        side = d0 > 0.0   ? 1.0f
                               : d0 < 0.0 ? -1.0f
                                          : ((x1[p] - x0[p]).dot(nn) > 0.0 ? -1.0f : 1.0f);
                }
                out.push_back({static_cast<Index>(p), t, side, static_cast<float>(thick)});
            }
        });
        std::sort(out.begin() + static_cast<std::ptrdiff_t>(firstPair), out.end(),
                  [](const Pair& l, const Pair& r) { return l.triangle < r.triangle; });
    };
    gatherInShares(np, nt, threadPairs_, threadSeen_, pairs_, one);
    findEdges(x0, x1, invMass, grow, widen);
}

double ClothContact::maxThickness() const {
    double m = 0.0;
    for (const double t : thickness_)
        m = std::max(m, t);
    return m;
}

namespace {
std::pair<double, double> closestSegmentParams(const Vec3& p1, const Vec3& q1, const Vec3& p2,
                                               const Vec3& q2);
} // namespace

void ClothContact::findEdges(std::span<const Vec3> x0, std::span<const Vec3> x1,
                             std::span<const double> invMass, double grow, double widen) {
    edgePairs_.clear();
    const std::size_t ne = edges_.size();
    elo_.resize(ne);
    ehi_.resize(ne);
    TELAR_PARALLEL_FOR(ne)
    for (std::size_t e = 0; e < ne; ++e) {
        const Index a = edges_[e][0], b = edges_[e][1];
        elo_[e] = plo_[a].cwiseMin(plo_[b]).array() - 0.5 * grow;
        ehi_[e] = phi_[a].cwiseMax(phi_[b]).array() + 0.5 * grow;
    }
    const BoxHash h = makeHash(elo_, ehi_, grow, sizeScratch_);
    fillBuckets(h, elo_, ehi_, edgeBucketStart_, edgeBucketItems_);
    // The pairs of edge e with the edges after it, in order.
    auto one = [&](std::size_t e, std::vector<EdgePair>& out, std::vector<std::uint32_t>& seen,
                   std::uint32_t& stamp) {
        ++stamp;
        const int ce = edgeCloth_[e];
        const Index a = edges_[e][0], b = edges_[e][1];
        const std::size_t first = out.size();
        h.forCells(elo_[e], ehi_[e], [&](std::size_t bucket) {
            for (std::uint32_t q = edgeBucketStart_[bucket]; q < edgeBucketStart_[bucket + 1];
                 ++q) {
                const std::uint32_t f = edgeBucketItems_[q];
                if (f <= e || seen[f] == stamp)
                    continue;
                seen[f] = stamp;
                const Index c = edges_[f][0], d = edges_[f][1];
                if (a == c || a == d || b == c || b == d)
                    continue;
                const int cf = edgeCloth_[f];
                if (ce == cf ? !settings_.self : !settings_.between)
                    continue;
                if (!overlap(elo_[e], ehi_[e], elo_[f], ehi_[f]))
                    continue;
                if (invMass[a] + invMass[b] + invMass[c] + invMass[d] == 0.0)
                    continue;
                if (ce == cf) {
                    const double nearest =
                        std::min({(rest_[a] - rest_[c]).norm(), (rest_[a] - rest_[d]).norm(),
                                  (rest_[b] - rest_[c]).norm(), (rest_[b] - rest_[d]).norm()});
                    if (nearest < exclude_[static_cast<std::size_t>(ce)])
                        continue;
                }
                const double thick = 0.5 * (thickness_[static_cast<std::size_t>(ce)] +
                                            thickness_[static_cast<std::size_t>(cf)]);
                {
                    const auto [s1, t1] = closestSegmentParams(x1[a], x1[b], x1[c], x1[d]);
                    const Vec3 p1 = x1[a] + s1 * (x1[b] - x1[a]), p2 = x1[c] + t1 * (x1[d] - x1[c]);
                    const Vec3 q1 = x0[a] + s1 * (x0[b] - x0[a]), q2 = x0[c] + t1 * (x0[d] - x0[c]);
                    const double motion =
                        ((p1 - p2) - (q1 - q2)).norm() +
                        std::max({(x1[a] - x0[a]).norm(), (x1[b] - x0[b]).norm(),
                                  (x1[c] - x0[c]).norm(), (x1[d] - x0[d]).norm()});
                    if ((p1 - p2).norm() > thick + motion + widen)
                        continue;
                }
                out.push_back({static_cast<std::uint32_t>(e), f, static_cast<float>(thick)});
            }
        });
        std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                  [](const EdgePair& l, const EdgePair& r) { return l.e2 < r.e2; });
    };
    gatherInShares(ne, ne, threadEdgePairs_, threadSeen_, edgePairs_, one);
}

namespace {
/// Closest points of segments p1–q1 and p2–q2 as parameters (s, t) in [0, 1] (Ericson,
/// Real-Time Collision Detection, §5.1.9).
std::pair<double, double> closestSegmentParams(const Vec3& p1, const Vec3& q1, const Vec3& p2,
                                               const Vec3& q2) {
    const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    const double eps = 1e-20;
    double s = 0.0, t = 0.0;
    if (a <= eps && e <= eps)
        return {0.0, 0.0};
    if (a <= eps) {
        t = std::clamp(f / e, 0.0, 1.0);
        return {0.0, t};
    }
    const double c = d1.dot(r);
    if (e <= eps)
        return {std::clamp(-c / a, 0.0, 1.0), 0.0};
    const double b = d1.dot(d2);
    const double denom = a * e - b * b;
    s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
    t = (b * s + f) / e;
    if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
    } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
    }
    return {s, t};
}
} // namespace

void ClothContact::setHeld(std::span<const Vec3> normals) {
    held_.assign(normals.begin(), normals.end());
}

double ClothContact::weight(Index k, const Vec3& dir, std::span<const double> invMass) const {
    if (!held_.empty() && held_[k].dot(dir) < 0.0)
        return 0.0; // would go into the obstacle that holds it
    return invMass[k];
}

double ClothContact::projectEdges(std::span<Vec3> x, std::span<const Vec3> prevX,
                                  std::span<const double> invMass) {
    double worst = 0.0;
    for (const EdgePair& pr : edgePairs_) {
        const Index a = edges_[pr.e1][0], b = edges_[pr.e1][1];
        const Index c = edges_[pr.e2][0], d = edges_[pr.e2][1];
        const auto [s, t] = closestSegmentParams(x[a], x[b], x[c], x[d]);
        // Interior closest points only: at an end the point–triangle pairs act.
        if (s <= 0.0 || s >= 1.0 || t <= 0.0 || t >= 1.0)
            continue;
        const Vec3 dv = (x[a] + s * (x[b] - x[a])) - (x[c] + t * (x[d] - x[c]));
        const Vec3 dPrev =
            (prevX[a] + s * (prevX[b] - prevX[a])) - (prevX[c] + t * (prevX[d] - prevX[c]));
        const double thick = pr.thickness;
        const double dist = dv.norm();
        // Crossed: the direction between the closest points turned round, and they are no
        // farther apart than their motion against each other in this (sub)step allows.
        const double moved = (dv - dPrev).norm();
        const bool crossed = dv.dot(dPrev) < 0.0 && dist <= moved + thick;
        if (!crossed && dist >= thick)
            continue;
        // The direction to keep: from where they were at the start of the (sub)step if
        // they crossed since (or are too close to tell), else the present one.
        Vec3 n = crossed || dist < 1e-9 ? dPrev : dv;
        const double nl = n.norm();
        if (nl <= 0.0)
            continue;
        n /= nl;
        const double gap = dv.dot(n);
        const double C = thick - gap; // > 0
        if (C <= 0.0)
            continue;
        const double wa = weight(a, n, invMass) * (1 - s), wb = weight(b, n, invMass) * s;
        const double wc = weight(c, -n, invMass) * (1 - t), wd = weight(d, -n, invMass) * t;
        const double denom = wa * (1 - s) + wb * s + wc * (1 - t) + wd * t;
        if (denom <= 0.0)
            continue;
        worst = std::max(worst, C);
        const double lever = std::max({wa, wb, wc, wd}) / denom;
        const double lambda = std::min(C / denom, 2.0 * C / (lever * denom));
        x[a] += (wa * lambda) * n;
        x[b] += (wb * lambda) * n;
        x[c] -= (wc * lambda) * n;
        x[d] -= (wd * lambda) * n;
    }
    return worst;
}

double ClothContact::project(std::span<Vec3> x, std::span<const Vec3> prevX,
                             std::span<const double> invMass) {
    double worst = 0.0;
    const double mu = settings_.friction;
    for (Pair& pr : pairs_) {
        const ContactTriangle& tri = tris_[pr.triangle];
        const Index p = pr.particle;
        Vec3& xa = x[tri.v[0]];
        Vec3& xb = x[tri.v[1]];
        Vec3& xc = x[tri.v[2]];
        Vec3 n = (xb - xa).cross(xc - xa);
        const double nl = n.norm();
        if (nl <= 0.0)
            continue;
        n /= nl;
        const Vec3 w = closestBarycentric(x[p], xa, xb, xc);
        const Vec3 q = w[0] * xa + w[1] * xb + w[2] * xc;
        const double thick = pr.thickness;
        // The side: the particle's present side of the plane, unless its motion against
        // the triangle in this (sub)step passed through the triangle: then the side it
        // came from (the projection of the last substep left it outside the thickness).
        const double h = (x[p] - q).dot(n);
        if ((x[p] - q - h * n).squaredNorm() > thick * thick)
            continue; // beside the triangle
        const Vec3 &pa = prevX[tri.v[0]], &pb = prevX[tri.v[1]], &pc = prevX[tri.v[2]];
        const Vec3 from = prevX[p] + (q - (w[0] * pa + w[1] * pb + w[2] * pc));
        pr.side = h >= 0.0 ? 1.0f : -1.0f;
        if (segmentHitsTriangle(from, x[p], xa, xb, xc))
            pr.side = -pr.side;
        n *= pr.side;
        const double d = (x[p] - q).dot(n);
        // Only a particle over the triangle (or near its rim) and closer than the
        // thickness, or behind it, is pushed: one far off to the side is not. Behind it by
        // more than it moved against the triangle in this (sub)step it did not pass
        // through the triangle now but went round its edge, earlier: left alone.
        if (d >= thick || (x[p] - q - d * n).squaredNorm() > thick * thick)
            continue;
        const double wp = weight(p, n, invMass);
        const double wa = weight(tri.v[0], -n, invMass), wb = weight(tri.v[1], -n, invMass),
                     wc = weight(tri.v[2], -n, invMass);
        const double denom = wp + w[0] * w[0] * wa + w[1] * w[1] * wb + w[2] * w[2] * wc;
        if (denom <= 0.0)
            continue;
        const double c = thick - d; // > 0
        // When what may move sits at a small barycentric weight (the rest held by an
        // obstacle or a pin) the exact correction would throw it far: no particle moves
        // more than twice the violation.
        const double lever = std::max({wp, w[0] * wa, w[1] * wb, w[2] * wc}) / denom;
        worst = std::max(worst, c);
        const double lambda = std::min(c / denom, 2.0 * c / (lever * denom));
        x[p] += (wp * lambda) * n;
        xa -= (w[0] * wa * lambda) * n;
        xb -= (w[1] * wb * lambda) * n;
        xc -= (w[2] * wc * lambda) * n;
        if (mu <= 0.0)
            continue;
        // Friction: the particle's motion relative to the triangle's point over the step,
        // tangential part, taken back up to μ × the push (static within that).
        const Vec3 qPrev = w[0] * prevX[tri.v[0]] + w[1] * prevX[tri.v[1]] + w[2] * prevX[tri.v[2]];
        const Vec3 qNow = w[0] * xa + w[1] * xb + w[2] * xc;
        Vec3 rel = (x[p] - prevX[p]) - (qNow - qPrev);
        rel -= rel.dot(n) * n;
        const double rl = rel.norm();
        if (rl <= 0.0)
            continue;
        const double take = std::min(1.0, mu * c / rl);
        const Vec3 dt = (take / denom) * rel;
        x[p] -= wp * dt;
        xa += (w[0] * wa) * dt;
        xb += (w[1] * wb) * dt;
        xc += (w[2] * wc) * dt;
    }
    return std::max(worst, projectEdges(x, prevX, invMass));
}

} // namespace telar::physics
