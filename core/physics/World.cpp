#include "World.h"

#include "Parallel.h"
#include "StandardForces.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace telar::physics {

World::World() : integrator_(std::make_unique<RungeKutta4>()) {}
World::~World() = default;

Index World::addParticles(std::size_t count) {
    const auto first = static_cast<Index>(state_.size());
    state_.resize(state_.size() + count);
    finalized_ = false;
    return first;
}

int World::addCloth(Cloth c) {
    cloths_.push_back(std::move(c));
    finalized_ = false;
    return static_cast<int>(cloths_.size()) - 1;
}

Force& World::addForce(std::unique_ptr<Force> f) {
    forces_.push_back(std::move(f));
    return *forces_.back();
}

Collider& World::addCollider(std::unique_ptr<Collider> c) {
    colliders_.push_back(std::move(c));
    return *colliders_.back();
}

int World::addBody(const Body& b, double clothFriction) {
    bodies_.push_back(b);
    const int index = static_cast<int>(bodies_.size()) - 1;
    auto sphere =
        std::make_unique<SphereCollider>(b.x, b.radius + b.clothMargin, b.v, clothFriction);
    sphere->bodyIndex = index;
    addCollider(std::move(sphere));
    return index;
}

void World::setIntegrator(std::unique_ptr<Integrator> i) {
    if (i)
        integrator_ = std::move(i);
}

void World::finalize() {
    springs_.finalize(state_.size());
    bending_.finalize(state_.size());
    finalized_ = true;
    clothContactReady_ = false;
}

void World::setClothContact(const ClothContactSettings& s) {
    if (s == clothSettings_)
        return; // configured already (or at the next step): nothing to redo
    clothSettings_ = s;
    clothContactReady_ = false;
}

bool World::findClothContacts(const ParticleState& /*s*/, double /*dt*/) {
    if (!clothSettings_.self && !clothSettings_.between)
        return false;
    if (!clothContactReady_) {
        clothContact_.configure(cloths_, clothSettings_);
        clothContactReady_ = true;
    }
    clothPush_ = 0.0;
    return true;
}

void World::projectClothContacts(std::span<Vec3> x, std::span<const Vec3> prevX,
                                 std::span<const double> invMass, std::span<const Vec3> held) {
    clothContact_.setHeld(held);
    // The pairs of the motion just made, prevX to x: what the solver did inside the
    // substep moves particles sideways as well, which no prediction from the velocities
    // at its start foresees.
    clothContact_.find(prevX, x, invMass);

    for (int it = 0; it < kClothContactSweeps && clothContact_.pairCount() > 0; ++it)
        clothPush_ = std::max(clothPush_, clothContact_.project(x, prevX, invMass));
}

Vec3 World::gravity() const {
    Vec3 g = Vec3::Zero();
    Vec3 a;
    for (const auto& f : forces_)
        if (f->isActive() && f->bodyAcceleration(&a))
            g += a;
    return g;
}

void World::forces(const StateView& s, std::span<Vec3> f) {
    const std::size_t n = s.x.size();
    std::fill(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(n), Vec3::Zero());
    springs_.accumulate(s, f);
    bending_.accumulate(s.x, f);
    const ForceContext ctx{cloths_};
    for (const auto& force : forces_)
        if (force->isActive())
            force->accumulate(s, ctx, f);
}

void World::externalForces(const StateView& s, std::span<Vec3> f) {
    const std::size_t n = s.x.size();
    std::fill(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(n), Vec3::Zero());
    const ForceContext ctx{cloths_};
    for (const auto& force : forces_)
        if (force->isActive())
            force->accumulate(s, ctx, f);
}

void World::externalJacobians(const StateView& s, JacobianBlocks& j) {
    j.clear();
    const ForceContext ctx{cloths_};
    for (const auto& force : forces_)
        if (force->isActive() && force->hasJacobians())
            force->addJacobians(s, ctx, j);
}

