#include "ClothBuilder.h"

#include "World.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace telar::physics {

void ClothBuilder::validate() const {
    auto fail = [this](const std::string& what) {
        throw std::invalid_argument("cloth '" + name + "': " + what);
    };
    if (width < 2 || height < 2)
        fail("grid must be at least 2×2, got " + std::to_string(width) + "×" +
             std::to_string(height));
    if (width > kMaxGridSide || height > kMaxGridSide)
        fail("grid side above the maximum " + std::to_string(kMaxGridSide));
    if (!(spacing > 0.0) || !std::isfinite(spacing))
        fail("spacing must be > 0");
    if (!(spacingV >= 0.0) || !std::isfinite(spacingV))
        fail("spacing along v must be ≥ 0 (0: the spacing along u)");
    if (fabric) {
        if (const std::string why = fabric->check(); !why.empty())
            fail("fabric: " + why);
    } else if (!(totalMass > 0.0) || !std::isfinite(totalMass))
        fail("total mass must be > 0");
    if (!(std::abs(u.norm() - 1.0) < 1e-6) || !(std::abs(v.norm() - 1.0) < 1e-6))
        fail("u and v must be unit vectors");
    for (const SpringParams* p : {&structural, &bend, &shear})
        if (!(p->stiffness >= 0.0) || !(p->damping >= 0.0))
            fail("spring stiffness and damping must be ≥ 0");
    if (!model.empty() && !fabric)
        fail("model \"" + model + "\": only a fabric cloth can have an internal-force model");
    if (!keepCells.empty()) {
        if (!fabric)
            fail("only a fabric cloth can be cut to an outline");
        if (keepCells.size() != static_cast<std::size_t>(width - 1) * (height - 1))
            fail("the outline needs one entry per cell");
        if (std::count(keepCells.begin(), keepCells.end(), 0) ==
            static_cast<std::ptrdiff_t>(keepCells.size()))
            fail("the outline keeps no cell");
    }
    for (auto [i, j] : pins)
        if (i < 0 || i >= width || j < 0 || j >= height)
            fail("pin (" + std::to_string(i) + ", " + std::to_string(j) + ") is outside the grid");
}

double fabricParticleMass(const Cloth& c, int i, int j) {
    if (!c.fabric)
        return 0.0;
    // The quarter of each cell around (i, j), from the rest shape.
    double area = 0.0;
    for (int di = -1; di <= 0; ++di)
        for (int dj = -1; dj <= 0; ++dj) {
            const int i0 = i + di, j0 = j + dj;
            if (!c.hasCell(i0, j0))
                continue;
            const Vec3 a = c.restPosition(i0, j0), b = c.restPosition(i0 + 1, j0),
                       d = c.restPosition(i0, j0 + 1);
            area += 0.25 * (b - a).cross(d - a).norm();
        }
    return c.fabric->arealDensity * area;
}

double ClothBuilder::mass() const {
    if (!fabric)
        return totalMass;
    return fabric->arealDensity * ((width - 1) * spacing) * ((height - 1) * spacingAlongV());
}

