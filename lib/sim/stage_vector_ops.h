#pragma once
// Vector arithmetic of the implicit-damping integrator's stages on the vectors' contiguous data:
// SimTK's element access keeps its debug checks in the Debian build (about 30 instructions an
// element), and a step adds some 20 to 40 vectors of length ny.

#include "simbody_headers.h"

namespace atb::sim {

// y += a x
inline void addScaled(SimTK::Vector& y, double a, const SimTK::Vector& x) {
    const int n = x.size();
    if (n == 0) return;
    double* py = &y[0];
    const double* px = &x[0];
    for (int i = 0; i < n; ++i) py[i] += a * px[i];
}

inline void scale(SimTK::Vector& y, double a) {
    const int n = y.size();
    if (n == 0) return;
    double* py = &y[0];
    for (int i = 0; i < n; ++i) py[i] *= a;
}

}  // namespace atb::sim
