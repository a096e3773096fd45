#pragma once
// Numbers computed from a case and its control (model/experiment.h ComparisonSpec).

#include <vector>

#include "model/experiment.h"
#include "sim/metrics.h"
#include "sim/time_series.h"

namespace atb::sim {

// Lags are reported in ms, differences in the metric's own unit.
std::vector<MetricValue> evaluateComparisons(const std::vector<ComparisonSpec>& comparisons,
                                             const std::vector<MetricValue>& caseMetrics,
                                             const std::vector<MetricValue>& controlMetrics,
                                             const TimeSeries& caseSeries,
                                             const TimeSeries& controlSeries);

// The shift tau in [-max_shift, max_shift] (on the case's sample spacing) that best aligns
// case(t) with control(t - tau) where both t and t - tau lie in [0, until], in the least-squares
// sense. Positive: the case lags the control; negative: it leads.
double calcBestLag(const std::vector<double>& t, const std::vector<double>& caseValues,
                   const std::vector<double>& controlTime, const std::vector<double>& controlValues,
                   double until_s, double max_shift_s);

}  // namespace atb::sim
