#pragma once

namespace telar::physics {

/// Knobs of the solvers that have them (makeIntegrator). Zero means "the solver's own
/// default", so one struct serves every integrator; explicit integrators ignore it.
struct SolverSettings {
    int substeps = 0;           ///< XPBD substeps per step (Macklin et al. 2019); 0 = default (8)
    int iterations = 0;         ///< XPBD: constraint sweeps per substep (0 = 1); implicit: CG
                                ///< iteration cap (0 = 200)
    bool longRange = true;      ///< XPBD: long-range attachments to pins (Kim et al. 2012)
    double tolerance = 0.0;     ///< implicit: CG relative residual (0 = 1e-3)
    double tetherSlack = 0.0;   ///< XPBD: tethers allow (1 + slack) × rest distance
    bool multilevel = true;     ///< XPBD: coarse-grid stretch limits (StretchHierarchy)
    double stretchLimit = 0.05; ///< XPBD: structural springs kept within (1 + limit) × rest
                                ///< length by hard sweeps in every substep (Provot 1995);
                                ///< 0 = off
    int limitRounds = 0;        ///< XPBD: most extra rounds of the hard limit per substep while
                                ///< springs stay over 1.2 × the limit (XpbdSolver::step); 0 = none
    bool innerContacts = true;  ///< XPBD: contacts projected inside every substep, before
                                ///< and after the constraints (Macklin et al. 2019)
};

} // namespace telar::physics
