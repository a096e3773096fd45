#include "env/function_corners.h"

#include <algorithm>
#include <cmath>

namespace atb::env {

std::vector<double> calcFunctionCorners(const Function1D& f) {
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
    corners.erase(
        std::remove_if(corners.begin(), corners.end(), [](double x) { return !std::isfinite(x); }),
        corners.end());
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    return corners;
}

}  // namespace atb::env