void World::placeBodyColliders(double alpha) {
    // Bodies were stepped before the particles: place their spheres where they are at
    // this fraction of the step.
    for (const auto& c : colliders_) {
        const int k = c->followedBody();
        if (k >= 0 && k < static_cast<int>(bodies_.size()) &&
            static_cast<std::size_t>(k) < bodyStartX_.size()) {
            const Body& b = bodies_[k];
            c->follow(bodyStartX_[k] + alpha * (b.x - bodyStartX_[k]), b.v,
                      b.radius + b.clothMargin);
        }
    }
}

void World::collide(ParticleState& s, std::span<const Vec3> prevX, double h, double alpha) {
    placeBodyColliders(alpha);
    for (const auto& c : colliders_)
        c->apply(s, prevX, h, stats_);
}

void World::projectContacts(std::span<Vec3> x, std::span<const Vec3> prevX,
                            std::span<const double> invMass, double h, double alpha) {
    placeBodyColliders(alpha);
    for (const auto& c : colliders_)
        c->project(x, prevX, invMass, h);
}

void World::contacts(const ParticleState& s, double h, double margin, std::vector<Contact>& out) {
    out.clear();
    // Body spheres are still where the last step left them (synced after it): the start
    // of this step, which is what the contacts are measured from.
    for (const auto& c : colliders_) {
        const std::size_t first = out.size();
        c->contacts(s, h, margin, out);
        // A body sphere moves with the body's new velocity over this step.
        if (const int b = c->followedBody(); b >= 0 && b < static_cast<int>(bodies_.size()))
            for (std::size_t k = first; k < out.size(); ++k)
                out[k].velocity = bodies_[b].v;
    }
}

void World::acceleration(const StateView& s, std::span<Vec3> a) {
    forces(s, a);
    const std::size_t n = s.x.size();
    const double* im = s.invMass.data();
    Vec3* out = a.data();
    TELAR_PARALLEL_FOR(n)
    for (std::size_t i = 0; i < n; ++i)
        out[i] *= im[i];
}

void World::jacobians(const StateView& s, JacobianBlocks& j) {
    j.clear();
    springs_.addJacobians(s, j);
    bending_.addJacobians(j);
    const ForceContext ctx{cloths_};
    for (const auto& force : forces_)
        if (force->isActive() && force->hasJacobians())
            force->addJacobians(s, ctx, j);
}

void World::stepBodies(double dt) {
    const Vec3 g = gravity();
    for (Body& b : bodies_) {
        const Vec3 prev = b.x;
        if (!b.fixed && b.mass > 0.0) {
            Vec3 a = (b.controlForce - b.drag * b.v) / b.mass;
            if (b.gravity)
                a += g;
            b.v += dt * a; // semi-implicit Euler: bodies are few and smooth
        }
        b.x += dt * b.v;
        for (const auto& c : colliders_)
            c->collideBody(b.x, b.v, prev, b.radius, dt);
    }
}

void World::syncBodyColliders() {
    for (const auto& c : colliders_)
        if (const int k = c->followedBody(); k >= 0 && k < static_cast<int>(bodies_.size())) {
            const Body& b = bodies_[k];
            c->follow(b.x, b.v, b.radius + b.clothMargin);
        }
}

void World::resolveClothContactsAfterStep(double dt) {
    // Integrators that do not handle cloth contact themselves: the pairs swept over the
    // step just taken, projected a few times, and the velocities changed by what the
    // projection moved (a velocity-level impulse, as Bridson et al. 2002 do after their
    // repulsions).
    findClothContacts(state_, dt);
    clothBefore_ = state_.x;
    projectClothContacts(state_.x, prevX_, state_.invMass);
    const double invDt = 1.0 / dt;
    for (std::size_t i = 0; i < state_.size(); ++i)
        if (state_.invMass[i] > 0.0)
            state_.v[i] += invDt * (state_.x[i] - clothBefore_[i]);
}

