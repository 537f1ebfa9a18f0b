// Golden hashes (the model: Box2D's test_determinism.c): the exact state of a fixed scene
// after a fixed number of steps, per integrator, is hashed and the hash is checked in. Any
// change of results fails here, so it is a deliberate, reviewed update: change the hash in
// the commit that says why the results changed (the failure prints the new one).
//
// The state is bit-identical across thread counts (Determinism.* tests) and optimisation
// levels (IEEE double arithmetic, no fast-math, no FMA contraction on the x86-64 baseline),
// so the same hashes hold in the RelWithDebInfo and the sanitizer builds.
#include "BenchScenario.h"
#include "TestSupport.h"
#include "physics/Integrator.h"
#include "physics/Parallel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using telar::bench::BenchConfig;

/// FNV-1a, 64 bit, over raw bytes.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 14695981039346656037ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

struct GoldenCase {
    const char* scenario;
    const char* integrator;
    int steps;
    std::uint64_t hash;
};

std::string hex(std::uint64_t h) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(h));
    return buf;
}

/// Positions and velocities of every particle after `steps` steps of the scenario on a
/// 16 x 16 cloth, at the bench's default time step for the integrator.
std::uint64_t stateHash(const GoldenCase& g) {
    BenchConfig c;
    c.scenario = g.scenario;
    c.grid = 16;
    c.integrator = g.integrator;
    if (c.integrator == "xpbd")
        c.solver.substeps = 4;
    auto w = telar::bench::buildScenario(c);
    const double dt = telar::bench::defaultTimeStep(c);
    for (int i = 0; i < g.steps; ++i)
        if (w->step(dt))
            return 0; // unhealthy: no hash can match
    const auto& s = w->state();
    std::uint64_t h = fnv1a(s.x.data(), s.x.size() * sizeof(s.x[0]));
    return fnv1a(s.v.data(), s.v.size() * sizeof(s.v[0]), h);
}

// hang: two pinned corners, gravity, springs. drop: a fall onto a sphere, contacts and
// friction. Steps: enough for every force and the first contacts to act.
const GoldenCase kCases[] = {
    {"hang", "euler", 400, 0x28afb253cfa8a9d2},
    {"hang", "symplectic", 400, 0x6db6349c0e4d20dc},
    {"hang", "verlet", 400, 0x54be227af142e7b1},
    {"hang", "rk4", 400, 0xe22f8120172a398b},
    {"hang", "implicit", 60, 0xecbd2178445ef90a},
    {"hang", "xpbd", 60, 0x132eb91b1901652d},
    {"drop", "symplectic", 4000, 0x9829fd056bc085f4},
    {"drop", "rk4", 4000, 0x3e4ad28da0ad13f5},
    {"drop", "implicit", 40, 0xdcfe155e6032f1f1},
    {"drop", "xpbd", 40, 0x3ba9136f2c75a05d},
};

} // namespace

TEST(GoldenHash, EveryIntegratorGivesTheCheckedInState) {
    telar::physics::setThreadCount(2); // threads do not change results; use them
    for (const GoldenCase& g : kCases) {
        const std::uint64_t h = stateHash(g);
        EXPECT_EQ(hex(h), hex(g.hash))
            << g.scenario << " / " << g.integrator << " after " << g.steps
            << " steps: the results changed. If on purpose, check in the new hash.";
    }
    telar::physics::setThreadCount(1);
}

TEST(GoldenHash, TheHashSeesAOneUlpChange) {
    // The guard itself: one bit of one coordinate changes the hash.
    std::vector<double> a(300, 0.25), b = a;
    b[123] = std::nextafter(b[123], 1.0);
    EXPECT_NE(fnv1a(a.data(), a.size() * sizeof(double)),
              fnv1a(b.data(), b.size() * sizeof(double)));
}
