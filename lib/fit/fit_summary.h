#pragma once
// A fit's result for people: summary.json and the terminal report (the phases, the counts, the
// best point with its objective's terms and metrics against their targets).

#include <string>

#include "fit/fit_runner.h"
#include "io/json_writer.h"

namespace atb::fit {

io::JsonValue makeFitSummary(const FitProblem& problem, const FitReport& report);
std::string formatFitReport(const FitProblem& problem, const FitReport& report);

}  // namespace atb::fit
