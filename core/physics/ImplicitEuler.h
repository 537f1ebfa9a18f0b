#pragma once
#include "Force.h"
#include "Integrator.h"

#include <vector>

namespace telar::physics {

/// Backward Euler after Baraff & Witkin 1998, "Large Steps in Cloth Simulation", §3 and
/// §5: one linearised Newton step per time step,
///   (M - h ∂f/∂v - h² ∂f/∂x) Δv = h (f₀ + h ∂f/∂x v₀),   v₁ = v₀ + Δv,  x₁ = x₀ + h v₁,
/// solved by their modified preconditioned conjugate gradient (§5.3) with a 3×3
/// block-Jacobi preconditioner. Constraints use the filter S of §5.1: pinned particles
/// have S = 0, Δv = 0 (they keep their prescribed velocity); a particle in contact with an
/// obstacle (DynamicSystem::contacts()) has S = I − n nᵀ and a prescribed normal Δv (the
/// z of §5.1) that puts it on the surface at the end of the step. The contact set is
/// chosen as in §5.2: a free particle that would end inside is constrained, a constrained
/// one whose constraint impulse pulls it towards the obstacle is released, and the system
/// is solved again (warm started) until nothing changes, at most kContactPasses times.
/// Coulomb friction then acts on the tangential velocity with the constraint's normal
/// impulse; colliders still run after the step (they find the contacts already resolved).
/// Step-size control: a step with contacts that raises the largest structural strain by more than 5
/// % (an impact: one linearised step cannot follow the cloth folding round an obstacle) is redone
/// as two half steps, at most 3 times deep (8 substeps).
///
/// The matrix is a compact block-CSR built once per topology from the spring adjacency:
/// a diagonal block per particle and one symmetric block per spring, shared by its two
/// off-diagonal positions (∂f_a/∂x_b = ∂f_b/∂x_a); each row lists (neighbour, spring).
/// Jacobian blocks of other forces are added to the diagonal, or kept in a short extra
/// list when they couple two particles. Every reduction sums fixed-size chunks in a fixed
/// order, so the result does not depend on the thread count.
class ImplicitEuler final : public Integrator {
public:
    explicit ImplicitEuler(const SolverSettings& s = {});
    std::string id() const override { return "implicit"; }
    void step(ParticleState& s, double t, double h, DynamicSystem& sys) override;

    /// CG iterations of the last step, summed over its contact passes (for diagnostics).
    int lastIterations() const { return lastIterations_; }
    /// Particles constrained by contacts at the end of the last step, and its solve passes.
    std::size_t lastContacts() const { return lastContacts_; }
    int lastPasses() const { return lastPasses_; }
    /// Substeps the last step was cut into by step-size control (1 = none).
    int lastSubsteps() const { return lastSubsteps_; }

private:
    void substep(ParticleState& s, double t, double h, DynamicSystem& sys, const SpringSet& springs,
                 int depth);
    void stepOnce(ParticleState& s, double t, double h, DynamicSystem& sys);
    void rebuild(std::size_t n, const SpringSet& springs);
    void assemble(const ParticleState& s, double h, const SpringSet& springs);
    void assembleDiagonal(const double* invMass);
    void multiply(const std::vector<Vec3>& in, std::vector<Vec3>& out) const;
    double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) const;
    /// Row p of A x without the filter.
    Vec3 row(std::size_t p, const std::vector<Vec3>& x) const;
    /// S a on the contact rows (multiply() already zeroes pinned rows).
    void filterContacts(std::vector<Vec3>& a) const;
    /// Modified PCG from the current dv_ (which must already satisfy the constraints).
    int solve(double floor2);
    /// Picks the contacts of this step and their first active set.
    void gatherContacts(const ParticleState& s, double h, DynamicSystem& sys);

    int maxIterations_;
    double tolerance_;
    int lastIterations_ = 0;
    std::size_t lastContacts_ = 0;
    int lastPasses_ = 0;
    int lastSubsteps_ = 0;
    int startDepth_ = 0; ///< halvings this step starts with (the last step's deepest − 1)
    int deepest_ = 0;    ///< deepest halving accepted in this step
    std::vector<std::vector<Vec3>> savedX_, savedV_; ///< per halving depth

    // Topology: row p's off-diagonal entries are rowStart_[p] .. rowStart_[p+1] of
    // col_ (neighbour) and spr_ (spring whose block sits there).
    std::size_t n_ = 0, m_ = 0;
    std::vector<Index> rowStart_, col_, spr_;
    std::vector<Index> endA_, endB_;
    // Values, refreshed every step.
    std::vector<Mat3> diag_;    ///< A_pp
    std::vector<Mat3> off_;     ///< per spring: A_ab = A_ba = -(h ∂f/∂v + h² ∂f/∂x) block
    std::vector<Mat3> precon_;  ///< inverse diagonal blocks (0 for pinned)
    std::vector<Vec3> kv_;      ///< per spring: ∂f_a/∂x_b (v_b - v_a)
    std::vector<Block3> extra_; ///< off-diagonal blocks of other forces (A entries)
    std::vector<std::uint8_t> free_; ///< 1 = free, 0 = pinned (S = 0)
    // Contacts: candidates of this step (ascending particle order), one per particle.
    std::vector<Contact> found_;
    std::vector<int> contactOf_;        ///< per particle: index into found_, or -1
    std::vector<Index> cand_;           ///< candidate particles, ascending
    std::vector<std::uint8_t> active_;  ///< per particle: constrained now (S = I − n nᵀ)
    std::vector<std::uint8_t> touched_; ///< per particle: constrained at the end of last step
    std::vector<Index> activeList_;     ///< active particles, ascending
    JacobianBlocks ext_;
    std::vector<Vec3> f_, b_, dv_, r_, c_, q_, z_;
    mutable std::vector<double> partial_;
};

} // namespace telar::physics
