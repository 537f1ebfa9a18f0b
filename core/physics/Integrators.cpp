#include "Integrator.h"

#include "ImplicitEuler.h"
#include "XpbdSolver.h"

#include "Parallel.h"

#include <array>

namespace telar::physics {

namespace {
constexpr std::array<const char*, 6> kIds = {"euler", "symplectic", "verlet",
                                             "rk4",   "implicit",   "xpbd"};

StateView view(const std::vector<Vec3>& x, const std::vector<Vec3>& v, const ParticleState& s,
               double t) {
    return StateView{x, v, s.invMass, t};
}
} // namespace

std::span<const char* const> integratorIds() {
    return kIds;
}

bool isExplicitIntegrator(const std::string& id) {
    return id == "euler" || id == "symplectic" || id == "verlet" || id == "rk4";
}

std::unique_ptr<Integrator> makeIntegrator(const std::string& id, const SolverSettings& settings) {
    if (id == "euler")
        return std::make_unique<ExplicitEuler>();
    if (id == "symplectic")
        return std::make_unique<SemiImplicitEuler>();
    if (id == "verlet")
        return std::make_unique<VelocityVerlet>();
    if (id == "rk4")
        return std::make_unique<RungeKutta4>();
    if (id == "implicit")
        return std::make_unique<ImplicitEuler>(settings);
    if (id == "xpbd")
        return std::make_unique<XpbdSolver>(settings);
    return nullptr;
}

void ExplicitEuler::step(ParticleState& s, double t, double h, DynamicSystem& sys) {
    const std::size_t n = s.size();
    a_.resize(n);
    sys.acceleration(view(s.x, s.v, s, t), a_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i) {
        s.x[i] += h * s.v[i];
        s.v[i] += h * a_[i];
    }
}

void SemiImplicitEuler::step(ParticleState& s, double t, double h, DynamicSystem& sys) {
    const std::size_t n = s.size();
    a_.resize(n);
    sys.acceleration(view(s.x, s.v, s, t), a_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i) {
        s.v[i] += h * a_[i];
        s.x[i] += h * s.v[i];
    }
}

void VelocityVerlet::step(ParticleState& s, double t, double h, DynamicSystem& sys) {
    const std::size_t n = s.size();
    a_.resize(n);
    vh_.resize(n);
    sys.acceleration(view(s.x, s.v, s, t), a_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i) {
        vh_[i] = s.v[i] + (0.5 * h) * a_[i];
        s.x[i] += h * vh_[i];
    }
    sys.acceleration(view(s.x, vh_, s, t + h), a_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i)
        s.v[i] = vh_[i] + (0.5 * h) * a_[i];
}

void RungeKutta4::step(ParticleState& s, double t, double h, DynamicSystem& sys) {
    const std::size_t n = s.size();
    x0_ = s.x;
    v0_ = s.v;
    xs_.resize(n);
    vs_.resize(n);
    ax_.resize(n);
    av_.resize(n);
    a_.resize(n);

    // k1 = f(y0)
    sys.acceleration(view(x0_, v0_, s, t), a_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i) {
        ax_[i] = v0_[i];
        av_[i] = a_[i];
        xs_[i] = x0_[i] + (0.5 * h) * v0_[i];
        vs_[i] = v0_[i] + (0.5 * h) * a_[i];
    }
    // k2 = f(y0 + h/2 k1)
    sys.acceleration(view(xs_, vs_, s, t + 0.5 * h), a_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i) {
        ax_[i] += 2.0 * vs_[i];
        av_[i] += 2.0 * a_[i];
        const Vec3 vk = vs_[i];
        xs_[i] = x0_[i] + (0.5 * h) * vk;
        vs_[i] = v0_[i] + (0.5 * h) * a_[i];
    }
    // k3 = f(y0 + h/2 k2)
    sys.acceleration(view(xs_, vs_, s, t + 0.5 * h), a_);
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i) {
        ax_[i] += 2.0 * vs_[i];
        av_[i] += 2.0 * a_[i];
        const Vec3 vk = vs_[i];
        xs_[i] = x0_[i] + h * vk;
        vs_[i] = v0_[i] + h * a_[i];
    }
    // k4 = f(y0 + h k3)
    sys.acceleration(view(xs_, vs_, s, t + h), a_);
    const double h6 = h / 6.0;
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i) {
        s.x[i] = x0_[i] + h6 * (ax_[i] + vs_[i]);
        s.v[i] = v0_[i] + h6 * (av_[i] + a_[i]);
    }
}

} // namespace telar::physics
