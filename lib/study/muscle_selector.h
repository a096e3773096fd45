#pragma once
// Which muscles of the base experiment a study entry means: `all`, `group:<name>`,
// `region:<name>` (a musculature file's region, e.g. elbow), one muscle id, or a list of ids.

#include <string>
#include <vector>

#include "io/yaml_node.h"
#include "model/experiment.h"

namespace atb::study {

struct MuscleSelection {
    enum class Kind { All, Group, Muscles };
    Kind kind = Kind::All;
    std::string group;             // Kind::Group
    std::vector<std::string> ids;  // the selected muscles, for every kind
};

std::vector<std::string> getMuscleIds(const Experiment& experiment);

// Fails at `node` with a did-you-mean if a group, region or id is unknown or selects nothing.
MuscleSelection parseMuscleSelection(const io::YamlNode& node, const Experiment& experiment);

}  // namespace atb::study
