#pragma once
// The cubic Hermite interpolant of a step from (t0, y0, f0) to (t1, y1, f1), f = dy/dt at the
// ends: the dense output of the implicit-damping integrator (sim/implicit_damping_integrator.h),
// as Simbody's integrators interpolate their output states. Exact for cubics in t; on a smooth
// solution its error is O(h^4), one order above the local error of a third-order step.

namespace atb::sim {

struct HermiteStep {
    double t0 = 0, t1 = 0;
    const double *y0 = nullptr, *f0 = nullptr, *y1 = nullptr, *f1 = nullptr;
    int size = 0;
};

// Writes the interpolant at time t (t0 <= t <= t1, t0 < t1) into y[0..size).
void calcHermiteInterpolation(const HermiteStep& step, double t, double* y);

}  // namespace atb::sim
