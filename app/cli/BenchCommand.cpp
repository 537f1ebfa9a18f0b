#include "BenchCommand.h"

#include "ArgParser.h"
#include "BenchScenario.h"
#include "physics/ClothBuilder.h"
#include "physics/ClothIntersections.h"
#include "physics/Parallel.h"
#include "physics/XpbdSolver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <sys/resource.h>
#include <thread>

namespace telar::cli {

using namespace telar::physics;
using telar::bench::BenchConfig;

namespace {

struct BenchResult {
    BenchConfig config;
    double dt = 0;
    std::size_t particles = 0, springs = 0, steps = 0;
    double wallPerSimSecond = 0; ///< median over repeats
    double particleStepsPerSecond = 0;
    double peakRssMiB = 0;
    double lowestY = 0;
    double stretch = 0;                ///< hang: how far the lowest point is below 1.0 m, m
    double maxStrain = 0;              ///< largest structural strain at the end
    double peakStrain = 0;             ///< largest structural strain after any step
    double penetration = 0;            ///< deepest penetration left after any step, m
    double overshoot = 0;              ///< deepest penetration found before projection, m
    double asymmetry = 0;              ///< hang: largest left/right mirror difference, m
    double kineticEnergy = 0;          ///< J at the end
    double peakSpeed = 0;              ///< fastest particle after any step, m/s
    std::size_t intersections = 0;     ///< intersecting triangle pairs at the end
    std::size_t peakIntersections = 0; ///< most at any sampled step (every 1/60 s)
    bool healthy = true;
    std::string issue;
    int threads = 1;
    int repeats = 1;
    int substeps = 0; ///< XPBD substeps actually used (0 = not a substepping solver)
};

double peakRssMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

/// Simulated seconds between two counts of intersecting triangle pairs.
constexpr double kIntersectionSample = 1.0 / 60.0;

/// The most dt steps one bench run may take (hours at the largest grids).
constexpr double kMaxBenchSteps = 1e8;

BenchResult runOnce(const BenchConfig& cfg, double dt) {
    BenchResult r;
    r.config = cfg;
    r.dt = dt;
    auto world = bench::buildScenario(cfg);
    r.particles = world->state().size();
    if (const auto* x = dynamic_cast<const XpbdSolver*>(&world->integrator()))
        r.substeps = x->substeps();
    r.springs = world->springs().size();
    const auto steps = static_cast<std::size_t>(std::ceil(cfg.duration / dt - 1e-9));
    double penetration = 0, peakSpeed2 = 0;
    // Intersections are counted once per 1/60 s of simulated time, outside the timing.
    const auto sampleEvery =
        static_cast<std::size_t>(std::max(1.0, std::floor(kIntersectionSample / dt + 1e-9)));
    double countingWall = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t done = 0;
    for (; done < steps; ++done) {
        if (auto bad = world->step(dt)) {
            r.healthy = false;
            r.issue = bad->message();
            break;
        }
        penetration = std::max(penetration, world->collisionStats().maxPenetrationAfter);
        r.peakStrain = std::max(r.peakStrain, world->lastMaxStrain());
        for (const Vec3& v : world->state().v)
            peakSpeed2 = std::max(peakSpeed2, v.squaredNorm());
        if ((done + 1) % sampleEvery == 0 || done + 1 == steps) {
            const auto c0 = std::chrono::steady_clock::now();
            r.intersections = countIntersections(world->cloths(), world->state().x).total;
            r.peakIntersections = std::max(r.peakIntersections, r.intersections);
            countingWall +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
        }
    }
    r.peakSpeed = std::sqrt(peakSpeed2);
    const auto t1 = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(t1 - t0).count() - countingWall;
    const double simulated = static_cast<double>(done) * dt;
    r.steps = done;
    r.wallPerSimSecond = simulated > 0 ? wall / simulated : 0;
    r.particleStepsPerSecond = wall > 0 ? static_cast<double>(r.particles * done) / wall : 0;
    double lowest = 1e300;
    for (const Vec3& p : world->state().x)
        lowest = std::min(lowest, p.y());
    r.lowestY = lowest;
    r.stretch = cfg.scenario == "hang" ? std::max(0.0, -lowest - 1.0) : 0.0;
    r.maxStrain = world->maxStrain(SpringKind::Structural);
    r.penetration = std::max(penetration, world->maxPenetration());
    r.overshoot = world->collisionStats().maxPenetrationBefore;
    r.asymmetry = bench::mirrorAsymmetry(*world);
    r.kineticEnergy = world->kineticEnergy();
    return r;
}

std::string jsonEscape(const std::string& s) {
    std::string o;
    for (char ch : s) {
        if (ch == '"' || ch == '\\') {
            o += '\\';
            o += ch;
        } else if (static_cast<unsigned char>(ch) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", ch);
            o += buf;
        } else {
            o += ch;
        }
    }
    return o;
}

void print(const BenchResult& r, bool json) {
    std::ostringstream os;
    os.precision(6);
    if (json) {
        os << "{\"scenario\":\"" << r.config.scenario << "\",\"grid\":" << r.config.grid
           << ",\"integrator\":\"" << r.config.integrator << "\",\"particles\":" << r.particles
           << ",\"springs\":" << r.springs << ",\"dt\":" << r.dt << ",\"steps\":" << r.steps
           << ",\"stiffness\":" << r.config.stiffness << ",\"substeps\":" << r.substeps
           << ",\"iterations\":" << r.config.solver.iterations
           << ",\"long_range\":" << (r.config.solver.longRange ? "true" : "false")
           << ",\"multilevel\":" << (r.config.solver.multilevel ? "true" : "false")
           << ",\"stretch_limit\":" << r.config.solver.stretchLimit
           << ",\"limit_rounds\":" << r.config.solver.limitRounds
           << ",\"self_collision\":" << (r.config.selfCollision ? "true" : "false")
           << ",\"inner_contacts\":" << (r.config.solver.innerContacts ? "true" : "false")
           << ",\"strain_limit\":" << r.config.strainLimit << ",\"threads\":" << r.threads
           << ",\"repeats\":" << r.repeats << ",\"wall_per_sim_s\":" << r.wallPerSimSecond
           << ",\"particle_steps_per_s\":" << r.particleStepsPerSecond
           << ",\"peak_rss_mib\":" << r.peakRssMiB << ",\"lowest_y\":" << r.lowestY
           << ",\"stretch\":" << r.stretch << ",\"max_strain\":" << r.maxStrain
           << ",\"peak_strain\":" << r.peakStrain << ",\"penetration\":" << r.penetration
           << ",\"overshoot\":" << r.overshoot << ",\"asymmetry\":" << r.asymmetry
           << ",\"kinetic_energy\":" << r.kineticEnergy << ",\"peak_speed\":" << r.peakSpeed
           << ",\"intersections\":" << r.intersections
           << ",\"peak_intersections\":" << r.peakIntersections
           << ",\"healthy\":" << (r.healthy ? "true" : "false");
        if (!r.healthy)
            os << ",\"issue\":\"" << jsonEscape(r.issue) << "\"";
        os << "}";
    } else {
        os << r.config.scenario << " N=" << r.config.grid << " " << r.config.integrator
           << " particles=" << r.particles << " springs=" << r.springs << " dt=" << r.dt
           << " steps=" << r.steps << " k=" << r.config.stiffness;
        if (r.substeps > 0)
            os << " substeps=" << r.substeps;
        if (r.config.strainLimit > 0)
            os << " strain_limit=" << r.config.strainLimit;
        if (r.config.solver.limitRounds > 0)
            os << " stretch_limit=" << r.config.solver.stretchLimit
               << " limit_rounds=" << r.config.solver.limitRounds;
        os << " threads=" << r.threads << " wall/sim=" << r.wallPerSimSecond
           << " particle-steps/s=" << r.particleStepsPerSecond << " peakRSS=" << r.peakRssMiB
           << "MiB"
           << " lowest_y=" << r.lowestY << " stretch=" << r.stretch << " max_strain=" << r.maxStrain
           << " peak_strain=" << r.peakStrain << " penetration=" << r.penetration
           << " overshoot=" << r.overshoot << " asymmetry=" << r.asymmetry
           << " KE=" << r.kineticEnergy << " peak_speed=" << r.peakSpeed
           << " intersections=" << r.intersections << " peak_intersections=" << r.peakIntersections
           << " healthy=" << (r.healthy ? "yes" : "no");
        if (!r.healthy)
            os << " (" << r.issue << ")";
    }
    std::cout << os.str() << std::endl;
}

/// Runs cfg `repeat` times and keeps the median wall time and rate.
BenchResult runRepeated(const BenchConfig& cfg, double dt, int repeat, int threads) {
    std::vector<BenchResult> runs;
    for (int r = 0; r < repeat; ++r)
        runs.push_back(runOnce(cfg, dt));
    std::vector<double> walls, rates;
    for (const auto& r : runs) {
        walls.push_back(r.wallPerSimSecond);
        rates.push_back(r.particleStepsPerSecond);
    }
    std::sort(walls.begin(), walls.end());
    std::sort(rates.begin(), rates.end());
    BenchResult out = runs.back();
    out.wallPerSimSecond = walls[walls.size() / 2];
    out.particleStepsPerSecond = rates[rates.size() / 2];
    out.peakRssMiB = peakRssMiB();
    out.threads = threads;
    out.repeats = repeat;
    return out;
}

/// XPBD substeps per frame when --substeps is not given.
constexpr int kBenchXpbdSubsteps = 3;

int defaultThreads() {
    const unsigned hw = std::thread::hardware_concurrency();
    return static_cast<int>(std::clamp(hw, 1u, 64u));
}

/// Rows predicted to take longer than this (all repeats) are skipped in a sweep, s.
constexpr double kSweepBudgetSeconds = 60.0;

/// The sweep: for N = 64, 128, 256, every scenario, every solver at settings that keep it
/// healthy (explicit ones at their default step, implicit at 1/60 s, XPBD at 1/60 s with
/// 2..16 substeps, and 3 substeps with a 2.5 % hard limit and up to 8 rounds of it): wall
/// time per simulated second against strain, the Pareto front.
int runSweep(const BenchConfig& base, int repeat, int threads, bool json) {
    struct Variant {
        std::string integrator;
        int substeps;
        double stretchLimit = SolverSettings{}.stretchLimit;
        int limitRounds = 0;
    };
    const std::vector<Variant> variants = {{"symplectic", 0}, {"rk4", 0},   {"implicit", 0},
                                           {"xpbd", 2},       {"xpbd", 3},  {"xpbd", 4},
                                           {"xpbd", 8},       {"xpbd", 16}, {"xpbd", 3, 0.025, 8}};
    bool allHealthy = true;
    for (int grid : {64, 128, 256})
        for (const char* scenario : {"swing", "drop", "hang"})
            for (const Variant& var : variants) {
                BenchConfig cfg = base;
                cfg.grid = grid;
                cfg.scenario = scenario;
                cfg.integrator = var.integrator;
                cfg.solver.substeps = var.substeps;
                cfg.solver.stretchLimit = var.stretchLimit;
                cfg.solver.limitRounds = var.limitRounds;
                const double dt = bench::defaultTimeStep(cfg);
                // Predict from a short probe run of a few steps (with a 20 % margin).
                BenchConfig probe = cfg;
                probe.duration = std::min(cfg.duration, 12.0 * dt);
                const BenchResult pr = runOnce(probe, dt);
                const double predicted = 1.2 * pr.wallPerSimSecond * cfg.duration * repeat;
                if (predicted > kSweepBudgetSeconds) {
                    std::ostringstream os;
                    if (json)
                        os << "{\"scenario\":\"" << scenario << "\",\"grid\":" << grid
                           << ",\"integrator\":\"" << var.integrator
                           << "\",\"substeps\":" << var.substeps
                           << ",\"limit_rounds\":" << var.limitRounds << ",\"dt\":" << dt
                           << ",\"skipped\":true,\"predicted_wall_s\":" << predicted << "}";
                    else
                        os << scenario << " N=" << grid << " " << var.integrator
                           << (var.substeps ? " substeps=" + std::to_string(var.substeps) : "")
                           << " dt=" << dt << " skipped (predicted " << predicted << " s > "
                           << kSweepBudgetSeconds << " s)";
                    std::cout << os.str() << std::endl;
                    continue;
                }
                const BenchResult r = runRepeated(cfg, dt, repeat, threads);
                allHealthy = allHealthy && r.healthy;
                print(r, json);
            }
    return allHealthy ? 0 : 3;
}

} // namespace

int runBench(const std::vector<std::string>& args) {
    ArgParser p(args,
                {"scenario", "grid", "integrator", "dt", "stiffness", "repeat", "threads",
                 "duration", "substeps", "iterations", "long-range", "multilevel", "strain-limit",
                 "inner-contacts", "stretch-limit", "limit-rounds", "self-collision"},
                {"json", "sweep"});
    if (!p.positional().empty())
        throw UsageError("bench: unexpected argument '" + p.positional().front() + "'");
    BenchConfig cfg;
    cfg.scenario = p.string("scenario", "hang");
    if (!bench::isScenario(cfg.scenario))
        throw UsageError("--scenario: unknown '" + cfg.scenario +
                         "' (allowed: hang, drop, swing, fold)");
    cfg.grid = p.integer("grid", 32, 2, kMaxGridSide);
    cfg.integrator = p.string("integrator", "rk4");
    if (!makeIntegrator(cfg.integrator)) {
        std::string allowed;
        for (const char* id : integratorIds())
            allowed += (allowed.empty() ? "" : ", ") + std::string(id);
        throw UsageError("--integrator: unknown '" + cfg.integrator + "' (allowed: " + allowed +
                         ")");
    }
    cfg.stiffness = p.number("stiffness", cfg.stiffness, 0.0, 1e9, true);
    cfg.duration = p.number("duration", 2.0, 0.0, 1e6, true);
    // XPBD in the bench: kBenchXpbdSubsteps (3) per 60 Hz frame unless told otherwise, the
    // cheapest setting that keeps the swing's peak strain under 10 % at N = 128 and 256
    // (issue 13, docs/solvers.md); scenes keep the solver's own default of 8.
    cfg.solver.substeps =
        p.integer("substeps", cfg.integrator == "xpbd" ? kBenchXpbdSubsteps : 0, 0, 10000);
    cfg.solver.iterations = p.integer("iterations", 0, 0, 100000);
    const std::string longRange = p.string("long-range", "on");
    if (longRange != "on" && longRange != "off")
        throw UsageError("--long-range: expected on or off, got '" + longRange + "'");
    cfg.solver.longRange = longRange == "on";
    const std::string multilevel = p.string("multilevel", "on");
    if (multilevel != "on" && multilevel != "off")
        throw UsageError("--multilevel: expected on or off, got '" + multilevel + "'");
    cfg.solver.multilevel = multilevel == "on";
    const std::string inner = p.string("inner-contacts", "on");
    if (inner != "on" && inner != "off")
        throw UsageError("--inner-contacts: expected on or off, got '" + inner + "'");
    cfg.solver.innerContacts = inner == "on";
    cfg.solver.stretchLimit = p.number("stretch-limit", SolverSettings{}.stretchLimit, 0.0, 10.0);
    cfg.solver.limitRounds = p.integer("limit-rounds", 0, 0, 1000);
    const std::string self = p.string("self-collision", "off");
    if (self != "on" && self != "off")
        throw UsageError("--self-collision: expected on or off, got '" + self + "'");
    cfg.selfCollision = self == "on";
    cfg.strainLimit = p.number("strain-limit", 0.0, 0.0, 10.0);
    const int repeat = p.integer("repeat", 1, 1, 1000);
    // Both cores by default: every parallel loop is deterministic, so the figures other
    // than the times do not depend on it (on a machine busy with other work, --threads 1
    // avoids waiting at the solvers' barriers).
    const int threads = p.integer("threads", defaultThreads(), 1, 64);
    const bool json = p.flag("json");
    setThreadCount(threads);
    if (p.flag("sweep"))
        return runSweep(cfg, repeat, threads, json);

    const double dt = p.number("dt", bench::defaultTimeStep(cfg), 0.0, 10.0, true);
    // Bounded work, and no overflow: 2 s at dt 1e-300 is 2e300 steps, not 0.
    const double steps = std::ceil(cfg.duration / dt - 1e-9);
    if (!(steps <= kMaxBenchSteps)) {
        std::ostringstream why;
        why << "--dt " << dt << " with --duration " << cfg.duration << " would take " << steps
            << " steps; the bench takes at most " << kMaxBenchSteps
            << " (raise --dt or shorten --duration)";
        throw UsageError(why.str());
    }
    const BenchResult out = runRepeated(cfg, dt, repeat, threads);
    print(out, json);
    return out.healthy ? 0 : 3;
}

} // namespace telar::cli
