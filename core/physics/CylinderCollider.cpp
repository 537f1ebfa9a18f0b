#include "CylinderCollider.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

bool CylinderCollider::project(const Vec3& p, double* s, Vec3* radial) const {
    const Vec3 axis = b_ - a_;
    const double len2 = axis.squaredNorm();
    if (len2 <= 0.0)
        return false;
    const Vec3 d = p - a_;
    const double t = d.dot(axis) / len2;
    if (t < 0.0 || t > 1.0)
        return false;
    *s = t;
    *radial = d - t * axis;
    return true;
}

void CylinderCollider::apply(ParticleState& st, std::span<const Vec3> prevX, double /*dt*/,
                             CollisionStats& stats) {
    const double target = radius + skin;
    const Vec3 axis = (b_ - a_).normalized();
    for (std::size_t i = 0; i < st.size(); ++i) {
        if (st.invMass[i] == 0.0)
            continue;
        double t;
        Vec3 radial;
        if (!project(st.x[i], &t, &radial))
            continue;
        const double dist = radial.norm();
        if (dist >= target)
            continue;
        stats.maxPenetrationBefore = std::max(stats.maxPenetrationBefore, radius - dist);
        ++stats.contacts;
        Vec3 nrm;
        if (dist > 1e-12) {
            nrm = radial / dist;
        } else {
            // On the axis: push out the way the particle came from, else along any normal.
            Vec3 back = prevX[i] - a_;
            back -= back.dot(axis) * axis;
            nrm = back.norm() > 1e-12 ? Vec3(back.normalized()) : axis.unitOrthogonal();
        }
        Vec3& v = st.v[i];
        const double vn = v.dot(nrm);
        if (vn < 0.0) {
            v -= vn * nrm;
            const Vec3 vt = v - v.dot(nrm) * nrm;
            const double vtl = vt.norm();
            if (friction > 0.0 && vtl > 0.0)
                v -= std::min(1.0, friction * -vn / vtl) * vt;
        }
        st.x[i] += (target - dist) * nrm;
    }
}

void CylinderCollider::contacts(const ParticleState& st, double h, double margin,
                                std::vector<Contact>& out) const {
    const double target = radius + skin;
    for (std::size_t i = 0; i < st.size(); ++i) {
        if (st.invMass[i] == 0.0)
            continue;
        double t;
        Vec3 radial;
        if (!project(st.x[i], &t, &radial))
            continue;
        const double dist = radial.norm();
        if (dist <= 1e-12)
            continue; // on the axis: apply() handles it after the step
        const Vec3 nrm = radial / dist;
        const double gap = dist - target;
        if (gap >= margin + 2.0 * h * std::max(0.0, -st.v[i].dot(nrm)))
            continue;
        out.push_back({static_cast<Index>(i), nrm, gap, Vec3::Zero(), friction});
    }
}

double CylinderCollider::penetration(const Vec3& p) const {
    double t;
    Vec3 radial;
    if (!project(p, &t, &radial))
        return 0.0;
    return radius - radial.norm();
}

} // namespace telar::physics
