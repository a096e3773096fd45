#pragma once
// Metrics declared in an experiment, evaluated on its time series.

#include <optional>
#include <string>
#include <vector>

#include "model/experiment.h"
#include "sim/time_series.h"

namespace atb::sim {

struct MetricValue {
    std::string name;
    double value = 0;   // NaN when the condition never occurred or the time was not reached
    std::string note;   // why it is NaN
    std::optional<double> reference;
    std::string reference_note;
    std::string difference_of;  // a comparison's metric (control minus case), for the plots
};

// Throws InputError (naming the metric's file position) if a quantity is not a column.
void checkMetricQuantities(const std::vector<MetricSpec>& metrics, const std::vector<std::string>& columns);

std::vector<MetricValue> evaluateMetrics(const std::vector<MetricSpec>& metrics, const TimeSeries& series);

}  // namespace atb::sim
