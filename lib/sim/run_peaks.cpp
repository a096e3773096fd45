#include "sim/run_peaks.h"

#include <algorithm>
#include <cmath>

namespace atb::sim {

namespace {

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Every column <prefix><name><suffix>, in column order, as a peak named <name>.
std::vector<Peak> findPeaks(const TimeSeries& series, const std::string& prefix,
                            const std::string& suffix, const std::string& unit) {
    std::vector<Peak> peaks;
    for (std::size_t c = 0; c < series.columns.size(); ++c) {
        const std::string& column = series.columns[c];
        if (column.size() <= prefix.size() + suffix.size() || !startsWith(column, prefix) ||
            !endsWith(column, suffix))
            continue;
        const std::vector<double> values = series.getColumn(static_cast<int>(c));
        const PeakLocation at = findPeak(values);
        peaks.push_back(
            {column.substr(prefix.size(), column.size() - prefix.size() - suffix.size()), column,
             unit, values[at.index], series.rows[at.index][0], at.place});
    }
    return peaks;
}

// The displacement of the point whose vehicle-frame coordinates are the columns <prefix>.x|y|z.
std::optional<Displacement> findDisplacement(const TimeSeries& series, const std::string& prefix) {
    int axes[3];
    const char* names[] = {".x", ".y", ".z"};
    for (int i = 0; i < 3; ++i)
        if ((axes[i] = series.findColumn(prefix + names[i])) < 0) return std::nullopt;
    const auto calcOffset = [&](std::size_t row, double* d) {
        for (int i = 0; i < 3; ++i) d[i] = series.rows[row][axes[i]] - series.rows[0][axes[i]];
        return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    };
    std::vector<double> distance;
    double d[3];
    for (std::size_t r = 0; r < series.rows.size(); ++r) distance.push_back(calcOffset(r, d));
    Displacement out;
    out.columns = prefix + ".x, .y, .z";
    const PeakLocation at = findPeak(distance);
    out.peak_m = distance[at.index];
    out.peak_time_s = series.rows[at.index][0];
    out.peak_place = at.place;
    out.final_m = calcOffset(series.rows.size() - 1, out.final_xyz_m);
    out.final_time_s = series.rows.back()[0];
    return out;
}

std::optional<Displacement> findHeadDisplacement(const TimeSeries& series, const TimeSeries& poses,
                                                 const std::vector<std::string>& simulated) {
    const std::string head = "H";
    std::optional<Displacement> d = findDisplacement(series, "segment." + head);
    const bool simulatedHead =
        std::find(simulated.begin(), simulated.end(), head) != simulated.end();
    if (!d && simulatedHead && poses.rows.size() == series.rows.size()) {
        d = findDisplacement(poses, "seg." + head);
        if (d) d->columns = "poses.csv " + d->columns;
    }
    if (d) d->segment = head;
    return d;
}

}  // namespace

RunPeaks findRunPeaks(const TimeSeries& series, const TimeSeries& poses,
                      const std::vector<std::string>& simulated_segments) {
    RunPeaks p;
    if (series.rows.empty()) return p;
    p.belts = findPeaks(series, "belt.", ".max_force", "N");
    p.plane_contacts = findPeaks(series, "contact.", ".force", "N");
    p.segment_contacts = findPeaks(series, "segment_contact.", ".force", "N");
    p.accelerometers = findPeaks(series, "accel.", ".resultant_g", "g");
    p.muscles = findPeaks(series, "muscle.", ".force", "N");
    p.head = findHeadDisplacement(series, poses, simulated_segments);
    return p;
}

}  // namespace atb::sim
