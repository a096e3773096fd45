#pragma once
// A study's `sensitivity:` section (report VII.B).

#include "io/yaml_node.h"
#include "study/base_experiment.h"
#include "study/study.h"

namespace atb::study {

// sensitivity:
//   joint: RE                      # a joint of the base body; its centre is the reference point
//   muscles: all                   # all | group:<name> | region:<name> | <id> | [ids]
//   direction: away                # away from the joint (default) | towards
//   angle: elbow_included_angle_deg  # the x of the force curves, a time-series column
//   control: case5
//   angle_range: [90, 170]         # optional: compare within this part of the common range
//   cases: [{id: case1, origin: 0.1}, {id: case2, insertion: 0.1}, ..., {id: case5}]
//   reference: {average_percent: 3, max_percent: 9, note: "..."}
Sensitivity parseSensitivity(const io::YamlNode& node, const BaseExperiment& base);

}  // namespace atb::study
