#include "sim/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <regex>

#include "sim/peaks_report.h"

namespace atb::sim {

namespace {

std::string format(const char* fmt, double v) {
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string pad(const std::string& s, std::size_t width) {
    return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

// A metric named <base>_<t>ms (t with 'p' for a decimal point, as the deck metrics are named).
struct TimedName {
    std::string base;
    double t_ms = 0;
};

std::optional<TimedName> splitTimedName(const std::string& name) {
    static const std::regex kTimed("(.+)_([0-9]+(p[0-9]+)?)ms");
    std::smatch m;
    if (!std::regex_match(name, m, kTimed)) return std::nullopt;
    std::string t = m[2];
    std::replace(t.begin(), t.end(), 'p', '.');
    return TimedName{m[1], std::stod(t)};
}

// The metrics that print as a table: those sharing a <base>_<t>ms name with another one, none of
// them with a report value or a note; one row per base (in order of appearance), one column per
// time.
struct MetricTable {
    std::vector<std::string> rows;
    std::vector<double> times_ms;
    std::map<std::pair<std::string, double>, double> values;
    std::map<std::string, std::string> units;  // per row
};

MetricTable collectTable(const std::vector<MetricValue>& metrics) {
    std::map<std::string, int> counts;
    for (const MetricValue& m : metrics)
        if (auto t = splitTimedName(m.name); t && !m.reference && m.note.empty()) ++counts[t->base];
    MetricTable table;
    for (const MetricValue& m : metrics) {
        const auto t = splitTimedName(m.name);
        if (!t || m.reference || !m.note.empty() || counts[t->base] < 2) continue;
        if (std::find(table.rows.begin(), table.rows.end(), t->base) == table.rows.end())
            table.rows.push_back(t->base);
        if (std::find(table.times_ms.begin(), table.times_ms.end(), t->t_ms) ==
            table.times_ms.end())
            table.times_ms.push_back(t->t_ms);
        table.values[{t->base, t->t_ms}] = m.value;
        table.units[t->base] = m.unit;
    }
    std::sort(table.times_ms.begin(), table.times_ms.end());
    return table;
}

std::string formatTable(const MetricTable& table, std::size_t width) {
    std::string out = "  " + pad("at time", width);
    for (double t : table.times_ms) out += pad(format("%gms", t), 11);
    out += "unit\n";
    for (const std::string& row : table.rows) {
        out += "  " + pad(row, width);
        for (double t : table.times_ms) {
            const auto v = table.values.find({row, t});
            out += pad(v == table.values.end() ? "" : format("%.4g", v->second), 11);
        }
        out += table.units.at(row) + "\n";
    }
    return out;
}

std::string formatMetrics(const std::vector<MetricValue>& metrics, const std::string& title) {
    if (metrics.empty()) return "";
    const MetricTable table = collectTable(metrics);
    const auto inTable = [&table](const MetricValue& m) {
        const auto t = splitTimedName(m.name);
        return t && table.values.count({t->base, t->t_ms}) > 0;
    };
    std::size_t width = title.size() + 2;
    for (const MetricValue& m : metrics) width = std::max(width, m.name.size() + 2);
    std::string out = "  " + pad(title, width) + pad("value", 12) + pad("unit", 8) + "report\n";
    for (const MetricValue& m : metrics) {
        if (inTable(m)) continue;
        std::string line =
            "  " + pad(m.name, width) + pad(format("%.4g", m.value), 12) + pad(m.unit, 8) +
            pad(m.reference ? format("%.4g", *m.reference) : "", 10) + m.reference_note;
        if (!m.note.empty()) line += " (" + m.note + ")";
        if (m.peak_place != PeakPlace::Inside)
            line += " (" + describePeakPlace(m.peak_place, m.peak_sense) + ")";
        while (line.back() == ' ') line.pop_back();
        out += line + "\n";
    }
    return table.rows.empty() ? out : out + formatTable(table, width);
}

std::string formatCase(const Experiment& e, const SimulationResult& r) {
    std::string out = e.name + ": " + (r.completed ? "completed" : "FAILED") + ", " +
                      format("%.3f", r.statistics.simulated_s) + " s simulated in " +
                      format("%.2f", r.statistics.wall_s) + " s wall, " +
                      std::to_string(r.statistics.steps) + " integrator steps\n";
    if (!r.completed) out += "  error: " + r.error + "\n";
    out += formatMetrics(r.metrics, "metric");
    out += formatPeaks(findRunPeaks(r.series, r.poses, e.selection.segments));
    std::string tripped;
    int count = 0;
    for (const auto& [id, trips] : r.statistics.reflex_trips)
        if (trips > 0) tripped += (count++ ? ", " : "") + id;
    if (count > 0)
        out += "  clasp-knife reflex tripped in " + std::to_string(count) + " of " +
               std::to_string(r.statistics.reflex_trips.size()) + " muscles: " + tripped + "\n";
    if (!r.warnings.empty()) {
        out += "  " + std::to_string(r.warnings.size()) + " warning(s):\n";
        for (const std::string& w : r.warnings) out += "    " + w + "\n";
    }
    return out;
}

}  // namespace

std::string formatRunReport(const CaseOutput& main, const CaseOutput* control,
                            const std::vector<MetricValue>& comparisons,
                            const std::string& folder) {
    std::string out = formatCase(main.experiment, main.result);
    if (control) out += formatCase(control->experiment, control->result);
    out += formatMetrics(comparisons, "comparison (control - case)");
    out += "  results: " + folder + "/ (timeseries.csv, summary.json, experiment.resolved.yaml" +
           (control ? ", control/" : "") + ")\n";
    return out;
}

}  // namespace atb::sim