std::optional<HealthIssue> World::step(double dt) {
    if (!finalized_)
        finalize();
    prevX_ = state_.x;
    prevV_ = state_.v;
    const std::vector<Body> prevBodies = bodies_;

    bodyStartX_.resize(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b)
        bodyStartX_[b] = bodies_[b].x;
    stepBodies(dt);
    integrator_->step(state_, t_, dt, *this);
    if (!integrator_->handlesClothContacts() && (clothSettings_.self || clothSettings_.between))
        resolveClothContactsAfterStep(dt);
    syncBodyColliders();
    if (strainLimit_ > 0.0)
        limiter_.apply(state_, springs_, cloths_, strainLimit_, dt, strainSweeps_);
    stats_.contacts = 0;
    for (const auto& c : colliders_)
        c->apply(state_, prevX_, dt, stats_);

    double strain = 0.0;
    std::optional<HealthIssue> bad = checkHealth(strain);
    if (bad) {
        bad->time = t_ + dt;
        state_.x = prevX_;
        state_.v = prevV_;
        bodies_ = prevBodies;
        syncBodyColliders();
        issue_ = bad;
        return bad;
    }
    t_ += dt;
    lastStrain_ = strain;
    issue_.reset();
    return std::nullopt;
}

std::optional<HealthIssue> World::checkHealth() const {
    double strain = 0.0;
    return checkHealth(strain);
}

std::optional<HealthIssue> World::checkHealth(double& strain) const {
    auto make = [this](HealthIssue::Reason r, Index p, double value) {
        HealthIssue h;
        h.reason = r;
        h.time = t_;
        h.particle = p;
        h.value = value;
        const int c = clothOf(p, &h.i, &h.j);
        if (c >= 0)
            h.cloth = cloths_[c].name;
        return h;
    };
    const std::size_t n = state_.size();
    const double maxV2 = limits_.maxSpeed * limits_.maxSpeed;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& x = state_.x[i];
        const Vec3& v = state_.v[i];
        if (!x.allFinite() || !v.allFinite())
            return make(HealthIssue::Reason::NotFinite, static_cast<Index>(i), NAN);
        if (v.squaredNorm() > maxV2)
            return make(HealthIssue::Reason::TooFast, static_cast<Index>(i), v.norm());
    }
    Index worst = 0;
    strain = springs_.maxStrain(state_.x, SpringKind::Structural, &worst);
    if (strain + 1.0 > limits_.maxStretchRatio)
        return make(HealthIssue::Reason::OverStretched, springs_.endA(worst), strain + 1.0);
    for (const Body& b : bodies_)
        if (!b.x.allFinite() || !b.v.allFinite()) {
            HealthIssue h;
            h.time = t_;
            h.cloth = "";
            return h;
        }
    return std::nullopt;
}

double World::kineticEnergy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < state_.size(); ++i)
        if (state_.invMass[i] > 0.0)
            e += 0.5 * state_.v[i].squaredNorm() / state_.invMass[i];
    return e;
}

double World::maxStrain(SpringKind kind) const {
    return springs_.maxStrain(state_.x, kind);
}

double World::maxPenetration() const {
    double worst = 0.0;
    for (const auto& c : colliders_)
        for (std::size_t i = 0; i < state_.size(); ++i)
            if (state_.invMass[i] > 0.0)
                worst = std::max(worst, c->penetration(state_.x[i]));
    return worst;
}

int World::clothOf(Index particle, int* i, int* j) const {
    for (std::size_t c = 0; c < cloths_.size(); ++c) {
        const Cloth& cl = cloths_[c];
        if (particle >= cl.first && particle < cl.first + cl.count()) {
            const Index local = particle - cl.first;
            if (i)
                *i = static_cast<int>(local % cl.width);
            if (j)
                *j = static_cast<int>(local / cl.width);
            return static_cast<int>(c);
        }
    }
    return -1;
}

std::string HealthIssue::message() const {
    std::ostringstream os;
    os << "simulation became unstable at t = " << time << " s: ";
    switch (reason) {
    case Reason::NotFinite:
        os << "a position or velocity is not a number";
        break;
    case Reason::OverStretched:
        os << "a structural spring is stretched to " << value << "× its rest length";
        break;
    case Reason::TooFast:
        os << "a particle moves at " << value << " m/s";
        break;
    }
    if (!cloth.empty())
        os << " (cloth '" << cloth << "', particle " << particle << " at grid " << i << "," << j
           << ")";
    else
        os << " (particle " << particle << ")";
    os << ". Hint: reduce the time step, lower the spring stiffness, or use more substeps.";
    return os.str();
}

} // namespace telar::physics
