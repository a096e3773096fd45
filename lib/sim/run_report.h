#pragma once
// The short, readable terminal summary of one run.

#include <string>

#include "model/experiment.h"
#include "sim/simulation.h"

namespace atb::sim {

std::string formatRunReport(const Experiment& experiment, const SimulationResult& result,
                            const std::string& folder);

}  // namespace atb::sim
