#pragma once
// A study's `design:` section: grid, latin_hypercube or random over factors, each an experiment
// path (as for --set) or a muscle-parameter shorthand, checked against the base experiment.

#include <cstdint>
#include <string>
#include <utility>

#include "io/yaml_node.h"
#include "study/base_experiment.h"
#include "study/study.h"

namespace atb::study {

// design: {kind: grid, factors: [{path: P, values: [...]}, ...]}, or
//         {kind: latin_hypercube | random, samples: N, seed: S,
//          factors: [{path: P, min: a, max: b}, ...]}
// A factor may instead be {parameter: fmu | ftyp1 | rectim | del | ..., muscles: all |
// group:<name> | region:<name> | <id> | [ids]}, which sets muscle_parameters.all, .groups.<name>
// or .muscles.<id> of the base experiment. Each grid factor must load with at least one of its
// values, a sampled one at the midpoint of its range (a typo in a path, or a range without a
// unit, fails here, not in every case).
// Or design: {kind: ablation, by: group | muscle, only: true}: the cases of study.h's Ablation,
// the units taken from the base's muscles and its control from the base's control.set.
Design parseDesign(const io::YamlNode& node, const BaseExperiment& base);

// The pieces of a factor that `atb fit`'s free parameters share with the designs:
// A whole number >= 0 (a seed).
std::uint64_t parseSeed(const io::YamlNode& node);
// The factor's paths and default name from its 'path' or 'parameter'/'muscles' keys.
void parseFactorTarget(const io::YamlNode& node, const BaseExperiment& base, Factor& f);
// "0.05 s" -> 0.05 and "s"; a plain number has no unit.
std::pair<double, std::string> parseNumberAndUnit(const io::YamlNode& node);
// Fails at `node` if no value of the factor loads (grid: none of its values; sampled: the
// midpoint of min and max).
void checkFactorLoads(const io::YamlNode& node, const Factor& f, DesignKind kind,
                      const BaseExperiment& base);

}  // namespace atb::study
