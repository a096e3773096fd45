#pragma once
// The experiment a study varies, loaded once with the study's common overrides so that the
// study file can be checked against it: its muscles, groups, joints, metrics and output columns.

#include <optional>
#include <string>
#include <vector>

#include "io/yaml_node.h"
#include "model/experiment.h"

namespace atb::study {

struct BaseExperiment {
    std::string file;
    std::vector<std::string> overrides;  // the study's common PATH=VALUE assignments
    io::YamlNode root;                   // the file's YAML with them applied
    Experiment experiment;
    std::vector<std::string> columns;  // its time-series columns
};

// Throws InputError if the file or an override is invalid.
BaseExperiment loadBaseExperiment(const std::string& file,
                                  const std::vector<std::string>& overrides);

// The InputError message if the base with these extra overrides does not load, else nothing.
std::optional<std::string> findLoadError(const BaseExperiment& base,
                                         const std::vector<std::string>& extra_overrides);

// Fails at `node` naming the known columns if `column` is not one of the base's.
void checkColumn(const io::YamlNode& node, const BaseExperiment& base);

}  // namespace atb::study
