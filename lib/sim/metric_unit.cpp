#include "sim/metric_unit.h"

#include <cmath>
#include <cstdio>

#include "io/column_units.h"

namespace atb::sim {

namespace {

std::string findQuantityUnit(const std::string& column, const std::vector<SumOutput>& sums) {
    for (const SumOutput& s : sums)
        if (s.name == column && !s.columns.empty()) return findQuantityUnit(s.columns.front(), {});
    const std::string unit = io::findColumnUnit(column);
    return unit.empty() ? "1" : unit;
}

}  // namespace

std::string findMetricUnit(const MetricSpec& metric, const std::vector<SumOutput>& sums) {
    const std::string unit = findQuantityUnit(metric.quantity, sums);
    const double scale = std::abs(metric.scale);
    if (scale == 1) return unit;
    if (scale == 1000 && (unit == "m" || unit == "s")) return "m" + unit;
    if (scale == 100 && unit == "m") return "cm";
    char factor[32];
    std::snprintf(factor, sizeof factor, "%g", 1 / scale);
    return factor + (unit == "1" ? std::string() : " " + unit);
}

}  // namespace atb::sim
