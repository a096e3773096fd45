#pragma once
// Fit files (YAML) -> FitProblem, checked against the base experiment. Errors name the file,
// line, field and value, with a did-you-mean for unknown keys and names.
//
//   name: lateral_2gy_identification   # the results folder; default: the file name's stem
//   description: ...
//   base: lateral_2gy.yaml              # the experiment fitted, relative to this file
//   set: {simulation.duration: 0.3 s}   # applied to every evaluation, like --set
//   parameters:                         # a design factor (path or parameter/muscles) with
//     - {parameter: fmu, muscles: all, min: 30, max: 100, start: 100}   # bounds and a start
//     - {path: muscle_parameters.all.del, min: 0 s, max: 0.2 s, start: 0 s}
//   targets:                            # weight * (value - target)^2 each
//     - {metric: roll_reduction_deg_256ms, value: 20, weight: 1}   # a metric or a comparison
//   curve: {quantity: segment.UT.roll_deg, file: target.csv, weight: 1}   # optional;
//                                       # CSV columns time,value (s) or time,lower,upper
//   optimizer: {global: crs2, global_evaluations: 200, local: bobyqa, local_evaluations: 100,
//               seed: 1, local_step: 0.05, x_tolerance: 1e-4, penalty: 1e6}

#include <string>
#include <vector>

#include "fit/fit_problem.h"

namespace atb::fit {

// `overrides` are the command line's --set assignments, applied to the base after `set:`.
FitProblem loadFitFile(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace atb::fit
