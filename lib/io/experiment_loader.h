#pragma once
// experiments/*.yaml -> Experiment (SI). Loads the referenced body and muscle files, applies
// defaults and overrides in one place, and validates everything once.

#include <string>
#include <vector>

#include "io/yaml_node.h"
#include "model/experiment.h"

namespace atb::io {

// `overrides` are the CLI's --set PATH=VALUE assignments, applied before validation.
Experiment loadExperimentFile(const std::string& path,
                              const std::vector<std::string>& overrides = {});
Experiment loadExperiment(const YamlNode& root);

// The experiment and, if the file has a `control:` section (a name and values to `set`), its
// control case, with the file's `comparisons:`.
ExperimentPlan loadExperimentPlan(const std::string& path,
                                  const std::vector<std::string>& overrides = {});
// The same for a document already read (and overridden).
ExperimentPlan loadExperimentPlan(const YamlNode& root);

}  // namespace atb::io
