#include "deck/vehicle_pulse_table.h"

#include <algorithm>
#include <cmath>

#include "deck/deck_units.h"

namespace atb::deck {

namespace {

// C.3 with the last value repeated once when NATAB is even.
std::vector<double> getOddTable(const VehicleCards& c) {
    std::vector<double> a = c.table;
    if (a.size() % 2 == 0) a.push_back(a.back());
    return a;
}

// Lagrange quadratic through (0, a0), (1, a1), (2, a2) at u in [0, 2].
double interpolateTriple(double a0, double a1, double a2, double u) {
    return a0 * (u - 1) * (u - 2) / 2 - a1 * u * (u - 2) + a2 * u * (u - 1) / 2;
}

double evaluateOddTable(const std::vector<double>& a, const VehicleCards& c, double t) {
    const double u = (t - c.table_start) / c.table_step;  // in table steps
    if (u <= 0) return a.front();
    if (u >= static_cast<double>(a.size() - 1)) return a.back();
    const int first = std::min(2 * static_cast<int>(u / 2), static_cast<int>(a.size()) - 3);
    return interpolateTriple(a[first], a[first + 1], a[first + 2], u - first);
}

// Drops points on the straight line through their neighbours (to round-off).
void dropCollinear(std::vector<std::pair<double, double>>& p) {
    std::vector<std::pair<double, double>> kept{p.front()};
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const auto& a = kept.back();
        const auto& c = p[i + 1];
        const double line =
                a.second + (c.second - a.second) * (p[i].first - a.first) / (c.first - a.first);
        const double scale =
                std::max({std::abs(a.second), std::abs(p[i].second), std::abs(c.second), 1.0});
        if (std::abs(line - p[i].second) > 1e-12 * scale) kept.push_back(p[i]);
    }
    kept.push_back(p.back());
    p = kept;
}

}  // namespace

double evaluateVehicleTable(const VehicleCards& c, double t) {
    return evaluateOddTable(getOddTable(c), c, t);
}

ResampledPulse resampleVehiclePulse(const VehicleCards& c, double g_m_per_s2, double time_s,
                                    int samples_per_step) {
    const std::vector<double> a = getOddTable(c);
    ResampledPulse out;
    out.samples_per_step = samples_per_step;
    std::vector<std::pair<double, double>> points;  // (t in deck time, A in G)
    const auto at = [&](double u) { return c.table_start + u * c.table_step; };
    points.emplace_back(at(0), a[0]);
    for (std::size_t k = 0; k + 2 < a.size(); k += 2) {
        const bool straight = a[k] - 2 * a[k + 1] + a[k + 2] == 0;
        const int n = straight ? 1 : 2 * samples_per_step;
        for (int i = 1; i <= n; ++i) {
            const double u = 2.0 * i / n;
            points.emplace_back(at(k + u), interpolateTriple(a[k], a[k + 1], a[k + 2], u));
            const double mid = 2.0 * (i - 0.5) / n;
            const double linear = (interpolateTriple(a[k], a[k + 1], a[k + 2], 2.0 * (i - 1) / n) +
                                   points.back().second) /
                                  2;
            out.max_deviation_g =
                    std::max(out.max_deviation_g,
                             std::abs(linear - interpolateTriple(a[k], a[k + 1], a[k + 2], mid)));
        }
    }
    if (points.size() < 2) points.emplace_back(at(1), a[0]);
    dropCollinear(points);
    if (points.size() < 2) points.emplace_back(at(1), points.front().second);
    out.table.kind = Function1D::Kind::Table;
    for (const auto& [t, g] : points) out.table.points.emplace_back(t * time_s, g * g_m_per_s2);
    return out;
}

Vector3 calcPulseDirection(const VehicleCards& c) {
    const double a1 = toRadians(c.angle[0]), a2 = toRadians(c.angle[1]);
    return {std::cos(a1) * std::cos(a2), std::sin(a1) * std::cos(a2), std::sin(a2)};
}

}  // namespace atb::deck
