#pragma once
// Evaluation of ATB-style functions (model/environment.h): tables interpolated linearly and
// polynomials, each held at its end values outside its range.

#include "model/environment.h"

namespace atb::env {

double evaluateFunction(const Function1D& f, double x);

// dF/dx (0 where the function is held), for unloading curves and tests.
double evaluateSlope(const Function1D& f, double x);

// The integral of F from `from` to `to` (either order), for contact and belt energies.
double integrateFunction(const Function1D& f, double from, double to);

}  // namespace atb::env
