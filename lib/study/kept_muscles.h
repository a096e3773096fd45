#pragma once
// An ablation case's experiment: the base with some of its muscles left out.

#include <string>
#include <vector>

#include "model/experiment.h"

namespace atb::study {

// Removes the muscles whose ids are not in `kept`, and the metrics of their columns
// (muscle.<id>.*, and group.<name>.* of a group left without muscles): those are not evaluated
// (empty in summary.csv) instead of making the case invalid.
void keepOnlyMuscles(Experiment& experiment, const std::vector<std::string>& kept);

}  // namespace atb::study
