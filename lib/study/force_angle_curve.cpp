#include "study/force_angle_curve.h"

#include <algorithm>
#include <cmath>

namespace atb::study {

ForceAngleCurve extractFirstSweep(const std::vector<double>& angle,
                                  const std::vector<double>& force) {
    ForceAngleCurve curve;
    const std::size_t n = std::min(angle.size(), force.size());
    if (n == 0 || !std::isfinite(angle[0])) return curve;
    std::size_t extreme = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (std::abs(angle[i] - angle[0]) > std::abs(angle[extreme] - angle[0])) extreme = i;
    if (extreme == 0) return curve;
    curve.direction = angle[extreme] > angle[0] ? 1 : -1;
    for (std::size_t i = 0; i <= extreme; ++i) {
        const double s = curve.direction * angle[i];
        if (!std::isfinite(s) || !std::isfinite(force[i])) continue;
        if (!curve.s.empty() && s <= curve.s.back()) continue;
        curve.s.push_back(s);
        curve.force.push_back(force[i]);
    }
    return curve;
}

double interpolateForce(const ForceAngleCurve& curve, double s) {
    if (s <= curve.s.front()) return curve.force.front();
    if (s >= curve.s.back()) return curve.force.back();
    const std::size_t hi = std::upper_bound(curve.s.begin(), curve.s.end(), s) - curve.s.begin();
    const std::size_t lo = hi - 1;
    const double w = (s - curve.s[lo]) / (curve.s[hi] - curve.s[lo]);
    return curve.force[lo] + w * (curve.force[hi] - curve.force[lo]);
}

std::optional<SweepRange> findCommonRange(const std::vector<const ForceAngleCurve*>& curves) {
    if (curves.empty()) return std::nullopt;
    SweepRange range{curves.front()->direction, -INFINITY, INFINITY};
    for (const ForceAngleCurve* c : curves) {
        if (c->isEmpty() || c->direction != range.direction) return std::nullopt;
        range.from_s = std::max(range.from_s, c->s.front());
        range.to_s = std::min(range.to_s, c->s.back());
    }
    if (!(range.from_s < range.to_s)) return std::nullopt;
    return range;
}

std::vector<double> makeGrid(const SweepRange& range, int points) {
    std::vector<double> grid;
    for (int i = 0; i < points; ++i)
        grid.push_back(range.from_s + (range.to_s - range.from_s) * i / (points - 1));
    return grid;
}

Deviation calcDeviation(const ForceAngleCurve& curve, const ForceAngleCurve& control,
                        const std::vector<double>& grid) {
    Deviation d;
    int used = 0;
    for (double s : grid) {
        const double reference = interpolateForce(control, s);
        if (reference == 0) continue;
        const double percent =
            100 * std::abs(interpolateForce(curve, s) - reference) / std::abs(reference);
        d.average_percent += percent;
        d.max_percent = std::max(d.max_percent, percent);
        ++used;
    }
    if (used > 0) d.average_percent /= used;
    return d;
}

}  // namespace atb::study
