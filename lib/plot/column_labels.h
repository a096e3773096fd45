#pragma once
// What a result column holds, read from its name by the conventions of a run's timeseries.csv
// (docs/outputs.md), a study's summary.csv and the curve tables: the quantity in
// words and its unit, for axis labels and legends.

#include <string>
#include <vector>

namespace atb::plot {

struct ColumnLabel {
    std::string quantity;  // e.g. "UT roll", "biceps_long_r force"
    std::string unit;      // e.g. "deg", "N", "m/s^2"; "" for a number without unit
};

ColumnLabel describeColumn(const std::string& column);

// "quantity (unit)", or "quantity (-)" without a unit.
std::string formatAxisLabel(const ColumnLabel& label);

// The last part of a dotted column name without its unit suffix, in words: "roll", "force",
// "x": what several columns of one object have in common differs only here.
std::string describeLeaf(const std::string& column);

}  // namespace atb::plot
