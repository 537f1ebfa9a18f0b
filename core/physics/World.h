#pragma once
#include "BendingSet.h"
#include "Body.h"
#include "Cloth.h"
#include "ClothContact.h"
#include "Collider.h"
#include "Force.h"
#include "Health.h"
#include "Integrator.h"
#include "ParticleState.h"
#include "SpringSet.h"
#include "StrainLimiter.h"

#include <memory>
#include <optional>
#include <vector>

namespace telar::physics {

/// Everything that is simulated: cloths (ranges of one ParticleState), their springs,
/// force fields, colliders, rigid sphere bodies, the integrator and the clock.
///
/// One step: integrate bodies (one-way coupled, so they may go first), integrate
/// particles (springs + forces; an integrator that handlesCollisions() also collides per
/// substep, against the bodies interpolated over the step), sync body spheres, limit
/// strain (Provot 1995, when strainLimit() > 0), apply colliders, then check health. A failed
/// health check restores the state from before the step, so positions handed out are never garbage.
class World final : public DynamicSystem {
public:
    World();
    ~World() override;
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // --- building -------------------------------------------------------------------
    /// Appends `count` particles and returns the index of the first.
    Index addParticles(std::size_t count);
    int addCloth(Cloth c); ///< c.first must already refer to added particles
    Force& addForce(std::unique_ptr<Force> f);
    Collider& addCollider(std::unique_ptr<Collider> c);
    /// Adds a body and a sphere collider that follows it; returns the body index.
    int addBody(const Body& b, double clothFriction = 0.0);
    void setIntegrator(std::unique_ptr<Integrator> i);
    /// Call after building (or after changing springs); step() does it when needed.
    void finalize();

    // --- access ---------------------------------------------------------------------
    ParticleState& state() { return state_; }
    const ParticleState& state() const { return state_; }
    SpringSet& springs() { return springs_; }
    const SpringSet& springs() const { return springs_; }
    /// Bending elements of the cloths made from a Fabric (the others bend by springs).
    BendingSet& bending() { return bending_; }
    const BendingSet& bending() const { return bending_; }
    const std::vector<Cloth>& cloths() const { return cloths_; }
    std::vector<std::unique_ptr<Force>>& forces() { return forces_; }
    const std::vector<std::unique_ptr<Force>>& forces() const { return forces_; }
    std::vector<std::unique_ptr<Collider>>& colliders() { return colliders_; }
    const std::vector<std::unique_ptr<Collider>>& colliders() const { return colliders_; }
    std::vector<Body>& bodies() { return bodies_; }
    const std::vector<Body>& bodies() const { return bodies_; }
    Integrator& integrator() { return *integrator_; }
    double time() const { return t_; }
    void setTime(double t) { t_ = t; }
    /// Gravity used for bodies: the sum of active GravityForce accelerations.
    Vec3 gravity() const;
    HealthLimits& healthLimits() { return limits_; }
    const CollisionStats& collisionStats() const { return stats_; }
    void resetCollisionStats() { stats_ = {}; }
    /// Strain limiting after each step (Provot 1995): structural springs are kept within
    /// (1 + limit) × rest length by up to `sweeps` correction sweeps. 0 = off.
    void setStrainLimit(double limit, int sweeps = 10) {
        strainLimit_ = limit > 0.0 ? limit : 0.0;
        strainSweeps_ = sweeps > 0 ? sweeps : 1;
    }
    double strainLimit() const { return strainLimit_; }
    /// Contact between cloth surfaces: each cloth against itself and/or against the others
    /// (ClothContact), each cloth at its Cloth::thickness. Off by default. The same settings
    /// again change nothing.
    void setClothContact(const ClothContactSettings& s);
    /// The settings last given to setClothContact() (the contact itself is configured with
    /// them at the next step).
    const ClothContactSettings& clothContactSettings() const { return clothSettings_; }
    /// Deepest cloth-on-cloth violation the last step resolved, m.
    double lastClothPush() const { return clothPush_; }

    // --- running --------------------------------------------------------------------
    /// Advances by dt. On failure the state is left as it was before the step, time is
    /// not advanced, and the issue is returned (and kept in lastIssue()).
    std::optional<HealthIssue> step(double dt);
    const std::optional<HealthIssue>& lastIssue() const { return issue_; }
    /// Checks the current state without stepping.
    std::optional<HealthIssue> checkHealth() const;
    /// The largest structural strain (|d| - L0) / L0 after the last successful step, as
    /// found by its health check (so measuring it every step costs nothing extra).
    double lastMaxStrain() const { return lastStrain_; }

    // --- measuring ------------------------------------------------------------------
    double kineticEnergy() const;
    double maxStrain(SpringKind kind = SpringKind::Structural) const;
    /// Deepest penetration of any particle into any collider now, m (0 if none).
    double maxPenetration() const;
    /// (cloth index, i, j) of a world particle index, or cloth -1 if not in a cloth.
    int clothOf(Index particle, int* i = nullptr, int* j = nullptr) const;

    // --- DynamicSystem --------------------------------------------------------------
    void acceleration(const StateView& s, std::span<Vec3> a) override;
    void forces(const StateView& s, std::span<Vec3> f) override;
    void jacobians(const StateView& s, JacobianBlocks& j) override;
    const SpringSet* springSet() const override { return &springs_; }
    const BendingSet* bendingSet() const override { return &bending_; }
    void externalForces(const StateView& s, std::span<Vec3> f) override;
    void externalJacobians(const StateView& s, JacobianBlocks& j) override;
    std::span<const Cloth> clothTopology() const override { return cloths_; }
    void collide(ParticleState& s, std::span<const Vec3> prevX, double h, double alpha) override;
    void projectContacts(std::span<Vec3> x, std::span<const Vec3> prevX,
                         std::span<const double> invMass, double h, double alpha) override;
    void contacts(const ParticleState& s, double h, double margin,
                  std::vector<Contact>& out) override;
    bool findClothContacts(const ParticleState& s, double dt) override;
    void projectClothContacts(std::span<Vec3> x, std::span<const Vec3> prevX,
                              std::span<const double> invMass,
                              std::span<const Vec3> held = {}) override;

private:
    void stepBodies(double dt);
    std::optional<HealthIssue> checkHealth(double& strain) const;
    void syncBodyColliders();
    void resolveClothContactsAfterStep(double dt);
    static constexpr int kClothContactSweeps = 2;
    /// Places the body spheres where their bodies are at fraction alpha of this step.
    void placeBodyColliders(double alpha);

    ParticleState state_;
    SpringSet springs_;
    BendingSet bending_;
    std::vector<Cloth> cloths_;
    std::vector<std::unique_ptr<Force>> forces_;
    std::vector<std::unique_ptr<Collider>> colliders_;
    std::vector<Body> bodies_;
    std::unique_ptr<Integrator> integrator_;
    double t_ = 0.0;
    bool finalized_ = false;
    HealthLimits limits_;
    CollisionStats stats_;
    std::optional<HealthIssue> issue_;
    double lastStrain_ = 0.0;
    double strainLimit_ = 0.0; ///< 0 = off; 0.1 = structural springs ≤ 110 % of rest
    int strainSweeps_ = 10;
    StrainLimiter limiter_;
    std::vector<Vec3> bodyStartX_; ///< body centres at the start of the step, m
    // scratch
    std::vector<Vec3> prevX_, prevV_, fscratch_;
    ClothContactSettings clothSettings_;
    ClothContact clothContact_;
    bool clothContactReady_ = false;
    double clothPush_ = 0.0;
    std::vector<Vec3> clothBefore_;
};

} // namespace telar::physics
