#pragma once
// Experiment -> YAML text that loadExperiment reads back to the same Experiment: the fully
// resolved input (body and muscles inline, every default and override applied, SI units),
// written next to each run's results as experiment.resolved.yaml.

#include <string>

#include "model/experiment.h"

namespace atb::io {

std::string writeResolvedExperiment(const Experiment& experiment);

}  // namespace atb::io
