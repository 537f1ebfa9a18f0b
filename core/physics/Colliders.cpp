#include "Collider.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

namespace {
/// A particle must have been at or above the floor (within this tolerance) at the start of
/// the step to be caught: one that dropped past an edge is never lifted.
constexpr double kCatchTolerance = 1e-3;

} // namespace

// --- SphereCollider ---------------------------------------------------------------------

void SphereCollider::apply(ParticleState& s, std::span<const Vec3> prevX, double /*dt*/,
                           CollisionStats& stats) {
    const double target = radius + skin;
    const double target2 = target * target;
    const std::size_t n = s.size();
    // Each particle is handled on its own: the loop runs in parallel, and max and + are
    // exact in any order, so the figures do not depend on the thread count either.
    double before = stats.maxPenetrationBefore, after = stats.maxPenetrationAfter;
    std::size_t contacts = 0;
    [[maybe_unused]] const bool parallel = threadCount() > 1 && n >= kParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) reduction(max : before, after) reduction(+ : contacts) \
    if (parallel) num_threads(threadCount())
#endif
    for (std::size_t i = 0; i < n; ++i) {
        if (s.invMass[i] == 0.0)
            continue;
        Vec3 d = s.x[i] - center; // step 1
        const double dist2 = d.squaredNorm();
        if (dist2 >= target2)
            continue;
        const double dist = std::sqrt(dist2);
        before = std::max(before, radius - dist);
        ++contacts;
        Vec3 nrm;
        if (dist > 1e-12) {
            nrm = d / dist;
        } else {
            // At the very centre: push out the way the particle came from, else up.
            const Vec3 back = prevX[i] - center;
            nrm = back.norm() > 1e-12 ? Vec3(back.normalized()) : Vec3::UnitY();
        }
        // Steps 2–4 and 7–8: keep the normal velocity at least the sphere's.
        Vec3& v = s.v[i];
        const double vn = v.dot(nrm);
        const double vsn = velocity.dot(nrm);
        if (vn < vsn) {
            const double removed = vsn - vn;
            v += removed * nrm;
            if (friction > 0.0) {
                // Coulomb friction on the velocity relative to the sphere's surface.
                const Vec3 rel = v - velocity;
                const Vec3 vt = rel - rel.dot(nrm) * nrm;
                const double vtl = vt.norm();
                if (vtl > 0.0)
                    v -= std::min(1.0, friction * removed / vtl) * vt;
            }
        }
        // Steps 5–6: onto the surface along the ray from the centre.
        s.x[i] = center + target * nrm;
        after = std::max(after, radius - (s.x[i] - center).norm());
    }
    stats.maxPenetrationBefore = before;
    stats.maxPenetrationAfter = after;
    stats.contacts += contacts;
}

double SphereCollider::penetration(const Vec3& p) const {
    return radius - (p - center).norm();
}

void SphereCollider::contacts(const ParticleState& s, double h, double margin,
                              std::vector<Contact>& out) const {
    const double target = radius + skin;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (s.invMass[i] == 0.0)
            continue;
        const Vec3 d = s.x[i] - center;
        const double dist = d.norm();
        if (dist <= 1e-12)
            continue; // no normal: apply() handles it after the step
        const Vec3 nrm = d / dist;
        const double gap = dist - target;
        if (!contactInBand(gap, -(s.v[i] - velocity).dot(nrm), h, margin))
            continue;
        out.push_back({static_cast<Index>(i), nrm, gap, velocity, friction});
    }
}

void SphereCollider::project(std::span<Vec3> x, std::span<const Vec3> prevX,
                             std::span<const double> invMass, double h) const {
    const double target = radius + skin;
    const double target2 = target * target;
    const std::size_t n = x.size();
    const Vec3 surfaceMotion = h * velocity;
    [[maybe_unused]] const bool parallel = threadCount() > 1 && n >= kParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) if (parallel) num_threads(threadCount())
#endif
    for (std::size_t i = 0; i < n; ++i) {
        if (invMass[i] == 0.0)
            continue;
        const Vec3 d = x[i] - center;
        const double dist2 = d.squaredNorm();
        if (dist2 >= target2 || dist2 <= 1e-24)
            continue; // outside; or at the very centre, which apply() resolves
        const double dist = std::sqrt(dist2);
        const Vec3 nrm = d / dist;
        Vec3 p = center + target * nrm;
        if (friction > 0.0) {
            // Tangential motion relative to the surface over the substep; static friction
            // holds it while it is within μ × the depth pushed out, else it is shortened.
            const Vec3 rel = (p - prevX[i]) - surfaceMotion;
            const Vec3 t = rel - rel.dot(nrm) * nrm;
            const double tl = t.norm();
            const double hold = friction * (target - dist);
            if (tl > 0.0)
                p -= (tl <= hold ? 1.0 : hold / tl) * t;
        }
        x[i] = p;
    }
}

// --- FloorCollider ----------------------------------------------------------------------

