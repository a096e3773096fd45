#include "sim/forcing_stop_times.h"

#include <algorithm>
#include <cmath>

namespace atb::sim {

std::vector<double> calcCornerTimes(const Function1D& f, double until_s) {
    std::vector<double> corners;
    switch (f.kind) {
        case Function1D::Kind::Table:
            for (const auto& point : f.points) corners.push_back(point.first);
            break;
        case Function1D::Kind::QuadraticTable:  // smooth inside each triple (0, 1, 2), (2, 3, 4)...
            for (std::size_t i = 0; i < f.points.size(); i += 2)
                corners.push_back(f.points[i].first);
            if (!f.points.empty()) corners.push_back(f.points.back().first);
            break;
        case Function1D::Kind::Polynomial:
        case Function1D::Kind::HalfSine:  // 0 outside [0, x_max]
            corners = {f.kind == Function1D::Kind::HalfSine ? 0.0 : f.x_min, f.x_max};
            break;
        case Function1D::Kind::Constant:
            break;
    }
    std::vector<double> inside;
    for (double t : corners)
        if (t > 0 && t < until_s && std::isfinite(t)) inside.push_back(t);
    std::sort(inside.begin(), inside.end());
    inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
    return inside;
}

std::vector<double> calcForcingStopTimes(const Environment& environment, double until_s) {
    if (!environment.pulse) return {};
    return calcCornerTimes(environment.pulse->acceleration.function, until_s);
}

}  // namespace atb::sim
