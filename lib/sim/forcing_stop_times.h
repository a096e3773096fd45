#pragma once
// The times at which the forcing's own functions of time have a corner (the vehicle pulse: a
// table's nodes, the joins of a quadratic table's triples, a polynomial's or half-sine's range
// ends), so that the implicit-damping integrator's steps end there (ImplicitDampingIntegrator::
// setStopTimes). A step across such a corner is accurate at its end (its error estimate sees the
// corner) but its interpolated outputs inside are not: the dense output assumes a smooth solution.

#include <vector>

#include "model/environment.h"

namespace atb::sim {

// The corners of f in (0, until_s), increasing.
std::vector<double> calcCornerTimes(const Function1D& f, double until_s);

// The vehicle pulse's corners in (0, until_s) (none without a pulse).
std::vector<double> calcForcingStopTimes(const Environment& environment, double until_s);

}  // namespace atb::sim
