#pragma once
// The objective of one evaluation: the sum of weighted squared distances of its metrics from
// their targets and, optionally, of its curve from the target curve; a failed or invalid run,
// or one whose metric or curve cannot be evaluated, is the penalty.

#include <string>
#include <vector>

#include "fit/fit_problem.h"
#include "study/case_runner.h"

namespace atb::fit {

struct ObjectiveValue {
    double value = 0;
    std::vector<double> terms;  // per target, then the curve's; NaN when penalised
    bool penalised = false;
};

// `result.metrics` holds the targets' metric values in order, `result.curve` the columns
// time and the curve's quantity.
ObjectiveValue calcObjective(const FitProblem& problem, const study::CaseResult& result);

// The objective's term names: term.<metric> per target, term.curve.
std::vector<std::string> getTermNames(const FitProblem& problem);

}  // namespace atb::fit
