#pragma once
// Evaluation of ATB-style functions (model/environment.h): tables interpolated linearly and
// polynomials, each held at its end values outside its range.

#include "model/environment.h"

namespace atb::env {

double evaluateFunction(const Function1D& f, double x);

// A table interpolated linearly or by quadratics (its range is its points').
bool isTable(const Function1D& f);

// The range [start, end] outside which the function is held: a table's first and last x, else
// [x_min, x_max] ([0, infinity) for a constant unless set; a half-sine's duration). For a
// force-deflection function the end is ATB's extent, its maximum deflection.
double getRangeStart(const Function1D& f);
double getRangeEnd(const Function1D& f);

// dF/dx (0 where the function is held), for unloading curves and tests.
double evaluateSlope(const Function1D& f, double x);

// The integral of F from `from` to `to` (either order), for contact and belt energies.
double integrateFunction(const Function1D& f, double from, double to);

}  // namespace atb::env
