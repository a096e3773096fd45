#pragma once
// Runs one case of a study: the base experiment with the case's overrides (and displacement),
// simulated, reduced to the study's metrics and curve columns.

#include <string>
#include <vector>

#include "sim/time_series.h"
#include "study/study.h"

namespace atb::study {

// Invalid: the case's values make a bad experiment (InputError); Failed: it could not be built
// or integrated to the end.
enum class CaseStatus { Completed, Failed, Invalid };

std::string getStatusName(CaseStatus status);
// Returns false if `name` is not a status name.
bool findStatus(const std::string& name, CaseStatus& status);

struct CaseResult {
    int index = -1;
    CaseStatus status = CaseStatus::Failed;
    std::string error;
    std::vector<double> metrics;  // the study's metrics in order; NaN where not evaluated
    sim::TimeSeries curve;        // the study's curve columns (NaN if a column is missing)
    double wall_s = 0;
};

// Never throws: every failure is recorded in the result. With a non-empty `cases_folder` the
// case's own run folder (timeseries.csv, summary.json, experiment.resolved.yaml) is written to
// cases_folder/<case id>/.
CaseResult runCase(const Study& study, const StudyCase& c, const std::string& cases_folder);

}  // namespace atb::study
