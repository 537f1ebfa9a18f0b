#pragma once
#include "Fabric.h"
#include "SpringSet.h"
#include "Types.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace telar::physics {

class World;
struct Cloth;

/// Describes a W×H grid of particles, its springs and pins, and adds it to a World.
/// The grid spans origin + i·spacing·u + j·spacingAlongV()·v for i < width, j < height
/// (u, v unit vectors); that flat grid is the cloth's rest shape (Cloth::rest). Springs
/// follow the seed's §3.7.2: structural to the 4-neighbours, bend two apart along rows
/// and columns, shear along both diagonals, each resting at its ends' distance in the
/// rest shape (spacing, 2·spacing and √2·spacing for square cells).
struct ClothBuilder {
    std::string name = "cloth";
    int width = 16;              ///< particles along u (≥ 2)
    int height = 16;             ///< particles along v (≥ 2)
    double spacing = 1.0 / 15.0; ///< rest distance of neighbours along u, m
    double spacingV = 0.0;       ///< rest distance of neighbours along v, m; 0 = spacing
    double thickness = 0.004;    ///< Cloth::thickness, m
    Vec3 origin = Vec3::Zero();  ///< particle (0, 0), m
    Vec3 u = Vec3(1, 0, 0);      ///< column direction (unit)
    Vec3 v = Vec3(0, -1, 0);     ///< row direction (unit)
    double totalMass = 1.0;      ///< kg, spread evenly
    SpringParams structural{200.0, 0.05};
    SpringParams bend{20.0, 0.01};
    SpringParams shear{50.0, 0.02};
    std::vector<std::pair<int, int>> pins; ///< (i, j) grid coordinates of pinned particles
    /// A fabric in physical units instead of the per-spring constants above: the mass is
    /// its areal density × the rest area (totalMass is ignored), lumped on the particles by
    /// the area around each (a quarter of each cell it is a corner of), the structural and shear
    /// springs come from fabricSprings() for the cells' actual size, and bending is the
    /// isometric model (BendingSet) instead of springs two apart.
    std::optional<Fabric> fabric;
    /// Cuts a fabric cloth to an outline: per cell ((width − 1) × (height − 1), row-major)
    /// 1 to keep it (Cloth::cells). Empty: the whole grid.
    std::vector<std::uint8_t> keepCells;
    /// A fabric cloth's internal-force model (Cloth::model): empty for springs and bending
    /// elements, or the id of the force that supplies its internal forces (the world must
    /// be given that force; the builder makes only zero-stiffness structural springs).
    std::string model;

    /// The mass the cloth gets: totalMass, or the fabric's areal density × rest area.
    double mass() const;

    /// Sets spacing so that the grid is `size` metres along u.
    ClothBuilder& sizeAlongU(double size) {
        spacing = size / (width - 1);
        return *this;
    }
    /// Rest distance of neighbours along v, m.
    double spacingAlongV() const { return spacingV > 0.0 ? spacingV : spacing; }
    /// Throws std::invalid_argument naming the bad field.
    void validate() const;
    /// Adds the cloth to w and returns its index.
    int addTo(World& w) const;

private:
    /// measureOnly: zero-stiffness structural springs only (a cloth of another model).
    void addFabricSprings(const Cloth& c, SpringSet& sp, bool measureOnly) const;
};

/// The mass a particle (i, j) of a fabric cloth carries: the fabric of the quarter cells
/// around it (areal density × a quarter of each rest cell it is a corner of), kg. 0 for a
/// cloth without a fabric.
double fabricParticleMass(const Cloth& c, int i, int j);

/// Limits that protect against allocating absurd grids.
inline constexpr int kMaxGridSide = 1024;

} // namespace telar::physics
