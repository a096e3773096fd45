#pragma once

#include <string>
#include <vector>

namespace atb::sim {

// Sampled outputs: column 0 is "time" in s; one row per output interval.
struct TimeSeries {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;

    // Index of a column, or -1.
    int findColumn(const std::string& name) const;
    std::vector<double> getColumn(int index) const;
};

}  // namespace atb::sim
