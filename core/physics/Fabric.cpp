#include "Fabric.h"

#include <algorithm>
#include <cmath>

namespace telar::physics {

std::string Fabric::check() const {
    auto bad = [](double x) { return !std::isfinite(x); };
    if (bad(arealDensity) || !(arealDensity > 0.0))
        return "areal density must be > 0 kg/m²";
    if (bad(tensileWarp) || bad(tensileWeft) || !(tensileWarp > 0.0) || !(tensileWeft > 0.0))
        return "tensile stiffness must be > 0 N/m along warp and weft";
    if (bad(shearRigidity) || !(shearRigidity >= 0.0))
        return "shear rigidity must be ≥ 0 N/m";
    if (bad(bendingWarp) || bad(bendingWeft) || !(bendingWarp >= 0.0) || !(bendingWeft >= 0.0))
        return "bending rigidity must be ≥ 0 N·m along warp and weft";
    if (bad(dampingTime) || !(dampingTime >= 0.0))
        return "damping time must be ≥ 0 s";
    if (bad(thickness) || !(thickness >= 0.0))
        return "thickness must be ≥ 0 m";
    return {};
}

// A membrane of tensile stiffness E (N/m) has the energy density ½ E ε² under a uniform
// strain ε and ½ G γ² under a shear γ. On a grid of hu × hv cells with a structural
// spring along u and one along v per cell and two diagonals of length L = √(hu² + hv²):
//  - ε along u stretches the u spring by ε hu and each diagonal by ε hu²/L: per unit area
//    ½ ε² (k_u hu/hv + 2 k_s hu³/(hv L²));
//  - a shear γ (top moved by γ hv along u) stretches one diagonal and shortens the other by
//    γ hu hv / L and leaves the structural springs (to first order): ½ γ² · 2 k_s hu hv/L².
// So k_s = G L² / (2 hu hv), and k_u = (E_u − 2 k_s hu³/(hv L²)) hv/hu (the diagonals carry
// a share of the tension; on cloth G ≪ E, so that share is small). Likewise along v. For
// square cells k_u = E − G and k_s = G: the same constants at every spacing.
FabricSprings fabricSprings(const Fabric& f, double hu, double hv) {
    FabricSprings s;
    const double l2 = hu * hu + hv * hv;
    s.shear = f.shearRigidity * l2 / (2.0 * hu * hv);
    const double shareU = 2.0 * s.shear * hu * hu * hu / (hv * l2);
    const double shareV = 2.0 * s.shear * hv * hv * hv / (hu * l2);
    // A fabric whose shear is as stiff as its tension (not cloth) keeps a little of its own
    // structural stiffness rather than none.
    s.structuralU = std::max(f.tensileWarp - shareU, 0.1 * f.tensileWarp) * hv / hu;
    s.structuralV = std::max(f.tensileWeft - shareV, 0.1 * f.tensileWeft) * hu / hv;
    s.dampingU = f.dampingTime * s.structuralU;
    s.dampingV = f.dampingTime * s.structuralV;
    s.dampingShear = f.dampingTime * s.shear;
    return s;
}

double explicitStepBound(const Fabric& f, double h, bool studyEnergies) {
    const double rho = f.arealDensity, e = std::max(f.tensileWarp, f.tensileWeft);
    // Tangent tensile stiffness: E for springs; for the study's ψ = E ε⁵ / (5 ε*³),
    // ψ'' = 4 E (ε / ε*)³, at ε = 0.3 ε*.
    const double tangent = studyEnergies ? 4.0 * e * 0.027 : e;
    const double stretch = 8.0 * tangent / (rho * h * h);
    const double shear = 8.0 * f.shearRigidity / (rho * h * h);
    const double bend = 64.0 * std::max(f.bendingWarp, f.bendingWeft) / (rho * h * h * h * h);
    const double omega = std::sqrt(4.0 * (stretch + shear + bend)); // × 4: quarter masses
    return 1.5 / omega;
}

} // namespace telar::physics
