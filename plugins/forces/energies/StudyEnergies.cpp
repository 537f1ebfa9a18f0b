#include "StudyEnergies.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <numbers>

// The study's §2, term by term, and what had to be completed or corrected:
//
// U_repel:   R(r) = C_r (w − r)⁵ / r for r ≤ w (0 beyond), on the four neighbours.
// U_stretch: S(r) = C_s ((r − w) / w)⁵ for r > w (0 below), on the same pairs.
//   The study writes one C for both, but their units differ (C_r is J/m⁴, C_s J); we take
//   C_r = C_s / w⁴, so that the two agree to leading order in the strain and the pair's
//   energy is C¹ (in fact C⁴) at rest. C_s is set from the fabric: the energy per area
//   ψ(ε) = E ε⁵ / (5 ε*³) gives the tension T = E ε⁴ / ε*³, which passes through the KES-F
//   tensile test's end point (ε* = 490.3 N/m / E, i.e. EMT, at 490.3 N/m); so
//   C_s = A E / (5 ε*³), A the rest area the pair stands for (half of each cell beside it).
// U_bend:    B(Θ) = (M K / 2) w², summed over the angles Θ at a particle between its row
//   neighbours and between its column neighbours; M = B_rig K, the moment per unit width
//   of a fabric of bending rigidity B_rig (KES-F B; its M(K) curve is near linear). The
//   study's w² is the strip the angle stands for, length w × width w on its square grid;
//   for other cells it is w × the width of the row (hv) or column (hu), halved at the edge.
//   K(Θ) = (2 / w) cos(Θ / 2) for π/4 ≤ Θ ≤ π is the curvature of the circle through the
//   three particles; its first branch, for 0 ≤ Θ ≤ π/4, is printed as
//   −(π/4)² b / Θ + a + (π/4) b, which leaves K continuous at π/4 but with the opposite
//   slope (+b against −b) and falling to −∞ at Θ → 0. Its sign is a typo: with
//   (π/4)² b / Θ + a − (π/4) b, K is C¹ at π/4 and grows without bound as the fold
//   closes, as a repulsive fold should. On the second branch K² = (2 / w²)(1 + cos Θ), so
//   U = B_rig s (1 + cos Θ) / w is smooth through Θ = π, where Θ itself is not.
// U_trellis: T(Φ) at each of the four angles between a particle's arms is not given in the
//   study (BHW fit it to the KES-F shear curve). We take the linear shear of the fabric's
//   shear rigidity G: T = ½ G (Φ − Φ₀)² × A_cell / 4 at each corner of every cell, Φ₀ its
//   rest angle (π/2 on a grid), so a uniform shear γ costs ½ G γ² per area.
// U_gravity = m g h is the scene's gravity force, not part of this model.

namespace telar::energies {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kQuarter = kPi / 4.0;

struct ClothRef {
    const Vec3* x;
    const Vec3* v;
    int first, nu, nv;
    const ClothMaterial* m;

