#pragma once
#include "Cloth.h"
#include "Contact.h"
#include "ParticleState.h"
#include "SolverSettings.h"

#include <memory>
#include <span>
#include <string>

namespace telar::physics {

struct JacobianBlocks;
class SpringSet;
class BendingSet;

/// What an integrator integrates: accelerations a(x, v, t) of all particles. Pinned
/// particles (inverse mass 0) always get a = 0.
class DynamicSystem {
public:
    virtual ~DynamicSystem() = default;
    virtual void acceleration(const StateView& s, std::span<Vec3> a) = 0;
    /// Forces (not accelerations) and their Jacobians, for implicit solvers.
    virtual void forces(const StateView& s, std::span<Vec3> f) = 0;
    virtual void jacobians(const StateView& s, JacobianBlocks& j) = 0;

    // --- optional structure, for solvers that treat springs and contacts themselves --
    /// The springs, for solvers that use them directly (implicit: assembled Jacobians;
    /// XPBD: as distance constraints). nullptr: forces() is all there is.
    virtual const SpringSet* springSet() const { return nullptr; }
    /// Isometric bending elements (quadratic energy, constant Jacobian), for solvers that
    /// use them directly (XPBD: as constraints; implicit: their Jacobian blocks). forces()
    /// includes them; externalForces() and externalJacobians() do not.
    virtual const BendingSet* bendingSet() const { return nullptr; }
    /// Forces and Jacobians of everything except springSet() and bendingSet() (gravity,
    /// drag, wind, ...). The defaults are right when both are nullptr.
    virtual void externalForces(const StateView& s, std::span<Vec3> f) { forces(s, f); }
    virtual void externalJacobians(const StateView& s, JacobianBlocks& j) { jacobians(s, j); }
    /// Cloth grids (rest layout), e.g. for long-range attachments.
    virtual std::span<const Cloth> clothTopology() const { return {}; }
    /// Collision constraints inside a step, for integrators whose handlesCollisions() is
    /// true: obstacles are placed as they are at fraction `alpha` in (0, 1] of the current
    /// step; prevX are the positions at the start of the substep of length h.
    virtual void collide(ParticleState& /*s*/, std::span<const Vec3> /*prevX*/, double /*h*/,
                         double /*alpha*/) {}
    /// Contacts as position constraints inside a substep (Macklin et al. 2019): moves the
    /// free particles of x that are inside an obstacle (placed at fraction alpha of the
    /// step) onto its surface, with position-level friction against prevX, the positions
    /// at the start of the substep. Velocities are not touched (a position-based solver
    /// derives them) and no collision figures are kept: collide() still follows.
    virtual void projectContacts(std::span<Vec3> /*x*/, std::span<const Vec3> /*prevX*/,
                                 std::span<const double> /*invMass*/, double /*h*/,
                                 double /*alpha*/) {}
    /// Contact between cloth surfaces (ClothContact), for integrators whose
    /// handlesClothContacts() is true: findClothContacts() once at the start of a step of
    /// length dt (false: none to handle), then projectClothContacts() inside it as often as
    /// the solver likes; prevX are the positions at the start of the (sub)step.
    virtual bool findClothContacts(const ParticleState& /*s*/, double /*dt*/) { return false; }
    /// held: per particle the direction an obstacle pushed it in this substep (zero: not
    /// held), or empty.
    virtual void projectClothContacts(std::span<Vec3> /*x*/, std::span<const Vec3> /*prevX*/,
                                      std::span<const double> /*invMass*/,
                                      std::span<const Vec3> /*held*/ = {}) {}
    /// Contacts to constrain inside an implicit solve (Baraff & Witkin 1998, §5.1): every
    /// free particle of s (the start of a step of length h) that may reach an obstacle
    /// within the step — gap < margin + 2 h · approach speed. Replaces `out`.
    virtual void contacts(const ParticleState& /*s*/, double /*h*/, double /*margin*/,
                          std::vector<Contact>& out) {
        out.clear();
    }
};

/// Advances a ParticleState by one step h. Implementations keep their scratch buffers.
class Integrator {
public:
    virtual ~Integrator() = default;
    virtual std::string id() const = 0;
    virtual void step(ParticleState& s, double t, double h, DynamicSystem& sys) = 0;
    /// true: step() applies the system's colliders itself (per substep) through
    /// DynamicSystem::collide(); the world still runs them once after the step.
    virtual bool handlesCollisions() const { return false; }
    /// true: step() projects contacts between cloth surfaces itself (find/project on the
    /// DynamicSystem); otherwise the world resolves them after the step.
    virtual bool handlesClothContacts() const { return false; }
};

/// "euler", "symplectic", "verlet", "rk4", "implicit", "xpbd"; nullptr for an unknown id.
/// `settings` tunes the solvers that have knobs (substeps, iterations, long range).
std::unique_ptr<Integrator> makeIntegrator(const std::string& id,
                                           const SolverSettings& settings = {});
/// The ids makeIntegrator() knows, for messages.
std::span<const char* const> integratorIds();
/// Whether integrator `id` takes forces as they are, with no Jacobians or constraints
/// ("euler", "symplectic", "verlet", "rk4"): the only ones an internal-force model without
/// them (a ForceField) can drive, and the ones whose step the stiffest mode bounds.
bool isExplicitIntegrator(const std::string& id);

/// Explicit (forward) Euler: x += h v, v += h a(x, v). First order; unstable for stiff springs.
class ExplicitEuler final : public Integrator {
public:
    std::string id() const override { return "euler"; }
    void step(ParticleState& s, double t, double h, DynamicSystem& sys) override;

private:
    std::vector<Vec3> a_;
};

/// Semi-implicit (symplectic) Euler: v += h a(x, v), x += h v. First order, symplectic.
class SemiImplicitEuler final : public Integrator {
public:
    std::string id() const override { return "symplectic"; }
    void step(ParticleState& s, double t, double h, DynamicSystem& sys) override;

private:
    std::vector<Vec3> a_;
};

/// Velocity Verlet (kick-drift-kick): second order for position-only forces; with
/// velocity-dependent forces the second kick uses the half-step velocity.
class VelocityVerlet final : public Integrator {
public:
    std::string id() const override { return "verlet"; }
    void step(ParticleState& s, double t, double h, DynamicSystem& sys) override;

private:
    std::vector<Vec3> a_, vh_;
};

/// Classic fourth-order Runge-Kutta on y = (x, v):
/// y' = y + h/6 (k1 + 2 k2 + 2 k3 + k4) — the seed's §3.7.1.3 formula has "y_{i-1}" and
/// "- 2k3", both typos.
class RungeKutta4 final : public Integrator {
public:
    std::string id() const override { return "rk4"; }
    void step(ParticleState& s, double t, double h, DynamicSystem& sys) override;

private:
    std::vector<Vec3> x0_, v0_, xs_, vs_, ax_, av_, a_;
};

} // namespace telar::physics
