#pragma once
// A target curve or corridor for one time-series quantity, read from a CSV, and the distance of
// a run's curve from it.
//
//   time,value          a curve: the distance is value(t) - target(t)
//   time,lower,upper    a corridor: the distance is how far value(t) lies outside [lower, upper]
// Times in s, strictly increasing; values in the quantity's own unit.

#include <string>
#include <vector>

#include "fit/fit_problem.h"
#include "io/yaml_node.h"

namespace atb::fit {

// `field` is the fit file's `file:` entry, named in errors together with the CSV's line.
CurveTarget loadTargetCurveFile(const io::YamlNode& field, const std::string& path);

// The mean over the target's times of the squared distance, the run's values (at times `t`,
// increasing) interpolated linearly; NaN if the run does not cover every target time or a
// value there is not finite.
double calcCurveDistance(const CurveTarget& target, const std::vector<double>& t,
                         const std::vector<double>& values);

}  // namespace atb::fit