    bool hasCell(int i, int j) const {
        if (i < 0 || j < 0 || i + 1 >= nu || j + 1 >= nv)
            return false;
        return m->cells == nullptr || m->cells[j * (nu - 1) + i] != 0;
    }
    int cellsAroundU(int i, int j) const { // of the edge (i, j)–(i + 1, j)
        return int(hasCell(i, j - 1)) + int(hasCell(i, j));
    }
    int cellsAroundV(int i, int j) const { // of the edge (i, j)–(i, j + 1)
        return int(hasCell(i - 1, j)) + int(hasCell(i, j));
    }
    int g(int i, int j) const { return first + j * nu + i; }
    Vec3 rest(int i, int j) const {
        if (m->rest)
            return m->rest[j * nu + i];
        return Vec3(i * m->spacingU, j * m->spacingV, 0.0);
    }
    double cellArea() const { return m->spacingU * m->spacingV; }
};

bool isModelCloth(const ForceInput& in, int c) {
    const ClothMaterial& m = in.materials[c];
    return m.hasFabric && m.model && std::strcmp(m.model, "energies") == 0 &&
           in.cloths[c].columns >= 2 && in.cloths[c].rows >= 2;
}

template <class Fn> void forEachModelCloth(const ForceInput& in, Fn&& fn) {
    if (!in.materials || !in.cloths)
        return;
    for (int c = 0; c < in.clothCount; ++c)
        if (isModelCloth(in, c))
            fn(ClothRef{in.x, in.v, in.cloths[c].first, in.cloths[c].columns, in.cloths[c].rows,
                        &in.materials[c]});
}

// --- stretch and repel -------------------------------------------------------------------

using Pair = Elements::Pair;

/// U(r), U'(r), U''(r) of one neighbour pair.
void pairEnergy(const Pair& p, double r, double* u, double* du, double* ddu) {
    if (r > p.w) { // S = C_s ε⁵
        const double e = (r - p.w) / p.w;
        const double e2 = e * e;
        *u = p.cs * e2 * e2 * e;
        *du = 5.0 * p.cs * e2 * e2 / p.w;
        *ddu = 20.0 * p.cs * e2 * e / (p.w * p.w);
    } else { // R = C_r (w − r)⁵ / r, C_r = C_s / w⁴
        const double cr = p.cs / (p.w * p.w * p.w * p.w);
        const double d = p.w - r, d2 = d * d, d4 = d2 * d2;
        *u = cr * d4 * d / r;
        *du = cr * (-5.0 * d4 / r - d4 * d / (r * r));
        *ddu = cr * (20.0 * d2 * d / r + 10.0 * d4 / (r * r) + 2.0 * d4 * d / (r * r * r));
    }
}

Pair makePair(int a, int b, double area, double w, double tensile, double tau) {
    const double strainAtKes = kKesMaxLoad / tensile; // ε*, EMT
    return {a, b, area * tensile / (5.0 * strainAtKes * strainAtKes * strainAtKes), w, tau};
}

template <class Visit> void forEachPair(const ClothRef& c, Visit&& visit) {
    const FabricDesc& f = c.m->fabric;
    const double half = 0.5 * c.cellArea();
    for (int j = 0; j < c.nv; ++j)
        for (int i = 0; i < c.nu; ++i) {
            if (i + 1 < c.nu)
                if (const int n = c.cellsAroundU(i, j); n > 0)
                    visit(makePair(c.g(i, j), c.g(i + 1, j), n * half,
                                   (c.rest(i + 1, j) - c.rest(i, j)).norm(), f.tensileWarp,
                                   f.dampingTime));
            if (j + 1 < c.nv)
                if (const int n = c.cellsAroundV(i, j); n > 0)
                    visit(makePair(c.g(i, j), c.g(i, j + 1), n * half,
                                   (c.rest(i, j + 1) - c.rest(i, j)).norm(), f.tensileWeft,
                                   f.dampingTime));
        }
}

// --- bending ---------------------------------------------------------------------------

/// The angle triplets of the rows (along u, B_warp) and the columns (along v, B_weft):
/// visit(a, mid, b, weight) with weight = B_rig × the strip's width, N·m².
template <class Visit> void forEachTriplet(const ClothRef& c, Visit&& visit) {
    const FabricDesc& f = c.m->fabric;
    for (int j = 0; j < c.nv; ++j)
        for (int i = 1; i + 1 < c.nu; ++i) {
            if (c.cellsAroundU(i - 1, j) == 0 || c.cellsAroundU(i, j) == 0)
                continue;
            // The row's width at particle i: half a cell above and below where they exist.
            const int n = int(c.hasCell(i - 1, j - 1) || c.hasCell(i, j - 1)) +
                          int(c.hasCell(i - 1, j) || c.hasCell(i, j));
            const double w = 0.5 * ((c.rest(i, j) - c.rest(i - 1, j)).norm() +
                                    (c.rest(i + 1, j) - c.rest(i, j)).norm());
            visit(c.g(i - 1, j), c.g(i, j), c.g(i + 1, j), w,
                  f.bendingWarp * 0.5 * n * c.m->spacingV);
        }
    for (int j = 1; j + 1 < c.nv; ++j)
        for (int i = 0; i < c.nu; ++i) {
            if (c.cellsAroundV(i, j - 1) == 0 || c.cellsAroundV(i, j) == 0)
                continue;
            const int n = int(c.hasCell(i - 1, j - 1) || c.hasCell(i - 1, j)) +
                          int(c.hasCell(i, j - 1) || c.hasCell(i, j));
            const double w = 0.5 * ((c.rest(i, j) - c.rest(i, j - 1)).norm() +
                                    (c.rest(i, j + 1) - c.rest(i, j)).norm());
            visit(c.g(i, j - 1), c.g(i, j), c.g(i, j + 1), w,
                  f.bendingWeft * 0.5 * n * c.m->spacingU);
        }
}

/// U of one triplet and ∂U/∂(cos Θ), from the arms a = x₀ − x₁, b = x₂ − x₁.
double tripletEnergy(double cosTheta, double sinTheta, double w, double weight, double* dUdc) {
    const double cosQuarter = std::cos(kQuarter);
    if (cosTheta <= cosQuarter) { // Θ ≥ π/4: U = weight (1 + cos Θ) / w
        *dUdc = weight / w;
        return weight * (1.0 + cosTheta) / w;
    }
    // Θ < π/4: U = ½ weight w K(Θ)², dΘ/dcosΘ = −1 / sin Θ.
    const double theta = std::max(std::atan2(sinTheta, cosTheta), 1e-9);
    const double k = curvature(theta, w);
    const double dUdTheta = weight * w * k * curvatureSlope(theta, w);
    *dUdc = -dUdTheta / std::max(std::sin(theta), 1e-9);
    return 0.5 * weight * w * k * k;
}

// --- trellis ---------------------------------------------------------------------------

/// The four corners of every kept cell: visit(corner, arm1, arm2, restAngle, weight) with
/// weight = G × A_cell / 4, J/rad².
template <class Visit> void forEachCorner(const ClothRef& c, Visit&& visit) {
    const double g = c.m->fabric.shearRigidity * 0.25 * c.cellArea();
    for (int j = 0; j + 1 < c.nv; ++j)
        for (int i = 0; i + 1 < c.nu; ++i) {
            if (!c.hasCell(i, j))
                continue;
            const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
            for (int k = 0; k < 4; ++k) {
                const int p = k, q = (k + 1) % 4, r = (k + 3) % 4;
                const Vec3 a0 = c.rest(ci[q], cj[q]) - c.rest(ci[p], cj[p]);
                const Vec3 b0 = c.rest(ci[r], cj[r]) - c.rest(ci[p], cj[p]);
                const double rest = std::atan2(a0.cross(b0).norm(), a0.dot(b0));
                visit(c.g(ci[p], cj[p]), c.g(ci[q], cj[q]), c.g(ci[r], cj[r]), rest, g);
            }
        }
}

/// The angle between arms a and b and the gradients of its cosine.
struct Angle {
    double cos, sin;
    Vec3 dca, dcb; ///< ∂cos/∂a, ∂cos/∂b
};
Angle angleOf(const Vec3& a, const Vec3& b) {
    const double la = a.norm(), lb = b.norm();
    Angle r;
    if (!(la > 0.0) || !(lb > 0.0)) {
        r.cos = 1.0;
        r.sin = 0.0;
        r.dca = r.dcb = Vec3::Zero();
        return r;
    }
    const Vec3 ua = a / la, ub = b / lb;
    r.cos = std::clamp(ua.dot(ub), -1.0, 1.0);
    r.sin = ua.cross(ub).norm();
    r.dca = (ub - r.cos * ua) / la;
    r.dcb = (ua - r.cos * ub) / lb;
    return r;
}

} // namespace

