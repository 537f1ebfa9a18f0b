#pragma once
#include "ParticleState.h"
#include "Types.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace telar::physics {

struct Cloth;
struct Fabric;
struct JacobianBlocks;

/// Bending of cloth grids with a flat rest shape by quadratic energies of linear stencils
/// (in the spirit of Volino & Magnenat-Thalmann 2006, "Simple linear bending stiffness in
/// particle systems"; derivation here). Each element is a vector c = Σ_i K_i x_i over up
/// to four particles with constant weights, and the energy E_e = ½ k_e |c|²:
///  - along u, for every three neighbours in a row: c = x(i−1) − 2 x(i) + x(i+1), which is
///    hu² κ n on a sheet curved along u; k_e = B_warp w / hu³ gives ½ B_warp κ² per unit area,
///    w the width the row stands for (hv, half of it on the two edge rows);
///  - along v, for three neighbours in a column: likewise with B_weft, hv and hu;
///  - twist, for every cell: c = x(i,j) − x(i+1,j) − x(i,j+1) + x(i+1,j+1) = hu hv κ_uv n;
///    k_e = 2 D_t / (hu hv) gives the plate's twisting energy D_t κ_uv² (Poisson ratio 0,
///    D_t = √(B_warp B_weft): Huber's approximation for an orthotropic plate).
/// c vanishes for every affine image of the flat grid (rigid motions, uniform stretch and
/// shear, tilts), and every energy is invariant under rigid motions. Row and column
/// stencils cannot be fooled by a sheet that zigzags across the bend — the per-edge
/// stencils of Bergou et al. 2006 on the alternating triangulation could: a strip three
/// particles wide sagged 1.45× what beam theory gives under them, here 1.0×.
///
/// The energy is quadratic in the positions, so the forces are linear and the Jacobian is
/// constant: f_i = −k_e K_i c, ∂f_i/∂x_j = −k_e K_i K_j I. XPBD takes bending as an implicit
/// Euler step of its own inside each substep (implicitStep): one constraint per element swept
/// once per substep, as XPBD does with springs, would be right only while 1/k_e dominates
/// h² Σ w K², and a fine grid's bending is far stiffer than that — a clamped strip at 5 mm
/// spacing sagged 14× too far.
class BendingSet {
public:
    struct Element {
        std::array<Index, 4>
            p{}; ///< the particles (a three-particle stencil repeats one with K = 0)
        std::array<double, 4> K{}; ///< constant weights, Σ K_i = 0
        double stiffness = 0.0;    ///< k_e, N/m
    };

    /// Adds the elements of grid cloth c (c.first, width, height and rest shape set) for
    /// the fabric's bending rigidities; spacings are taken from the rest shape.
    void addCloth(const Cloth& c, const Fabric& f);
    void add(const Element& e);
    void clear();
    std::size_t size() const { return elems_.size(); }
    const Element& element(std::size_t e) const { return elems_[e]; }
    /// Must be called after the last add() and before accumulate().
    void finalize(std::size_t particleCount);

    /// f[i] += bending forces on particle i for positions x.
    void accumulate(std::span<const Vec3> x, std::span<Vec3> f) const;
    /// Adds the constant blocks ∂f_i/∂x_j = −k_e K_i K_j I to j.dfdx.
    void addJacobians(JacobianBlocks& j) const;
    /// Σ E_e, J.
    double potentialEnergy(std::span<const Vec3> x) const;
    /// Moves the free particles of x (the positions a substep of length h predicts) to
    /// minimise ½ |x − x̃|²_M / h² + E(x): the implicit Euler step of the bending forces alone,
    /// (M / h² + K) Δx = −K x̃, solved by conjugate gradients with a Jacobi preconditioner to
    /// a relative residual `tolerance` (at most maxIterations). Pinned particles stay.
    /// Sums are taken in a fixed order, so the result does not depend on the thread count.
    /// Returns the iterations used.
    int implicitStep(std::span<Vec3> x, std::span<const double> invMass, double h,
                     double tolerance = 1e-4, int maxIterations = 200) const;
    /// Changes with every add() and clear().
    std::uint64_t revision() const { return revision_; }

private:
    std::vector<Element> elems_;
    // CSR: particle p's slots are adj_[start_[p] .. start_[p+1]), each element * 4 + slot.
    std::vector<Index> start_, adj_;
    /// out = K in (the bending Jacobian's negative applied to in; pinned rows left to the caller).
    void applyStiffness(const Vec3* in, Vec3* out) const;

    mutable std::vector<Vec3> scratch_; // per element: k_e Σ K_i x_i
    mutable std::vector<Vec3> dx_, r_, z_, p_, q_;
    std::vector<double> stiffDiag_;              // per particle: Σ k_e K_i² (finalize())
    mutable std::vector<double> diag_, inertia_; // per implicitStep: preconditioner, m/h²
    std::uint64_t revision_ = 0;
};

} // namespace telar::physics
