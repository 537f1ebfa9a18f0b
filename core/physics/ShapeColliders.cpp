#include "ShapeColliders.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace telar::physics {

namespace {
/// Squared distance from p to the box [lo, hi] (0 inside).
double boxDistance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
    const Vec3 d = (lo - p).cwiseMax(Vec3::Zero()).cwiseMax(p - hi);
    return d.squaredNorm();
}
} // namespace

// --- ShapeCollider ------------------------------------------------------------------------

void ShapeCollider::apply(ParticleState& s, std::span<const Vec3> prevX, double /*dt*/,
                          CollisionStats& stats) {
    const std::size_t n = s.size();
    double before = stats.maxPenetrationBefore, after = stats.maxPenetrationAfter;
    std::size_t touched = 0;
    [[maybe_unused]] const bool parallel = threadCount() > 1 && n >= kParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) reduction(max : before, after) reduction(+ : touched) \
    if (parallel) num_threads(threadCount())
#endif
    for (std::size_t i = 0; i < n; ++i) {
        if (s.invMass[i] == 0.0)
            continue;
        double d = 0.0;
        Vec3 nrm;
        if (!closest(s.x[i], prevX[i], skin, &d, &nrm) || d >= skin)
            continue;
        before = std::max(before, -d);
        ++touched;
        Vec3& v = s.v[i];
        const double vn = v.dot(nrm);
        if (vn < 0.0) {
            const double removed = -vn;
            v += removed * nrm;
            if (friction > 0.0) {
                const Vec3 vt = v - v.dot(nrm) * nrm;
                const double vtl = vt.norm();
                if (vtl > 0.0)
                    v -= std::min(1.0, friction * removed / vtl) * vt;
            }
        }
        s.x[i] += (skin - d) * nrm; // on the surface: nothing left inside (after stays)
    }
    stats.maxPenetrationBefore = before;
    stats.maxPenetrationAfter = after;
    stats.contacts += touched;
}

double ShapeCollider::penetration(const Vec3& p) const {
    double d = 0.0;
    Vec3 nrm;
    if (!closest(p, p, 0.0, &d, &nrm))
        return -1.0; // farther than any reach asked: outside
    return -d;
}

void ShapeCollider::contacts(const ParticleState& s, double h, double margin,
                             std::vector<Contact>& out) const {
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.invMass[i] == 0.0)
            continue;
        const double reach = skin + margin + 2.0 * h * s.v[i].norm();
        double d = 0.0;
        Vec3 nrm;
        if (!closest(s.x[i], s.x[i], reach, &d, &nrm))
            continue;
        const double gap = d - skin;
        if (!contactInBand(gap, -s.v[i].dot(nrm), h, margin))
            continue;
        out.push_back({static_cast<Index>(i), nrm, gap, Vec3::Zero(), friction});
    }
}

void ShapeCollider::project(std::span<Vec3> x, std::span<const Vec3> prevX,
                            std::span<const double> invMass, double /*h*/) const {
    const std::size_t n = x.size();
    [[maybe_unused]] const bool parallel = threadCount() > 1 && n >= kParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) if (parallel) num_threads(threadCount())
#endif
    for (std::size_t i = 0; i < n; ++i) {
        if (invMass[i] == 0.0)
            continue;
        double d = 0.0;
        Vec3 nrm;
        if (!closest(x[i], prevX[i], skin, &d, &nrm) || d >= skin)
            continue;
        Vec3 p = x[i] + (skin - d) * nrm;
        if (friction > 0.0) {
            // Static friction holds the tangential motion of the substep while it is within
            // μ × the depth pushed out, else it is shortened by that much.
            const Vec3 rel = p - prevX[i];
            const Vec3 t = rel - rel.dot(nrm) * nrm;
            const double tl = t.norm();
            const double hold = friction * (skin - d);
            if (tl > 0.0)
                p -= (tl <= hold ? 1.0 : hold / tl) * t;
        }
        x[i] = p;
    }
}

// --- BoxCollider ----------------------------------------------------------------------------

bool BoxCollider::closest(const Vec3& p, const Vec3& /*from*/, double reach, double* distance,
                          Vec3* normal) const {
    const Vec3 q = p - center;
    const Vec3 outside = q.cwiseAbs() - half;
    if ((outside.array() <= 0.0).all()) {
        // Inside: out through the nearest face.
        int axis = 0;
        outside.maxCoeff(&axis);
        *distance = outside[axis];
        *normal = Vec3::Zero();
        (*normal)[axis] = q[axis] >= 0.0 ? 1.0 : -1.0;
        return true;
    }
    const Vec3 r = q - q.cwiseMax(-half).cwiseMin(half);
    const double d = r.norm();
    if (d > reach)
        return false;
    *distance = d;
    *normal = r / d;
    return true;
}

// --- CapsuleCollider ------------------------------------------------------------------------

