#pragma once
// The best point of a fit as a ready-to-run experiment file, DIR/<fit>/best.yaml: the base
// experiment's YAML with the fit's `set:` values and the fitted parameters applied, named
// <fit>_best, its body, posture and muscle file paths made relative to the folder it is
// written to, and a header listing every value the fit changed.

#include <string>
#include <vector>

#include "fit/fit_problem.h"

namespace atb::fit {

// x in the parameters' units; `folder` is where the file goes.
std::string makeBestExperiment(const FitProblem& problem, const std::vector<double>& x,
                               const std::string& folder);

}  // namespace atb::fit
