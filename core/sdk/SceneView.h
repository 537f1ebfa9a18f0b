#pragma once
// What a scene plugin reads and changes of its scene, through handles (sdk/Handles.h). The
// host implements these interfaces over its physics world; a plugin never sees the world
// itself, so the solver's data layout can change without breaking a plugin.
#include "sdk/Handles.h"
#include "sdk/Math.h"

#include <QString>

namespace telar {

/// Read access to a scene: its clock, cloths, particles and bodies. A null or stale handle,
/// or grid coordinates outside the cloth, read as zero (and counts as 0).
class SceneView {
public:
    virtual double time() const = 0; ///< s
    virtual int clothCount() const = 0;
    virtual ClothId cloth(int index) const = 0; ///< in the order added; null when out of range
    virtual int columns(ClothId c) const = 0;   ///< particles along u
    virtual int rows(ClothId c) const = 0;      ///< particles along v
    virtual Vec3 position(ClothId c, GridPoint p) const = 0; ///< m
    virtual Vec3 velocity(ClothId c, GridPoint p) const = 0; ///< m/s
    virtual bool isPinned(ClothId c, GridPoint p) const = 0;
    /// Copies the cloth's positions, row after row (index i + j · columns), into out[0..count);
    /// false (nothing copied) unless count is the cloth's particle count.
    virtual bool positions(ClothId c, Vec3* out, int count) const = 0;
    virtual int bodyCount() const = 0;
    virtual BodyId body(int index) const = 0;
    virtual Vec3 bodyPosition(BodyId b) const = 0; ///< centre, m
    virtual Vec3 bodyVelocity(BodyId b) const = 0; ///< m/s

protected:
    virtual ~SceneView() = default;
};

/// What a scene controller may change between steps. Calls with a null or stale handle do
/// nothing (and return false where they return anything).
class SceneContext : public SceneView {
public:
    virtual bool setPosition(ClothId c, GridPoint p, const Vec3& x) = 0;
    virtual bool setVelocity(ClothId c, GridPoint p, const Vec3& v) = 0;
    /// Sets every position (row after row, as positions()) and stops the cloth (zero velocity).
    virtual bool resetCloth(ClothId c, const Vec3* x, int count) = 0;
    /// A pinned particle ignores forces and springs (it moves only where the scene puts it or
    /// by its velocity); unpinning gives it back its share of the cloth's mass.
    virtual bool setPinned(ClothId c, GridPoint p, bool pinned) = 0;
    /// The cloth's mass, kg, spread evenly over its particles (pinned ones stay pinned).
    virtual bool setClothMass(ClothId c, double kg) = 0;
    /// One spring family's stiffness or damping on every cloth.
    virtual void setSpringStiffness(SpringFamily f, double newtonsPerMetre) = 0;
    virtual void setSpringDamping(SpringFamily f, double newtonSecondsPerMetre) = 0;
    virtual SpringValues springValues(SpringFamily f) const = 0; ///< as they are now

    virtual bool setBodyPosition(BodyId b, const Vec3& x) = 0;
    virtual bool setBodyVelocity(BodyId b, const Vec3& v) = 0;
    /// A force on the body set by the scene (steering), N; stays until set again.
    virtual bool setBodyControlForce(BodyId b, const Vec3& f) = 0;
    virtual bool setBodyDrag(BodyId b, double newtonSecondsPerMetre) = 0;
    /// Coulomb friction of the cloth on a collider (floor, cylinder, a body's sphere).
    virtual bool setColliderFriction(ColliderId c, double mu) = 0;

    /// Switches every force of a type (its plugin id, e.g. "wind") on or off; returns how many.
    /// The runner replaces force objects when the user edits them and carries this state over.
    virtual int setForcesActive(const QString& forceId, bool on) = 0;
    /// Sends a named control value to every force of a type (the wind's "rampStart", s);
    /// returns how many took it.
    virtual int setForceControl(const QString& forceId, const QString& key, double value) = 0;

protected:
    ~SceneContext() override = default;
};

} // namespace telar