double curvature(double theta, double w) {
    const double a = 2.0 / w * std::cos(kPi / 8.0), b = 1.0 / w * std::sin(kPi / 8.0);
    if (theta >= kQuarter)
        return 2.0 / w * std::cos(0.5 * theta);
    return kQuarter * kQuarter * b / theta + a - kQuarter * b;
}

double curvatureSlope(double theta, double w) {
    const double b = 1.0 / w * std::sin(kPi / 8.0);
    if (theta >= kQuarter)
        return -1.0 / w * std::sin(0.5 * theta);
    return -kQuarter * kQuarter * b / (theta * theta);
}

std::vector<Elements::Signature> Elements::signatureOf(const ForceInput& in) {
    std::vector<Signature> out;
    if (!in.materials || !in.cloths)
        return out;
    for (int c = 0; c < in.clothCount; ++c) {
        const ClothMaterial& m = in.materials[c];
        const FabricDesc& f = m.fabric;
        out.push_back({in.cloths[c].first,
                       in.cloths[c].columns,
                       in.cloths[c].rows,
                       m.spacingU,
                       m.spacingV,
                       m.rest,
                       m.cells,
                       {f.arealDensity, f.tensileWarp, f.tensileWeft, f.shearRigidity,
                        f.bendingWarp, f.bendingWeft, f.dampingTime, f.thickness},
                       isModelCloth(in, c)});
    }
    return out;
}

Elements::Elements(const ForceInput& in) : signature_(signatureOf(in)) {
    forEachModelCloth(in, [&](const ClothRef& c) {
        forEachPair(c, [&](const Pair& p) { pairs_.push_back(p); });
        forEachTriplet(c, [&](int a, int mid, int b, double w, double weight) {
            triplets_.push_back({a, mid, b, w, weight});
        });
        forEachCorner(c, [&](int p, int q, int r, double rest, double g) {
            corners_.push_back({p, q, r, rest, g});
        });
    });
}

bool Elements::matches(const ForceInput& in) const {
    const int count = in.materials && in.cloths ? in.clothCount : 0;
    if (count != static_cast<int>(signature_.size()))
        return false;
    for (int k = 0; k < count; ++k) {
        const Signature& b = signature_[static_cast<std::size_t>(k)];
        const ClothMaterial& m = in.materials[k];
        const FabricDesc& f = m.fabric;
        const double fabric[8] = {f.arealDensity, f.tensileWarp, f.tensileWeft, f.shearRigidity,
                                  f.bendingWarp,  f.bendingWeft, f.dampingTime, f.thickness};
        if (in.cloths[k].first != b.first || in.cloths[k].columns != b.columns ||
            in.cloths[k].rows != b.rows || m.spacingU != b.spacingU || m.spacingV != b.spacingV ||
            m.rest != b.rest || m.cells != b.cells || isModelCloth(in, k) != b.energies ||
            !std::equal(std::begin(fabric), std::end(fabric), std::begin(b.fabric)))
            return false;
    }
    return true;
}

