#include "FitSearch.h"

#include <QLocale>

#include <algorithm>
#include <cmath>

namespace telar::cli {

namespace {
QString num(double v) {
    return QString::number(v, 'g', 6);
}
} // namespace

std::vector<double> fitRoundValues(double lo, double hi, int n, int round) {
    std::vector<double> out;
    if (n < 1)
        return out;
    if (round <= 1) {
        if (n == 1)
            return {0.5 * (lo + hi)};
        for (int i = 0; i < n; ++i)
            out.push_back(lo + (hi - lo) * i / (n - 1));
    } else {
        for (int i = 1; i <= n; ++i)
            out.push_back(lo + (hi - lo) * i / (n + 1));
    }
    return out;
}

FitStep fitStep(std::vector<FitPoint> points, double target, double tolerance) {
    FitStep s;
    std::sort(points.begin(), points.end(),
              [](const FitPoint& a, const FitPoint& b) { return a.x < b.x; });
    if (points.size() < 2) {
        s.kind = FitStep::Kind::NotBracketed;
        s.message = QStringLiteral("need at least two measured points");
        return s;
    }
    s.lo = points.front().x;
    s.hi = points.back().x;
    s.best = *std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
        return std::abs(a.q - target) < std::abs(b.q - target);
    });
    const double tol = target != 0.0 ? tolerance * std::abs(target) : tolerance;
    const double qlo = points.front().q, qhi = points.back().q;
    const double dir = qhi > qlo ? 1.0 : qhi < qlo ? -1.0 : 0.0;
    // A turn smaller than the tolerance is noise of the measurement, not a second answer.
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const double d = points[i + 1].q - points[i].q;
        if (dir == 0.0 || d * dir < -tol) {
            s.kind = FitStep::Kind::NotMonotone;
            s.message = QStringLiteral("the response is not monotone in [%1, %2]: %3 gives %4, "
                                       "%5 gives %6, %7 gives %8")
                            .arg(num(s.lo), num(s.hi), num(points[i].x), num(points[i].q),
                                 num(points[i + 1].x), num(points[i + 1].q), num(points.back().x),
                                 num(points.back().q));
            if (dir == 0.0)
                s.message = QStringLiteral("the response is the same (%1) at both ends of "
                                           "[%2, %3]: it does not depend on the parameter there")
                                .arg(num(qlo), num(s.lo), num(s.hi));
            return s;
        }
    }
    if (std::abs(s.best.q - target) <= tol) {
        s.kind = FitStep::Kind::Converged;
        s.estimate = s.best.x;
        return s;
    }
    if ((target - qlo) * dir < 0 || (qhi - target) * dir < 0) {
        s.kind = FitStep::Kind::NotBracketed;
        s.message = QStringLiteral("the target %1 is outside the responses %2 to %3 over [%4, %5]")
                        .arg(num(target), num(std::min(qlo, qhi)), num(std::max(qlo, qhi)),
                             num(s.lo), num(s.hi));
        return s;
    }
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const FitPoint& a = points[i];
        const FitPoint& b = points[i + 1];
        if ((target - a.q) * dir >= 0 && (b.q - target) * dir >= 0) {
            s.kind = FitStep::Kind::Narrowed;
            s.lo = a.x;
            s.hi = b.x;
            s.estimate =
                b.q != a.q ? a.x + (target - a.q) * (b.x - a.x) / (b.q - a.q) : 0.5 * (a.x + b.x);
            return s;
        }
    }
    // Unreachable for a monotone sequence that brackets the target; say so rather than loop.
    s.kind = FitStep::Kind::NotMonotone;
    s.message = QStringLiteral("no neighbouring pair of runs straddles the target");
    return s;
}

} // namespace telar::cli
