#pragma once
// The ablation study's table, from the summary.csv a run left in DIR/<study>/ (so it is the same
// after a resume), written as DIR/<study>/ablation.csv with one row per unit and metric:
//   <by>, metric, full, control, without, only, without_minus_full, only_minus_control
// `full` and `control` are those cases' values; `without` the base without the unit, `only` the
// base with only it (empty where a case did not complete or the metric was not reached).
// without_minus_full is what leaving the unit out changes; only_minus_control what the unit
// does alone against the control.

#include <string>
#include <vector>

#include "study/study.h"

namespace atb::study {

struct AblationEffect {
    std::string unit;
    std::string metric;
    double full = 0;
    double control = 0;
    double without = 0;
    double only = 0;  // NaN without only-cases

    double calcWithoutMinusFull() const { return without - full; }
    double calcOnlyMinusControl() const { return only - control; }
};

struct AblationResult {
    std::vector<AblationEffect> rows;  // per metric, then per unit in the study's order
    std::vector<std::string> notes;    // cases that did not complete
};

// Throws std::runtime_error if the full or the control case did not complete.
AblationResult analyseAblation(const Study& study, const std::string& folder);

// The table as printed: one block per metric, a row per unit.
std::string formatAblationTable(const Study& study, const AblationResult& result);

}  // namespace atb::study
