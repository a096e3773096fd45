#pragma once
// The short, readable terminal summary of one run.

#include <string>

#include <vector>

#include "model/experiment.h"
#include "sim/run_outputs.h"
#include "sim/simulation.h"

namespace atb::sim {

// Each case's status and metrics, the comparisons beside the report's values, the folder.
std::string formatRunReport(const CaseOutput& main, const CaseOutput* control,
                            const std::vector<MetricValue>& comparisons, const std::string& folder);

}  // namespace atb::sim