double Elements::energy(const Vec3* x, Terms terms) const {
    double total = 0.0;
    if (terms.stretch)
        for (const Pair& p : pairs_) {
            double u, du, ddu;
            pairEnergy(p, (x[p.a] - x[p.b]).norm(), &u, &du, &ddu);
            total += u;
        }
    if (terms.bend)
        for (const Triplet& t : triplets_) {
            const Angle a = angleOf(x[t.a] - x[t.mid], x[t.b] - x[t.mid]);
            double dUdc;
            total += tripletEnergy(a.cos, a.sin, t.w, t.weight, &dUdc);
        }
    if (terms.trellis)
        for (const Corner& c : corners_) {
            const Angle a = angleOf(x[c.q] - x[c.p], x[c.r] - x[c.p]);
            const double d = std::atan2(a.sin, a.cos) - c.rest;
            total += 0.5 * c.weight * d * d;
        }
    return total;
}

void Elements::addForces(const Vec3* x, const Vec3* v, Vec3* f, Terms terms, bool damping) const {
    const bool damp = damping && v != nullptr;
    if (terms.stretch)
        for (const Pair& p : pairs_) {
            const Vec3 d = x[p.a] - x[p.b];
            const double r = d.norm();
            if (!(r > 0.0))
                continue;
            double u, du, ddu;
            pairEnergy(p, r, &u, &du, &ddu);
            const Vec3 n = d / r;
            double s = du;
            if (damp && p.tau > 0.0) // stiffness-proportional damping along the pair
                s += p.tau * ddu * (v[p.a] - v[p.b]).dot(n);
            f[p.a] -= s * n;
            f[p.b] += s * n;
        }
    if (terms.bend)
        for (const Triplet& t : triplets_) {
            const Angle a = angleOf(x[t.a] - x[t.mid], x[t.b] - x[t.mid]);
            double dUdc;
            tripletEnergy(a.cos, a.sin, t.w, t.weight, &dUdc);
            f[t.a] -= dUdc * a.dca;
            f[t.b] -= dUdc * a.dcb;
            f[t.mid] += dUdc * (a.dca + a.dcb);
        }
    if (terms.trellis)
        for (const Corner& c : corners_) {
            const Angle a = angleOf(x[c.q] - x[c.p], x[c.r] - x[c.p]);
            const double phi = std::atan2(a.sin, a.cos);
            // dU/dcos = g (Φ − Φ₀) dΦ/dcos, dΦ/dcos = −1 / sin Φ.
            const double dUdc = -c.weight * (phi - c.rest) / std::max(a.sin, 1e-9);
            f[c.q] -= dUdc * a.dca;
            f[c.r] -= dUdc * a.dcb;
            f[c.p] += dUdc * (a.dca + a.dcb);
        }
}

double energy(const ForceInput& in, Terms terms) {
    return Elements(in).energy(in.x, terms);
}

void addForces(const ForceInput& in, Vec3* f, Terms terms, bool damping) {
    Elements(in).addForces(in.x, in.v, f, terms, damping);
}

double highestFrequency(const ForceInput& in, int cloth, double strain) {
    if (!in.materials || cloth < 0 || cloth >= in.clothCount || !isModelCloth(in, cloth))
        return 0.0;
    const ClothMaterial& m = in.materials[cloth];
    const FabricDesc& f = m.fabric;
    const double h = std::min(m.spacingU, m.spacingV);
    const double rho = f.arealDensity;
    // Stretch: a chain of pairs of tangent stiffness k_t = A ψ''(ε) / w², ψ'' = 4 E ε³ / ε*³,
    // masses ρ A: ω² ≤ 4 k_t / m per direction, both directions and the trellis adding.
    const double e = std::max(f.tensileWarp, f.tensileWeft);
    const double es = kKesMaxLoad / e;
    const double ratio = std::min(strain / es, 1.0);
    const double stretch = 8.0 * 4.0 * e * ratio * ratio * ratio / (rho * h * h);
    // Bending: the zigzag mode of the linear stencil (1, −2, 1): ω² = 16 · 2 B / (ρ h⁴) per
    // direction.
    const double bend =
        2.0 * 16.0 * 2.0 * std::max(f.bendingWarp, f.bendingWeft) / (rho * h * h * h * h);
    const double shear = 8.0 * f.shearRigidity / (rho * h * h);
    return std::sqrt(stretch + bend + shear);
}

} // namespace telar::energies
