#pragma once
// The plots of one run folder (atb run, a deck run included), from its time series, the
// control's, and what the resolved experiment and the summary say about metrics, comparisons,
// muscle groups and segment angles. Which plots exist and what each shows: docs/plots.md.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plot/plot.h"
#include "plot/result_table.h"

namespace atb::plot {

// Where a metric is read off its quantity's curve.
struct MetricMark {
    enum class Kind { At, PeakMax, PeakMin, When };
    std::string name;
    std::string quantity;  // a timeseries.csv column
    Kind kind = Kind::At;
    double at_s = 0;                 // At
    std::string condition_quantity;  // When: the first time this crosses the threshold
    bool rises_above = true;
    double threshold = 0;
    bool relative_to_initial = false;  // as the metric: subtract the value at t = 0, then scale
    double scale = 1;
};

// A comparison of the case with its control that differences a metric, with the report's value.
struct ComparisonMark {
    std::string name;
    std::string difference_of;  // the metric; control minus case
    std::optional<double> reference;
    std::string reference_note;
};

struct RunData {
    std::string name;          // the experiment
    std::string control_name;  // empty without a control
    ResultTable main;
    std::optional<ResultTable> control;
    std::vector<MetricMark> metrics;
    std::vector<ComparisonMark> comparisons;
    std::map<std::string, std::string> muscle_groups;  // muscle id -> its group (absent: none)
    std::vector<std::string> included_angles;          // outputs.segment_angles, included: true
};

std::vector<Plot> makeRunPlots(const RunData& run);

// A file-name-safe form: letters, digits, '-' and '_' kept, anything else '_'.
std::string makeFileStem(const std::string& text);

}  // namespace atb::plot
