#include "ClothIntersections.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

namespace {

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

bool trianglesIntersect(const Vec3* A, const Vec3* B) {
    for (int e = 0; e < 3; ++e) {
        if (segmentHitsTriangle(A[e], A[(e + 1) % 3], B[0], B[1], B[2]))
            return true;
        if (segmentHitsTriangle(B[e], B[(e + 1) % 3], A[0], A[1], A[2]))
            return true;
    }
    return false;
}

bool sharesVertex(const ContactTriangle& s, const ContactTriangle& t) {
    for (Index a : s.v)
        for (Index b : t.v)
            if (a == b)
                return true;
    return false;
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
    /// Calls f(bucket) for every cell of [lo, hi]; for a box of more cells than there are
    /// buckets, for every bucket once instead (rare, and the same candidates).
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

/// Fills start/items with the boxes [lo[t], hi[t]] bucketed by h (counting sort).
void fillBuckets(const BoxHash& h, std::span<const Vec3> lo, std::span<const Vec3> hi,
                 std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& items) {
    start.assign(h.buckets + 1, 0);
    for (std::size_t t = 0; t < lo.size(); ++t)
        h.forCells(lo[t], hi[t], [&](std::size_t b) { ++start[b + 1]; });
    for (std::size_t b = 0; b < h.buckets; ++b)
        start[b + 1] += start[b];
    items.resize(start.back());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < lo.size(); ++t)
        h.forCells(lo[t], hi[t],
                   [&](std::size_t b) { items[fill[b]++] = static_cast<std::uint32_t>(t); });
}

/// A hash whose cells are about the size of a typical box.
BoxHash makeHash(std::span<const Vec3> lo, std::span<const Vec3> hi) {
    BoxHash h;
    if (lo.empty())
        return h;
    std::vector<double> sizes(lo.size());
    Vec3 origin = lo[0];
    for (std::size_t t = 0; t < lo.size(); ++t) {
        sizes[t] = (hi[t] - lo[t]).maxCoeff();
        origin = origin.cwiseMin(lo[t]);
    }
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    h.cell = std::max(sizes[sizes.size() / 2], 1e-6);
    h.origin = origin;
    h.buckets = std::max<std::size_t>(64, 2 * lo.size());
    return h;
}

bool overlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
    return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

} // namespace

std::vector<ContactTriangle> clothTriangles(std::span<const Cloth> cloths) {
    std::vector<ContactTriangle> out;
    for (std::size_t c = 0; c < cloths.size(); ++c)
        for (const auto& t : cloths[c].triangles)
            out.push_back({{cloths[c].first + t[0], cloths[c].first + t[1], cloths[c].first + t[2]},
                           static_cast<int>(c)});
    return out;
}

IntersectionCount countIntersections(std::span<const Cloth> cloths, std::span<const Vec3> x) {
    IntersectionCount out;
    const std::size_t n = cloths.size();
    out.perPair.assign(n * n, 0);
    const std::vector<ContactTriangle> tris = clothTriangles(cloths);
    if (tris.empty())
        return out;
    std::vector<Vec3> lo(tris.size()), hi(tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t) {
        const Vec3 &a = x[tris[t].v[0]], &b = x[tris[t].v[1]], &c = x[tris[t].v[2]];
        lo[t] = a.cwiseMin(b).cwiseMin(c);
        hi[t] = a.cwiseMax(b).cwiseMax(c);
    }
    const BoxHash h = makeHash(lo, hi);
    std::vector<std::uint32_t> start, items;
    fillBuckets(h, lo, hi, start, items);
    std::vector<std::uint32_t> seen(tris.size(), 0);
    for (std::size_t t = 0; t < tris.size(); ++t) {
        const auto stamp = static_cast<std::uint32_t>(t + 1);
        h.forCells(lo[t], hi[t], [&](std::size_t b) {
            for (std::uint32_t q = start[b]; q < start[b + 1]; ++q) {
                const std::uint32_t s = items[q];
                if (s <= t || seen[s] == stamp)
                    continue;
                seen[s] = stamp;
                if (!overlap(lo[t], hi[t], lo[s], hi[s]) || sharesVertex(tris[t], tris[s]))
                    continue;
                const Vec3 A[3] = {x[tris[t].v[0]], x[tris[t].v[1]], x[tris[t].v[2]]};
                const Vec3 B[3] = {x[tris[s].v[0]], x[tris[s].v[1]], x[tris[s].v[2]]};
                if (!trianglesIntersect(A, B))
                    continue;
                ++out.total;
                const int ca = std::min(tris[t].cloth, tris[s].cloth);
                const int cb = std::max(tris[t].cloth, tris[s].cloth);
                ++out.perPair[static_cast<std::size_t>(ca) * n + static_cast<std::size_t>(cb)];
            }
        });
    }
    return out;
}

} // namespace telar::physics
