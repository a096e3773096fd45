#include "sim/time_series.h"

#include <algorithm>

namespace atb::sim {

int TimeSeries::findColumn(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::vector<double> TimeSeries::getColumn(int index) const {
    std::vector<double> out;
    out.reserve(rows.size());
    for (const std::vector<double>& row : rows) out.push_back(row[index]);
    return out;
}

}  // namespace atb::sim
