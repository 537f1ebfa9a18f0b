#pragma once
#include "Force.h"
#include "Integrator.h"

#include <vector>

namespace telar::physics {

/// Backward Euler after Baraff & Witkin 1998, "Large Steps in Cloth Simulation", §3 and
/// §5: one linearised Newton step per time step,
///   (M - h ∂f/∂v - h² ∂f/∂x) Δv = h (f₀ + h ∂f/∂x v₀),   v₁ = v₀ + Δv,  x₁ = x₀ + h v₁,
/// solved by their modified preconditioned conjugate gradient (§5.3) with a 3×3
/// block-Jacobi preconditioner. Pinned particles are constrained with the filter S of
/// §5.1 (S = 0, Δv = 0: they keep their prescribed velocity); colliders run after the step.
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

    /// CG iterations of the last step (for diagnostics).
    int lastIterations() const { return lastIterations_; }

private:
    void rebuild(std::size_t n, const SpringSet& springs);
    void assemble(const ParticleState& s, double h, const SpringSet& springs);
    void assembleDiagonal(const double* invMass);
    void multiply(const std::vector<Vec3>& in, std::vector<Vec3>& out) const;
    double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) const;

    int maxIterations_;
    double tolerance_;
    int lastIterations_ = 0;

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
    JacobianBlocks ext_;
    std::vector<Vec3> f_, b_, dv_, r_, c_, q_, z_;
    mutable std::vector<double> partial_;
};

} // namespace telar::physics
