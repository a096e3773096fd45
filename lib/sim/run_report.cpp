#include "sim/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

std::string formatMetrics(const std::vector<MetricValue>& metrics, const std::string& title) {
    if (metrics.empty()) return "";
    std::size_t width = 8;
    for (const MetricValue& m : metrics) width = std::max(width, m.name.size() + 2);
    std::string out = "  " + pad(title, width) + pad("value", 14) + pad("report", 12) + "\n";
    for (const MetricValue& m : metrics) {
        out += "  " + pad(m.name, width) + pad(format("%.4g", m.value), 14) +
               pad(m.reference ? format("%.4g", *m.reference) : "", 12);
        if (!m.reference_note.empty()) out += m.reference_note;
        if (!m.note.empty()) out += " (" + m.note + ")";
        out += "\n";
    }
    return out;
}

std::string formatCase(const Experiment& e, const SimulationResult& r) {
    std::string out = e.name + ": " + (r.completed ? "completed" : "FAILED") + ", " +
                      format("%.3f", r.statistics.simulated_s) + " s simulated in " +
                      format("%.2f", r.statistics.wall_s) + " s wall, " +
                      std::to_string(r.statistics.steps) + " integrator steps\n";
    if (!r.completed) out += "  error: " + r.error + "\n";
    out += formatMetrics(r.metrics, "metric");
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
                            const std::vector<MetricValue>& comparisons, const std::string& folder) {
    std::string out = formatCase(main.experiment, main.result);
    if (control) out += formatCase(control->experiment, control->result);
    out += formatMetrics(comparisons, "comparison (control - case)");
    out += "  results: " + folder + "/ (timeseries.csv, summary.json, experiment.resolved.yaml" +
           (control ? ", control/" : "") + ")\n";
    return out;
}

}  // namespace atb::sim
