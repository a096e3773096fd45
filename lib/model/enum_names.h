#pragma once
// One table of spellings per model enum: the loaders read them, the writers write them and the
// messages list them from here, so that a new value is spelled in one place.

#include <string>
#include <utility>
#include <vector>

#include "model/body.h"
#include "model/environment.h"
#include "model/experiment.h"
#include "model/muscle_variant.h"

namespace atb {

template <typename E>
using EnumNames = std::vector<std::pair<E, std::string>>;

const EnumNames<BaseJoint>& getBaseJointNames();
const EnumNames<Side>& getSideNames();
const EnumNames<IntegratorKind>& getIntegratorNames();
const EnumNames<MuscleVariant>& getMuscleVariantNames();
const EnumNames<PlaneEdgeRule>& getPlaneEdgeRuleNames();
const EnumNames<int>& getAxisNames();               // a segment angle's axis: 0 x, 1 y, 2 z
const EnumNames<MetricKind>& getMetricPeakNames();  // the kinds a metric's `peak:` names
const EnumNames<CrossingDirection>& getCrossingDirectionNames();
const EnumNames<JointType>& getJointTypeNames();
const EnumNames<JointTorqueFunction::Kind>& getJointFunctionKindNames();

template <typename E>
std::vector<std::string> getNames(const EnumNames<E>& table) {
    std::vector<std::string> names;
    for (const auto& [value, name] : table) names.push_back(name);
    return names;
}

// The spelling of `value` (every value has one: the tables are complete).
template <typename E>
const std::string& getEnumName(const EnumNames<E>& table, E value) {
    for (const auto& [v, name] : table)
        if (v == value) return name;
    return table.front().second;
}

}  // namespace atb
