#pragma once
// Static obstacles given by their distance function: a box, a capsule and a triangle mesh
// (the objects a user adds to a scene). One base does the contact response for all of them,
// in each of the collider's four forms (after a step, as contacts for implicit solvers, as a
// position projection inside XPBD substeps, and as a depth for the health checks).
#include "Collider.h"

#include <array>
#include <vector>

namespace telar::physics {

/// A static obstacle whose surface is known through closest(): particles are kept `skin`
/// outside it, the inward normal velocity is removed and Coulomb friction acts on the rest
/// (the sphere's treatment, seed §3.5.2, on the distance to any shape).
class ShapeCollider : public Collider {
public:
    /// Signed distance from p to the surface (< 0 inside) and the outward unit normal there.
    /// `from` is where the particle was at the start of the step: an open or thin surface
    /// (the mesh) pushes a particle back to the side it came from. Returns false when p is
    /// farther than `reach` from the surface (nothing to do), which lets a shape skip work.
    virtual bool closest(const Vec3& p, const Vec3& from, double reach, double* distance,
                         Vec3* normal) const = 0;

    void apply(ParticleState& s, std::span<const Vec3> prevX, double dt,
               CollisionStats& stats) override;
    double penetration(const Vec3& p) const override;
    void contacts(const ParticleState& s, double h, double margin,
                  std::vector<Contact>& out) const override;
    void project(std::span<Vec3> x, std::span<const Vec3> prevX, std::span<const double> invMass,
                 double h) const override;
    bool setFriction(double mu) override {
        friction = mu;
        return true;
    }

    double friction = 0.3; ///< Coulomb μ (made up: a middling cloth-on-solid value)
    double skin = 1e-4;    ///< particles are kept this far outside, m
};

/// A solid axis-aligned box, centre c, half extents h (m).
class BoxCollider final : public ShapeCollider {
public:
    BoxCollider(const Vec3& c, const Vec3& h) : center(c), half(h) {}
    std::string kind() const override { return "box"; }
    bool closest(const Vec3& p, const Vec3& from, double reach, double* distance,
                 Vec3* normal) const override;
    Vec3 center, half;
};

/// A solid capsule: every point within `radius` of the segment a–b (m).
class CapsuleCollider final : public ShapeCollider {
public:
    CapsuleCollider(const Vec3& from, const Vec3& to, double r) : a(from), b(to), radius(r) {}
    std::string kind() const override { return "capsule"; }
    bool closest(const Vec3& p, const Vec3& from, double reach, double* distance,
                 Vec3* normal) const override;
    Vec3 a, b;
    double radius;
};

/// A static triangle mesh as a shell of half-thickness `thickness` around its triangles:
/// cloth stays `thickness + skin` from every triangle, on the side it came from, so the mesh
/// need not be closed or manifold. Closest-point queries go through a bounding-volume
/// hierarchy over the triangles (median splits of their centroids, 4 triangles a leaf).
class MeshCollider final : public ShapeCollider {
public:
    /// Throws std::invalid_argument for an empty mesh, an index out of range or a
    /// coordinate that is not finite.
    MeshCollider(std::vector<Vec3> vertices, std::vector<std::array<Index, 3>> triangles,
                 double thickness);
    std::string kind() const override { return "mesh"; }
    bool closest(const Vec3& p, const Vec3& from, double reach, double* distance,
                 Vec3* normal) const override;
    std::size_t triangleCount() const { return tris_.size(); }
    std::size_t nodeCount() const { return nodes_.size(); }
    const std::vector<Vec3>& vertices() const { return v_; }
    const std::vector<std::array<Index, 3>>& triangles() const { return tris_; }
    double thickness;

private:
    struct Node {
        Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
        int left = -1, right = -1; ///< children, or -1 for a leaf
        int first = 0, count = 0;  ///< leaf: order_[first, first + count)
    };
    int buildNode(int first, int count);
    std::vector<Vec3> v_;
    std::vector<std::array<Index, 3>> tris_;
    std::vector<int> order_; ///< triangle indices, leaves' ranges
    std::vector<Node> nodes_;
};

/// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection, §5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

} // namespace telar::physics
