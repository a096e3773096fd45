#pragma once
// Reads a run folder (atb run): timeseries.csv, summary.json and experiment.resolved.yaml, and
// control/ with the control case's, into what the run's plots need.

#include <string>

#include "plot/run_plots.h"

namespace atb::plot {

// True when the folder holds a run's files (summary.json or timeseries.csv).
bool isRunFolder(const std::string& folder);

// Throws InputError naming the folder and every file it lacks.
RunData readRunFolder(const std::string& folder);

}  // namespace atb::plot
