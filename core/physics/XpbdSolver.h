#pragma once
#include "ConstraintColoring.h"
#include "Integrator.h"
#include "StretchHierarchy.h"

#include <cstdint>
#include <vector>

namespace telar::physics {

/// Extended position-based dynamics: Macklin, Müller & Chentanez 2016, "XPBD:
/// Position-Based Simulation of Compliant Constrained Dynamics", run as many substeps of
/// one iteration each (Macklin et al. 2019, "Small Steps in Physics Simulation").
///
/// Every spring of the world becomes a distance constraint C = |x_b - x_a| - L0 with
/// compliance α = 1/k. That mapping is exact, not a tuning: XPBD minimises
/// ½ α⁻¹ C² = ½ k (|d| - L0)², the very potential of the Hooke spring, so a scene means
/// the same cloth whichever solver runs it (converged, XPBD is implicit Euler on these
/// springs). The spring damping c (N·s/m along the axis) is the constraint damping β of
/// Macklin 2016 eq. 26, γ = α̃ β̃ / h = c / (k h). Few iterations leave the solve
/// unconverged, which makes the cloth softer, never stiffer; substeps fix that cheaply.
///
/// Optional long-range attachments (Kim, Chentanez & Müller 2012, "Long Range
/// Attachments"): each free particle of a cloth with pins may not get farther from its
/// nearest pin than their distance in the rest cloth (a unilateral, hard constraint),
/// which removes the rubbery stretch of a hanging cloth at no iteration cost.
///
/// Coarse stretch limits (StretchHierarchy) on every cloth before the sweep, and after it
/// a hard, unilateral limit on the structural springs, |x_b - x_a| <= (1 + limit) L0
/// (Provot 1995, "Deformation constraints in a mass-spring model to describe rigid cloth
/// behavior", inside each substep): up to kStretchSweeps Gauss-Seidel sweeps that stop
/// at the first which shortens nothing. The spring model itself is not stiffer than its
/// k: near a point pin its converged strain grows with N (implicit Euler, swing: 8.7 %
/// at N = 32, 17 % at N = 64), so a strain goal needs the limit.
///
/// Contacts are position constraints of every substep: after the prediction the
/// particles inside an obstacle are put onto its surface (DynamicSystem::projectContacts)
/// before the springs are projected, so the springs answer the contact in the same
/// substep; after the velocity update DynamicSystem::collide() fixes what the springs
/// pushed back in (and keeps the collision figures). Constraints are
/// projected colour by colour (ConstraintColoring); a colour's constraints share no
/// particle and run in parallel, so results are bit-identical for any thread count.
class XpbdSolver final : public Integrator {
public:
    explicit XpbdSolver(const SolverSettings& s = {});
    std::string id() const override { return "xpbd"; }
    void step(ParticleState& s, double t, double h, DynamicSystem& sys) override;
    bool handlesCollisions() const override { return true; }
    bool handlesClothContacts() const override { return true; }

    int substeps() const { return substeps_; }
    int iterations() const { return iterations_; }

private:
    /// One distance constraint in colour order; 32 bytes, so that a sweep streams as
    /// little memory as it can. α̃ lives apart (alphaT_): with one iteration per substep
    /// λ starts and stays at 0 and the α̃ λ term vanishes, so the sweep never reads it.
    struct Constraint {
        Index a, b;
        double rest;     ///< L0, m
        double gamma;    ///< γ = α β / h = c / (k h)
        double invDenom; ///< 1 / ((1 + γ)(w_a + w_b) + α̃), 0 when both ends are pinned
    };
    /// Long-range attachments of one particle to its two nearest pins (the same pin
    /// twice when the cloth has one); one item per particle, so items run in parallel.
    /// 32 bytes.
    struct Tether {
        Index particle;
        Index pin[2];
        double maxDistance[2]; ///< m
    };

    void rebuild(const ParticleState& s, const SpringSet& springs, std::span<const Cloth> cloths);
    bool topologyChanged(const ParticleState& s, const SpringSet& springs) const;
    void buildTethers(const ParticleState& s, std::span<const Cloth> cloths);
    void refreshParams(const SpringSet& springs, const ParticleState& s, double h);
    /// The springs (another set, or SpringSet::revision()) / the inverse masses differ
    /// from those of the last refreshParams().
    bool springsChanged(const SpringSet& springs) const;
    bool massesChanged(const ParticleState& s) const;
    void project(ParticleState& s);
    /// Up to maxSweeps unilateral sweeps over every structural constraint,
    /// |x_b - x_a| <= (1 + limit) L0 (Provot 1995's strain limit, inside the substep).
    /// Returns how many constraints the last sweep found beyond the tolerance
    /// (1 + (1 + kLimitTolerance) limit) L0, and marks them in hot_.
    std::size_t limitStretch(ParticleState& s, int maxSweeps);
    /// The same sweeps over the hot constraints and their neighbourhood only (serial, in
    /// colour order): cheap when a few constraints are left over the limit.
    std::size_t limitNearHot(ParticleState& s, int maxSweeps);
    /// hot_, the structural constraints at each particle and the stamps (rounds only).
    void buildNearHotIndex(std::size_t particles);

    int substeps_;
    int iterations_;
    bool longRange_;
    bool multilevel_;
    bool innerContacts_;
    double tetherSlack_;
    double stretchLimit_;
    int limitRounds_;

    std::vector<Constraint> cons_;          // in colour order
    std::vector<Index> springOf_;           // spring index of cons_[k]
    std::vector<Index> colourStart_;        // colour c is cons_[colourStart_[c] .. [c+1])
    std::size_t firstStructuralColour_ = 0; // the structural family's colours come last
    std::vector<double> alphaT_;            // per constraint: α̃ = α / h² = 1 / (k h²)
    std::vector<double> lambda_;            // per constraint, reset each substep (iterations > 1)
    std::vector<Tether> tethers_;
    StretchHierarchy hierarchy_;
    std::vector<std::uint8_t> pinned_; // pin pattern the tethers were built for
    std::size_t particleCount_ = 0;
    // What the cached constraint parameters were computed for.
    double paramsH_ = 0.0;
    const SpringSet* paramsSprings_ = nullptr;
    std::uint64_t paramsRevision_ = ~std::uint64_t{0};
    std::vector<double> paramsInvMass_;
    std::vector<Vec3> xPrev_, f_;
    std::vector<Vec3> xContact_; // before the obstacles' projection, to see what they moved
    std::vector<Vec3> held_; // per particle: the direction an obstacle pushed it, or 0
    // The hard limit's rounds: per structural constraint (index k - first structural), 1
    // when the last sweep over it found it beyond the tolerance; per particle, the
    // structural constraints at it (CSR); scratch for the neighbourhood of the hot ones.
    std::vector<std::uint8_t> hot_;
    std::vector<Index> atStart_, atCons_;
    std::vector<Index> nearHot_, ring_;
    std::vector<std::uint32_t> consStamp_, particleStamp_;
    std::uint32_t stamp_ = 0;
};

} // namespace telar::physics
