#include "RunSummary.h"

#include "physics/Normals.h"

#include <algorithm>
#include <limits>

namespace telar {

FrameSnapshot takeSnapshot(const physics::World& w, const RunCounters& c,
                           const std::optional<physics::HealthIssue>& issue,
                           std::vector<physics::Vec3>& normals) {
    FrameSnapshot s;
    s.time = w.time();
    s.step = c.steps;
    const auto& x = w.state().x;
    for (const physics::Cloth& cloth : w.cloths()) {
        FrameSnapshot::ClothFrame f;
        const std::size_t n = cloth.count();
        f.positions.resize(3 * n);
        f.normals.resize(3 * n);
        normals.assign(n, physics::Vec3::Zero());
        if (cloth.first + n <= x.size()) {
            physics::computeNormals(cloth, x, normals);
            for (std::size_t k = 0; k < n; ++k) {
                const physics::Vec3& p = x[cloth.first + k];
                const physics::Vec3& nn = normals[k];
                for (int a = 0; a < 3; ++a) {
                    f.positions[3 * k + a] = static_cast<float>(p[a]);
                    f.normals[3 * k + a] = static_cast<float>(nn[a]);
                }
                if (w.state().invMass[cloth.first + k] == 0.0)
                    f.pinned.push_back(static_cast<std::uint32_t>(k));
            }
        }
        s.cloths.push_back(std::move(f));
    }
    for (const physics::Body& b : w.bodies())
        s.bodies.push_back(FrameSnapshot::BodyFrame{b.x, b.radius});
    s.kineticEnergy = w.kineticEnergy();
    s.maxStrain = w.maxStrain();
    s.stepsPerSecond = c.stepsPerSecond;
    s.healthy = !issue.has_value();
    if (issue)
        s.issue = QString::fromStdString(issue->message());
    return s;
}

RunSummary summarize(const physics::World& w, const RunCounters& c,
                     const std::optional<physics::HealthIssue>& issue, double warnStrain) {
    RunSummary r;
    const auto& x = w.state().x;
    r.particles = x.size();
    r.steps = c.steps;
    r.simulated = w.time();
    r.wall = c.wall;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const physics::Vec3& p : x) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
    }
    r.lowestY = x.empty() ? 0.0 : lo;
    r.highestY = x.empty() ? 0.0 : hi;
    r.maxStrain = std::max(c.maxStrain, w.maxStrain());
    r.peakStrain = std::max(c.peakStrain, r.maxStrain);
    r.warnStrain = warnStrain;
    r.strainWarning = r.maxStrain > r.warnStrain;
    r.kineticEnergy = w.kineticEnergy();
    r.maxPenetration = std::max(w.collisionStats().maxPenetrationAfter, w.maxPenetration());
    r.healthy = !issue.has_value();
    if (issue)
        r.issue = QString::fromStdString(issue->message());
    for (const physics::Cloth& cloth : w.cloths()) {
        RunSummary::ClothSummary cs;
        cs.name = QString::fromStdString(cloth.name);
        cs.centroid = physics::Vec3::Zero();
        cs.boxMin = physics::Vec3::Constant(std::numeric_limits<double>::infinity());
        cs.boxMax = -cs.boxMin;
        const std::size_t n = cloth.count();
        for (std::size_t k = 0; k < n && cloth.first + k < x.size(); ++k) {
            const physics::Vec3& p = x[cloth.first + k];
            cs.centroid += p;
            cs.boxMin = cs.boxMin.cwiseMin(p);
            cs.boxMax = cs.boxMax.cwiseMax(p);
        }
        if (n > 0)
            cs.centroid /= static_cast<double>(n);
        else
            cs.boxMin = cs.boxMax = physics::Vec3::Zero();
        r.cloths.push_back(cs);
    }
    for (const physics::Body& b : w.bodies())
        r.bodies.push_back(b.x);
    return r;
}

} // namespace telar