void FloorCollider::contact(Vec3& x, Vec3& v, const Vec3& start, double mu, double dt,
                            double positionShare) {
    if (v.y() >= 0.0)
        return;
    const double removed = -v.y(); // normal impulse per unit mass
    v.y() = 0.0;
    const double vt = std::hypot(v.x(), v.z());
    if (vt <= 0.0)
        return;
    const double scale = std::max(0.0, 1.0 - mu * removed / vt);
    // The integrator moved x with the frictionless velocity, but friction acted during the
    // whole step: correct the position too, or a point held by static friction creeps by
    // about ½ a dt² every step. Held: it did not slide, back to its start. Sliding: friction
    // is a constant deceleration over the step; take its share of Δv·dt off the motion.
    if (scale == 0.0) {
        x.x() = start.x();
        x.z() = start.z();
    } else {
        const double back = positionShare * dt * (1.0 - scale);
        x.x() -= back * v.x();
        x.z() -= back * v.z();
    }
    v.x() *= scale;
    v.z() *= scale;
}

void FloorCollider::apply(ParticleState& s, std::span<const Vec3> prevX, double dt,
                          CollisionStats& stats) {
    const double top = y + skin;
    const std::size_t n = s.size();
    double before = stats.maxPenetrationBefore, after = stats.maxPenetrationAfter;
    std::size_t contacts = 0;
    [[maybe_unused]] const bool parallel = threadCount() > 1 && n >= kParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) reduction(max : before, after) reduction(+ : contacts) \
    if (parallel) num_threads(threadCount())
#endif
    for (std::size_t i = 0; i < n; ++i) {
        if (s.invMass[i] == 0.0)
            continue;
        Vec3& x = s.x[i];
        if (x.y() - top > 1e-9 || !contains(x) || prevX[i].y() < y - kCatchTolerance)
            continue;
        ++contacts;
        if (x.y() < top) {
            before = std::max(before, y - x.y());
            x.y() = top;
        }
        // RK4 and Verlet moved x with a velocity that friction then changes: half its Δv.
        contact(x, s.v[i], prevX[i], friction, dt, 0.5);
        after = std::max(after, y - x.y());
    }
    stats.maxPenetrationBefore = before;
    stats.maxPenetrationAfter = after;
    stats.contacts += contacts;
}

void FloorCollider::project(std::span<Vec3> x, std::span<const Vec3> prevX,
                            std::span<const double> invMass, double /*h*/) const {
    // As apply(), at the position level: a free particle that started the substep on or
    // above the floor and is below its top goes onto it; static friction holds its
    // tangential motion over the substep while that is within μ × the depth pushed out.
    const double top = y + skin;
    const std::size_t n = x.size();
    [[maybe_unused]] const bool parallel = threadCount() > 1 && n >= kParallelThreshold;
#if defined(TELAR_HAVE_OPENMP)
#pragma omp parallel for schedule(static) if (parallel) num_threads(threadCount())
#endif
    for (std::size_t i = 0; i < n; ++i) {
        if (invMass[i] == 0.0 || x[i].y() >= top || !contains(x[i]) ||
            prevX[i].y() < y - kCatchTolerance)
            continue;
        const double depth = top - x[i].y();
        x[i].y() = top;
        if (friction <= 0.0)
            continue;
        const double dx = x[i].x() - prevX[i].x(), dz = x[i].z() - prevX[i].z();
        const double tl = std::hypot(dx, dz);
        const double hold = friction * depth;
        if (tl <= 0.0)
            continue;
        const double back = tl <= hold ? 1.0 : hold / tl;
        x[i].x() -= back * dx;
        x[i].z() -= back * dz;
    }
}

void FloorCollider::contacts(const ParticleState& s, double h, double margin,
                             std::vector<Contact>& out) const {
    const double top = y + skin;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (s.invMass[i] == 0.0)
            continue;
        const Vec3& x = s.x[i];
        if (!contains(x) || x.y() < y - kCatchTolerance)
            continue;
        const double gap = x.y() - top;
        if (!contactInBand(gap, -s.v[i].y(), h, margin))
            continue;
        out.push_back({static_cast<Index>(i), Vec3::UnitY(), gap, Vec3::Zero(), friction});
    }
}

double FloorCollider::penetration(const Vec3& p) const {
    // Only a thin band under the surface counts: a particle that fell past an edge and is
    // far below the floor's plane is not "inside" it.
    constexpr double kBand = 0.25;
    if (!contains(p) || p.y() >= y || p.y() < y - kBand)
        return 0.0;
    return y - p.y();
}

void FloorCollider::collideBody(Vec3& x, Vec3& v, const Vec3& prev, double radius,
                                double dt) const {
    if (!contains(x))
        return;
    const double top = y + radius;
    if (x.y() < top && prev.y() >= top - 1e-3) {
        x.y() = top;
        // Semi-implicit Euler moved x with the whole pre-friction velocity.
        contact(x, v, prev, friction, dt, 1.0);
    }
}

} // namespace telar::physics
