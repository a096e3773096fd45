#include "io/metric_schema.h"

#include <algorithm>

#include "model/enum_names.h"

namespace atb::io {

const std::vector<MetricField>& getMetricFields() {
    using K = MetricField::Kind;
    using M = MetricSpec;
    static const std::vector<MetricField> fields{
        {"name", K::Name, true, &M::name},
        {"quantity", K::Quantity, true, &M::quantity},
        {"at", K::AtTime, false, &M::time_s},
        {"peak", K::Peak, false, &M::kind},
        {"when", K::Condition, false, &getConditionFields},
        {"relative_to_initial", K::Flag, false, &M::relative_to_initial},
        {"scale", K::Number, false, &M::scale},
        {"reference", K::OptionalNumber, false, &M::reference},
        {"reference_note", K::Text, false, &M::reference_note},
    };
    return fields;
}

const ConditionFields& getConditionFields() {
    using M = MetricSpec;
    static const ConditionFields fields{"quantity", &M::condition_quantity, &M::direction,
                                        &M::threshold};
    return fields;
}

bool isMetricMeasure(const MetricField& f) {
    using K = MetricField::Kind;
    return f.kind == K::AtTime || f.kind == K::Peak || f.kind == K::Condition;
}

bool isMetricMeasureOf(const MetricField& f, MetricKind kind) {
    switch (f.kind) {
        case MetricField::Kind::AtTime:
            return kind == MetricKind::AtTime;
        case MetricField::Kind::Peak: {
            const EnumNames<MetricKind>& peaks = getMetricPeakNames();
            return std::any_of(peaks.begin(), peaks.end(),
                               [kind](const auto& p) { return p.first == kind; });
        }
        case MetricField::Kind::Condition:
            return kind == MetricKind::AtCondition;
        default:
            return false;
    }
}

}  // namespace atb::io
