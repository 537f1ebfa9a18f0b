#pragma once
// Contact between cloth surfaces: a cloth against itself and cloths against each other
// (issue 15). Point–triangle proximity with a thickness, found by a spatial hash over the
// triangles' boxes swept over the step, resolved as unilateral position constraints.
#include "Cloth.h"
#include "ClothIntersections.h"
#include "Types.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace telar::physics {

/// What contacts between cloth surfaces a world has.
struct ClothContactSettings {
    bool self = false;     ///< each cloth against itself
    bool between = false;  ///< cloths against each other
    double friction = 0.3; ///< Coulomb μ of cloth on cloth (illustrative, not measured)
    bool operator==(const ClothContactSettings&) const = default;
};

/// Keeps particles at least the thickness away from the triangles of other parts of the
/// cloth (self) and of other cloths (between). Once per step, find() collects the
/// particle–triangle pairs whose boxes, swept from the start of the step to where the
/// particles' velocities take them and widened by the thickness, overlap; it fixes for each
/// pair the side of the triangle the particle starts on. project() then pushes each
/// particle of a pair back onto its side, at the thickness (the mean of the two cloths'),
/// moving the particle and the triangle's corners by their inverse masses; friction takes
/// back tangential motion relative to the triangle in proportion to the push. Because the
/// side is fixed at the start of the step, a particle that would pass through a triangle
/// within the step is put back in front of it, however fast (no tunnelling within the
/// swept boxes; see docs/solvers.md).
///
/// Neighbours in the cloth are not pairs: a particle and a triangle (or two edges) of the
/// same cloth whose rest distance (nearest corners) is under 1.7 thicknesses (a flat or
/// gently curved cloth never brings them closer than the thickness). The search runs in parallel
/// and the projection serially, both in a fixed order: the result does not depend on the thread
/// count.
class ClothContact {
public:
    void configure(std::span<const Cloth> cloths, const ClothContactSettings& s);
    bool active() const { return settings_.self || settings_.between; }
    const ClothContactSettings& settings() const { return settings_; }

    /// Collects the pairs for a step from x0 (positions at its start) to x1 (where they
    /// are, or are predicted to be, at its end); the swept boxes grow by the thickness and
    /// `widen` (m, for the error of a prediction). In parallel over the particles and over
    /// the edges; the pairs come in the same order for any thread count.
    void find(std::span<const Vec3> x0, std::span<const Vec3> x1, std::span<const double> invMass,
              double widen = 0.0);
    /// The largest thickness of the configured cloths, m.
    double maxThickness() const;
    /// Projects every pair found; prevX are the positions at the start of this (sub)step,
    /// for friction. Returns the deepest violation it found, m.
    double project(std::span<Vec3> x, std::span<const Vec3> prevX, std::span<const double> invMass);

    /// Particles held by an obstacle in this (sub)step: per particle the direction the
    /// obstacle pushed it (zero: not held). A held particle does not move against that
    /// direction for a cloth contact (the cloth on top moves instead); empty: none held.
    void setHeld(std::span<const Vec3> normals);

    std::size_t pairCount() const { return pairs_.size() + edgePairs_.size(); }

private:
    struct Pair {
        Index particle;
        std::uint32_t triangle;
        float side;      ///< +1 / -1: which side of the triangle's normal the particle keeps;
                         ///< 0: not decided yet (the particle was beside the triangle)
        float thickness; ///< m
    };

    struct EdgePair {
        std::uint32_t e1, e2;
        float thickness; ///< m
    };
    void findEdges(std::span<const Vec3> x0, std::span<const Vec3> x1,
                   std::span<const double> invMass, double grow, double widen);
    double projectEdges(std::span<Vec3> x, std::span<const Vec3> prevX,
                        std::span<const double> invMass);

    /// invMass[k], or 0 when k is held and dir points into its obstacle.
    double weight(Index k, const Vec3& dir, std::span<const double> invMass) const;

    ClothContactSettings settings_;
    std::vector<Vec3> held_;
    std::vector<std::array<Index, 2>> edges_; ///< unique triangle edges, global indices
    std::vector<int> edgeCloth_;
    std::vector<EdgePair> edgePairs_;
    std::vector<Vec3> elo_, ehi_;
    std::vector<std::uint32_t> edgeBucketStart_, edgeBucketItems_;
    std::vector<ContactTriangle> tris_;
    std::vector<int> clothOf_;      ///< per particle: its cloth, -1 none
    std::vector<Vec3> rest_;        ///< per particle: rest position in its cloth
    std::vector<double> thickness_; ///< per cloth, m
    std::vector<double> exclude_;   ///< per cloth: rest distance of no contact, m
    std::vector<Pair> pairs_;
    // Broad-phase scratch: buckets of triangle indices (counting sort by cell hash).
    std::vector<std::uint32_t> bucketStart_, bucketItems_;
    std::vector<Vec3> lo_, hi_;       ///< swept boxes of the triangles
    std::vector<Vec3> plo_, phi_;     ///< swept boxes of the particles (find())
    std::vector<double> sizeScratch_; ///< box sizes, for the hash's cell
    // Per thread: the pairs found and the visited stamps (find(), findEdges()).
    std::vector<std::vector<Pair>> threadPairs_;
    std::vector<std::vector<EdgePair>> threadEdgePairs_;
    std::vector<std::vector<std::uint32_t>> threadSeen_;
};

} // namespace telar::physics
