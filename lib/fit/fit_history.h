#pragma once
// Every evaluation of a fit, in the order the optimizer asked for them, and DIR/<fit>/history.csv:
//   evaluation   1, 2, ... in request order
//   phase        global or local
//   <parameter>  one column per free parameter, its value in the parameter's unit (17 digits)
//   status       completed, failed (integration or build), invalid (a bad experiment)
//   error        the loader's or integrator's message
//   objective    the sum of the terms, or the penalty
//   term.<metric>, term.curve   weight * squared distance (empty when penalised)
//   <metric>     each target's metric value (empty where not evaluated)
//   definition_hash   of what the objective depends on besides the values (fit_loader.cpp)
// A rerun reuses the rows whose hash matches: the same values are not run again.

#include <optional>
#include <string>
#include <vector>

#include "fit/fit_problem.h"
#include "fit/objective.h"
#include "study/case_runner.h"

namespace atb::fit {

struct Evaluation {
    int index = 0;
    std::string phase;
    std::vector<double> x;  // in the parameters' units
    study::CaseResult result;
    ObjectiveValue objective;
};

std::vector<std::string> getHistoryColumns(const FitProblem& problem);
std::string formatHistory(const FitProblem& problem, const std::vector<Evaluation>& evaluations);

// The rows of an earlier history.csv made for this problem (its hash); nothing if the file has
// other columns.
std::optional<std::vector<Evaluation>> parseHistory(const FitProblem& problem,
                                                    const std::string& csv_text);

}  // namespace atb::fit
