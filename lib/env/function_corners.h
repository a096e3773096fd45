#pragma once
// Where an ATB function (model/environment.h) has a corner, a jump of its slope: a table's
// nodes, the joins of a quadratic table's triples and its ends, a polynomial's range ends (it is
// held outside them), a half-sine's start and end. For the force laws' corners
// (sim/law_corners.h) and the forcing's stop times (sim/forcing_stop_times.h).

#include <vector>

#include "model/environment.h"

namespace atb::env {

// The finite corners of f, increasing, without repeats.
std::vector<double> calcFunctionCorners(const Function1D& f);

}  // namespace atb::env