bool CapsuleCollider::closest(const Vec3& p, const Vec3& from, double reach, double* distance,
                              Vec3* normal) const {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec3 r = p - (a + t * ab);
    const double rl = r.norm();
    if (rl - radius > reach)
        return false;
    *distance = rl - radius;
    if (rl > 1e-12) {
        *normal = r / rl;
    } else {
        // On the axis: out the way the particle came, else any direction across the axis.
        Vec3 back = from - (a + t * ab);
        if (len2 > 0.0)
            back -= back.dot(ab) / len2 * ab;
        Vec3 side = ab.cross(Vec3::UnitX());
        if (side.norm() < 1e-9)
            side = ab.cross(Vec3::UnitY());
        *normal = back.norm() > 1e-12 ? back.normalized()
                                      : (side.norm() > 1e-12 ? side.normalized() : Vec3::UnitY());
    }
    return true;
}

// --- MeshCollider ---------------------------------------------------------------------------

Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

MeshCollider::MeshCollider(std::vector<Vec3> vertices, std::vector<std::array<Index, 3>> triangles,
                           double t)
    : thickness(t), v_(std::move(vertices)), tris_(std::move(triangles)) {
    if (tris_.empty())
        throw std::invalid_argument("the mesh has no triangles");
    for (const Vec3& p : v_)
        if (!p.allFinite())
            throw std::invalid_argument("a vertex is not a finite point");
    for (const auto& tri : tris_)
        for (Index k : tri)
            if (k >= v_.size())
                throw std::invalid_argument("a triangle names a vertex that is not there");
    if (!(thickness >= 0.0) || !std::isfinite(thickness))
        throw std::invalid_argument("the thickness is not a length >= 0");
    order_.resize(tris_.size());
    std::iota(order_.begin(), order_.end(), 0);
    nodes_.reserve(2 * tris_.size() / 4 + 2);
    buildNode(0, static_cast<int>(tris_.size()));
}

int MeshCollider::buildNode(int first, int count) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{});
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    Vec3 clo = lo, chi = hi; // centroids' box
    for (int k = first; k < first + count; ++k) {
        const auto& tri = tris_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
        Vec3 centroid = Vec3::Zero();
        for (Index v : tri) {
            lo = lo.cwiseMin(v_[v]);
            hi = hi.cwiseMax(v_[v]);
            centroid += v_[v] / 3.0;
        }
        clo = clo.cwiseMin(centroid);
        chi = chi.cwiseMax(centroid);
    }
    nodes_[static_cast<std::size_t>(index)].lo = lo;
    nodes_[static_cast<std::size_t>(index)].hi = hi;
    if (count <= 4) {
        nodes_[static_cast<std::size_t>(index)].first = first;
        nodes_[static_cast<std::size_t>(index)].count = count;
        return index;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int mid = first + count / 2;
    auto centroidOn = [&](int t) {
        const auto& tri = tris_[static_cast<std::size_t>(t)];
        return v_[tri[0]][axis] + v_[tri[1]][axis] + v_[tri[2]][axis];
    };
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](int x, int y) { return centroidOn(x) < centroidOn(y); });
    const int left = buildNode(first, mid - first);
    const int right = buildNode(mid, first + count - mid);
    nodes_[static_cast<std::size_t>(index)].left = left;
    nodes_[static_cast<std::size_t>(index)].right = right;
    return index;
}

bool MeshCollider::closest(const Vec3& p, const Vec3& from, double reach, double* distance,
                           Vec3* normal) const {
    const double limit = reach + thickness;
    double best2 = limit * limit;
    int bestTri = -1;
    Vec3 bestQ = Vec3::Zero();
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
        if (boxDistance2(p, node.lo, node.hi) > best2)
            continue;
        if (node.left < 0) {
            for (int k = node.first; k < node.first + node.count; ++k) {
                const int t = order_[static_cast<std::size_t>(k)];
                const auto& tri = tris_[static_cast<std::size_t>(t)];
                const Vec3 q = closestOnTriangle(p, v_[tri[0]], v_[tri[1]], v_[tri[2]]);
                const double d2 = (p - q).squaredNorm();
                if (d2 <= best2) {
                    best2 = d2;
                    bestTri = t;
                    bestQ = q;
                }
            }
            continue;
        }
        if (top + 2 > 64)
            continue; // deeper than any balanced tree of 2^60 triangles
        stack[top++] = node.left;
        stack[top++] = node.right;
    }
    if (bestTri < 0)
        return false;
    const auto& tri = tris_[static_cast<std::size_t>(bestTri)];
    Vec3 face = (v_[tri[1]] - v_[tri[0]]).cross(v_[tri[2]] - v_[tri[0]]);
    face = face.norm() > 0.0 ? Vec3(face.normalized()) : Vec3::UnitY();
    // The side the particle came from: a shell pushes back out that way.
    double side = (from - bestQ).dot(face);
    if (std::abs(side) < 1e-12)
        side = (p - bestQ).dot(face);
    const Vec3 out = side >= 0.0 ? face : Vec3(-face);
    const Vec3 r = p - bestQ;
    const double rl = r.norm();
    if (rl > 1e-12 && r.dot(out) >= 0.0) {
        *normal = r / rl; // still on its side: away from the nearest point
        *distance = rl - thickness;
    } else {
        *normal = out; // passed through (or on it): back to its side
        *distance = -rl - thickness;
    }
    return true;
}

} // namespace telar::physics
