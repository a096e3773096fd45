#pragma once
// The fields of a metric (`metrics:`), one entry each in the order they are written: the key, what
// it holds (which says how the loader reads it) and where it lives. The experiment loader, the
// resolved writer and both test comparisons go through this list, so a field is added here once;
// that a metric gives exactly one measure is checked in the loader, over the measures listed here.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "io/field_keys.h"
#include "model/experiment.h"

namespace atb::io {

// A condition (`when: {quantity: elbow_angle, rises_above: 1.2}`): the quantity it watches, under
// quantity_key, and its threshold under the name of its crossing direction
// (getCrossingDirectionNames, model/enum_names.h).
struct ConditionFields {
    std::string quantity_key;
    std::string MetricSpec::*quantity;
    CrossingDirection MetricSpec::*direction;
    double MetricSpec::*threshold;
};

struct MetricField {
    enum class Kind {
        Name,
        Quantity,   // a time-series column or "time"; where it is given is kept for later errors
        AtTime,     // measure: the value at this time
        Peak,       // measure: the peak of getMetricPeakNames (model/enum_names.h)
        Condition,  // measure: the value when `quantity` crosses a threshold, given under
                    // the name of its crossing direction (getCrossingDirectionNames)
        Flag,       // false unless given
        Number,     // a plain number
        OptionalNumber,  // written if given
        Text,            // written if not empty
    };
    std::string key;
    Kind kind;
    bool required;
    std::variant<std::string MetricSpec::*, bool MetricSpec::*, double MetricSpec::*,
                 std::optional<double> MetricSpec::*, MetricKind MetricSpec::*,
                 const ConditionFields& (*)()>
        member;  // as the kind says
};

const std::vector<MetricField>& getMetricFields();
const ConditionFields& getConditionFields();

// Whether f is one of the measures (at, peak, when), and the one that `kind` is written with.
bool isMetricMeasure(const MetricField& f);
bool isMetricMeasureOf(const MetricField& f, MetricKind kind);

}  // namespace atb::io
