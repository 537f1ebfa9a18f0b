#pragma once
// Small helpers shared by the physics tests: hand-built worlds of a few particles.
#include "physics/Integrator.h"
#include "physics/World.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

/// In a test that compares one thread with two: without OpenMP there is only one, and the
/// comparison would pass without comparing anything, so the test reports a skip instead.
#if defined(TELAR_HAVE_OPENMP)
#define TELAR_SKIP_WITHOUT_THREADS() (void)0
#else
#define TELAR_SKIP_WITHOUT_THREADS() GTEST_SKIP() << "built without OpenMP: one thread only"
#endif

namespace telar::physics::test {

/// A world with `masses.size()` free particles at `positions` (no forces yet), using the
/// integrator `id`.
inline std::unique_ptr<World> particles(const std::vector<Vec3>& positions,
                                        const std::vector<double>& masses,
                                        const std::string& id = "rk4") {
    auto w = std::make_unique<World>();
    w->addParticles(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        w->state().x[i] = positions[i];
        w->state().invMass[i] = masses[i] > 0.0 ? 1.0 / masses[i] : 0.0;
    }
    w->setIntegrator(makeIntegrator(id));
    return w;
}

/// Two free masses joined by one undamped spring along x, no other force: masses m1 at
/// the origin and m2 at L + stretch, at rest. The separation oscillates as
/// L + stretch·cos(ωt), ω = √(k/μ), μ = m1 m2 / (m1 + m2).
struct TwoMassOscillator {
    double m1 = 1.0, m2 = 2.0; ///< kg
    double k = 6.0;            ///< N/m: with μ = 2/3 kg, ω = 3 rad/s
    double rest = 1.0;         ///< m
    double stretch = 0.1;      ///< initial extension, m

    double reducedMass() const { return m1 * m2 / (m1 + m2); }
    double omega() const { return std::sqrt(k / reducedMass()); }
    double exactSeparation(double t) const { return rest + stretch * std::cos(omega() * t); }

    std::unique_ptr<World> build(const std::string& id) const {
        auto w = particles({Vec3::Zero(), Vec3(rest + stretch, 0, 0)}, {m1, m2}, id);
        w->springs().add(0, 1, rest, SpringKind::Structural, SpringParams{k, 0.0});
        w->finalize();
        return w;
    }
    static double separation(const World& w) { return (w.state().x[1] - w.state().x[0]).norm(); }
};

/// Bit-for-bit comparison of two position arrays.
inline bool bitIdentical(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

} // namespace telar::physics::test
