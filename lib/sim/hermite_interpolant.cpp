#include "sim/hermite_interpolant.h"

namespace atb::sim {

// With s = (t - t0) / h: y = h00 y0 + h10 h f0 + h01 y1 + h11 h f1, the Hermite basis
// h00 = (1 + 2s)(1 - s)^2, h10 = s (1 - s)^2, h01 = s^2 (3 - 2s), h11 = s^2 (s - 1).
void calcHermiteInterpolation(const HermiteStep& step, double t, double* y) {
    const double h = step.t1 - step.t0;
    const double s = (t - step.t0) / h;
    const double r = 1 - s;
    const double h00 = (1 + 2 * s) * r * r, h10 = h * s * r * r;
    const double h01 = s * s * (3 - 2 * s), h11 = h * s * s * (s - 1);
    for (int i = 0; i < step.size; ++i)
        y[i] = h00 * step.y0[i] + h10 * step.f0[i] + h01 * step.y1[i] + h11 * step.f1[i];
}

}  // namespace atb::sim
