#pragma once
// The files of one run: DIR/<experiment>/timeseries.csv, summary.json (written last) and
// experiment.resolved.yaml, published together only once all are written (io/OutputFolder).

#include <string>

#include "io/json_writer.h"
#include "model/experiment.h"
#include "sim/simulation.h"

namespace atb::sim {

io::JsonValue makeSummary(const Experiment& experiment, const SimulationResult& result);

// Returns the folder's final path.
std::string writeRunFolder(const std::string& parent, const Experiment& experiment,
                           const SimulationResult& result, const std::string& resolved_yaml);

}  // namespace atb::sim