int ClothBuilder::addTo(World& w) const {
    validate();
    const std::size_t n = static_cast<std::size_t>(width) * height;
    Cloth c;
    c.name = name;
    c.width = width;
    c.height = height;
    c.spacing = spacing;
    c.thickness = thickness;
    c.first = w.addParticles(n);
    ParticleState& s = w.state();
    const double invM = static_cast<double>(n) / mass();
    const double sv = spacingAlongV();
    c.uvs.resize(n);
    c.rest.resize(n);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const Index g = c.global(i, j);
            s.x[g] = origin + (i * spacing) * u + (j * sv) * v;
            // Centred in the cloth's own frame: (i - (W-1)/2) is exact and changes sign
            // under the mirror i -> W-1-i, so mirrored distances are bit-for-bit equal.
            c.rest[c.local(i, j)] =
                Vec3((i - 0.5 * (width - 1)) * spacing, (j - 0.5 * (height - 1)) * sv, 0.0);
            s.v[g].setZero();
            s.invMass[g] = invM;
            c.uvs[c.local(i, j)] = {static_cast<float>(i) / (width - 1),
                                    static_cast<float>(j) / (height - 1)};
        }
    if (fabric) { // each particle carries the fabric of the quarter cells around it
        c.fabric = fabric;
        c.cells = keepCells;
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) {
                const double m = fabricParticleMass(c, i, j);
                s.invMass[c.global(i, j)] = m > 0.0 ? 1.0 / m : 0.0; // outside: held
            }
    }
    for (auto [i, j] : pins)
        s.invMass[c.global(i, j)] = 0.0;

    // Two triangles per cell, diagonals alternating so the mesh has no preferred shear.
    c.triangles.reserve(static_cast<std::size_t>(width - 1) * (height - 1) * 2);
    for (int j = 0; j + 1 < height; ++j)
        for (int i = 0; i + 1 < width; ++i) {
            if (!c.hasCell(i, j))
                continue;
            const Index a = c.local(i, j), b = c.local(i + 1, j), cc = c.local(i, j + 1),
                        d = c.local(i + 1, j + 1);
            if ((i + j) % 2 == 0) {
                c.triangles.push_back({a, cc, d});
                c.triangles.push_back({a, d, b});
            } else {
                c.triangles.push_back({a, cc, b});
                c.triangles.push_back({b, cc, d});
            }
        }

    SpringSet& sp = w.springs();
    if (fabric && !model.empty()) { // the model's force does the rest
        c.model = model;
        addFabricSprings(c, sp, /*measureOnly=*/true);
        return w.addCloth(std::move(c));
    }
    if (fabric) {
        addFabricSprings(c, sp, false);
        w.bending().addCloth(c, *fabric);
        return w.addCloth(std::move(c));
    }
    // Every rest length is the distance of the spring's ends in the rest shape. Square
    // cells take the closed forms of those distances, which are what earlier versions
    // used, so that their results stay the same to the last bit.
    const bool square = sv == spacing;
    const double diag = std::sqrt(2.0) * spacing;
    auto restLength = [&](int i0, int j0, int i1, int j1, double squareLength) {
        return square ? squareLength : (c.rest[c.local(i1, j1)] - c.rest[c.local(i0, j0)]).norm();
    };
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const Index p = c.global(i, j);
            if (i + 1 < width)
                sp.add(p, c.global(i + 1, j), restLength(i, j, i + 1, j, spacing),
                       SpringKind::Structural, structural);
            if (j + 1 < height)
                sp.add(p, c.global(i, j + 1), restLength(i, j, i, j + 1, spacing),
                       SpringKind::Structural, structural);
            if (i + 2 < width)
                sp.add(p, c.global(i + 2, j), restLength(i, j, i + 2, j, 2.0 * spacing),
                       SpringKind::Bend, bend);
            if (j + 2 < height)
                sp.add(p, c.global(i, j + 2), restLength(i, j, i, j + 2, 2.0 * spacing),
                       SpringKind::Bend, bend);
            if (i + 1 < width && j + 1 < height) {
                sp.add(p, c.global(i + 1, j + 1), restLength(i, j, i + 1, j + 1, diag),
                       SpringKind::Shear, shear);
                sp.add(c.global(i + 1, j), c.global(i, j + 1), restLength(i + 1, j, i, j + 1, diag),
                       SpringKind::Shear, shear);
            }
        }
    return w.addCloth(std::move(c));
}

void ClothBuilder::addFabricSprings(const Cloth& c, SpringSet& sp, bool measureOnly) const {
    const double sv = spacingAlongV();
    const FabricSprings k = fabricSprings(*fabric, spacing, sv);
    const SpringParams none{0.0, 0.0};
    const SpringParams alongU = measureOnly ? none : SpringParams{k.structuralU, k.dampingU},
                       alongV = measureOnly ? none : SpringParams{k.structuralV, k.dampingV},
                       diagonal{k.shear, k.dampingShear};
    auto restLength = [&](int i0, int j0, int i1, int j1) {
        return (c.rest[c.local(i1, j1)] - c.rest[c.local(i0, j0)]).norm();
    };
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const Index p = c.global(i, j);
            if (i + 1 < width && c.hasEdgeU(i, j))
                sp.add(p, c.global(i + 1, j), restLength(i, j, i + 1, j), SpringKind::Structural,
                       alongU);
            if (j + 1 < height && c.hasEdgeV(i, j))
                sp.add(p, c.global(i, j + 1), restLength(i, j, i, j + 1), SpringKind::Structural,
                       alongV);
            if (c.hasCell(i, j) && !measureOnly) {
                sp.add(p, c.global(i + 1, j + 1), restLength(i, j, i + 1, j + 1), SpringKind::Shear,
                       diagonal);
                sp.add(c.global(i + 1, j), c.global(i, j + 1), restLength(i + 1, j, i, j + 1),
                       SpringKind::Shear, diagonal);
            }
        }
}

} // namespace telar::physics
