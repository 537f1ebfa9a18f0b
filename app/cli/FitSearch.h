#pragma once
// The search of `telar-cli fit`: rounds of N runs spread over a bracket [lo, hi] of one
// parameter; each round keeps the interval between the two neighbouring runs whose measured
// quantities straddle the target (N-section, the parallel form of bisection: a round of N
// runs narrows the bracket N+1 times where bisection would need log2(N+1) rounds). It
// needs a response that is monotone in the bracket and says so when it is not.
#include <QString>

#include <vector>

namespace telar::cli {

struct FitPoint {
    double x = 0.0; ///< parameter value
    double q = 0.0; ///< measured quantity
};

/// The values of round `round` (1 = the first): the first spreads N values over [lo, hi]
/// ends included; later rounds put N values strictly inside (the ends are measured).
std::vector<double> fitRoundValues(double lo, double hi, int n, int round);

struct FitStep {
    enum class Kind {
        Converged,    ///< `best` is within tolerance of the target
        Narrowed,     ///< [lo, hi] is the new bracket
        NotMonotone,  ///< the response turns inside the bracket: no unique answer
        NotBracketed, ///< the target is outside the responses at the bracket's ends
    } kind = Kind::Narrowed;
    double lo = 0.0, hi = 0.0; ///< the next bracket (Narrowed), or the last one
    FitPoint best;             ///< the measured point nearest the target so far
    double estimate = 0.0;     ///< linear interpolation of the target inside the bracket
    QString message;           ///< for NotMonotone and NotBracketed: which points, why
};

/// One step of the search over every point measured in the current bracket (ends
/// included, any order). `tolerance` is relative to |target| (absolute when target is 0).
FitStep fitStep(std::vector<FitPoint> points, double target, double tolerance);

} // namespace telar::cli
