#pragma once
// A study's `design:` section: grid, latin_hypercube or random over factors, each an experiment
// path (as for --set) or a muscle-parameter shorthand, checked against the base experiment.

#include "io/yaml_node.h"
#include "study/base_experiment.h"
#include "study/study.h"

namespace atb::study {

// design: {kind: grid, factors: [{path: P, values: [...]}, ...]}, or
//         {kind: latin_hypercube | random, samples: N, seed: S,
//          factors: [{path: P, min: a, max: b}, ...]}
// A factor may instead be {parameter: fmu | ftyp1 | rectim | del | ..., muscles: all |
// group:<name> | region:<name> | <id> | [ids]}, which sets muscle_parameters.all, .groups.<name>
// or .muscles.<id> of the base experiment. Each factor must load with at least one of its
// values (a typo in a path fails here, not in every case).
// Or design: {kind: ablation, by: group | muscle, only: true}: the cases of study.h's Ablation,
// the units taken from the base's muscles and its control from the base's control.set.
Design parseDesign(const io::YamlNode& node, const BaseExperiment& base);

}  // namespace atb::study
