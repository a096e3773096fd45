#include "sim/run_outputs.h"

#include <algorithm>
#include <sstream>

#include "io/csv_writer.h"
#include "io/output_folder.h"
#include "io/summary_schema.h"
#include "sim/geometry_writer.h"
#include "sim/integrator_work_json.h"
#include "sim/peaks_report.h"

namespace atb::sim {

using io::JsonValue;

namespace {

double findPeak(const TimeSeries& series, const std::string& column) {
    const int index = series.findColumn(column);
    double peak = 0;
    for (const std::vector<double>& row : series.rows) peak = std::max(peak, row[index]);
    return peak;
}

JsonValue makeMuscles(const Experiment& e, const SimulationResult& r) {
    const io::SummaryMuscleKeys& keys = io::getSummaryMuscleKeys();
    JsonValue::Array muscles;
    for (std::size_t i = 0; i < e.musculature.muscles.size(); ++i) {
        const MuscleSpec& m = e.musculature.muscles[i];
        JsonValue::Object o{{keys.id, m.id},
                            {keys.fscale_N, m.fscale_N},
                            {keys.peak_force_N, findPeak(r.series, "muscle." + m.id + ".force")}};
        if (i < r.statistics.reflex_trips.size())
            o.emplace_back(keys.clasp_knife_trips, r.statistics.reflex_trips[i].second);
        if (!m.note.empty()) o.emplace_back(keys.note, m.note);
        muscles.emplace_back(std::move(o));
    }
    return JsonValue(std::move(muscles));
}

JsonValue makeMetrics(const std::vector<MetricValue>& values) {
    const io::SummaryMetricKeys& keys = io::getSummaryMetricKeys();
    JsonValue::Object metrics;
    for (const MetricValue& m : values) {
        JsonValue::Object o{{keys.value, m.value}, {keys.unit, m.unit}};
        if (m.peak_place != PeakPlace::Inside) {
            o.emplace_back(keys.peak_at, getPeakPlaceName(m.peak_place));
            o.emplace_back(keys.peak_note, describePeakPlace(m.peak_place, m.peak_sense));
        }
        if (m.reference) o.emplace_back(keys.reference, *m.reference);
        if (!m.reference_note.empty()) o.emplace_back(keys.reference_note, m.reference_note);
        if (!m.note.empty()) o.emplace_back(keys.note, m.note);
        if (!m.difference_of.empty()) o.emplace_back(keys.difference_of, m.difference_of);
        metrics.emplace_back(m.name, JsonValue(std::move(o)));
    }
    return JsonValue(std::move(metrics));
}

}  // namespace

JsonValue makeSummary(const Experiment& e, const SimulationResult& r) {
    const io::SummaryKeys& keys = io::getSummaryKeys();
    JsonValue::Object o{{keys.experiment, e.name},
                        {keys.description, e.description},
                        {keys.source_file, e.source_file},
                        {keys.status, r.completed ? "completed" : "failed"}};
    if (!r.completed) o.emplace_back(keys.error, r.error);
    o.emplace_back(keys.requested_duration_s, e.simulation.duration_s);
    o.emplace_back(keys.simulated_time_s, r.statistics.simulated_s);
    o.emplace_back(keys.wall_time_s, r.statistics.wall_s);
    o.emplace_back(keys.integrator_steps, r.statistics.steps);
    o.emplace_back(keys.realizations, r.statistics.realizations);
    o.emplace_back(keys.integrator_work,
                   makeIntegratorWorkJson(r.statistics.work, r.statistics.steps));
    o.emplace_back(keys.muscles, makeMuscles(e, r));
    o.emplace_back(keys.metrics, makeMetrics(r.metrics));
    o.emplace_back(keys.peaks,
                   makePeaksJson(findRunPeaks(r.series, r.poses, e.selection.segments)));
    o.emplace_back(keys.warnings, JsonValue::fromStrings(r.warnings));
    return JsonValue(std::move(o));
}

JsonValue makePlanSummary(const CaseOutput& main, const CaseOutput* control,
                          const std::vector<MetricValue>& comparisons) {
    JsonValue summary = makeSummary(main.experiment, main.result);
    if (!control) return summary;
    const io::SummaryKeys& keys = io::getSummaryKeys();
    return summary.with(keys.control, makeSummary(control->experiment, control->result))
        .with(keys.comparisons, makeMetrics(comparisons));
}

namespace {

std::string formatCsv(const TimeSeries& series) {
    std::ostringstream csv;
    io::writeCsv(csv, series.columns, series.rows);
    return csv.str();
}

void writeCase(const io::OutputFolder& folder, const std::string& prefix, const CaseOutput& c,
               const JsonValue& summary) {
    folder.writeFile(prefix + "timeseries.csv", formatCsv(c.result.series));
    folder.writeFile(prefix + "geometry.json", makeGeometry(c.experiment).dump() + "\n");
    folder.writeFile(prefix + "poses.csv", formatCsv(c.result.poses));
    folder.writeFile(prefix + "experiment.resolved.yaml", c.resolved_yaml);
    folder.writeFile(prefix + "summary.json", summary.dump() + "\n");
}

}  // namespace

std::string writeRunFolder(io::OutputFolder& folder, const CaseOutput& main,
                           const CaseOutput* control, const std::vector<MetricValue>& comparisons,
                           const JsonValue::Object& extra_summary) {
    if (control)
        writeCase(folder, "control/", *control, makeSummary(control->experiment, control->result));
    JsonValue summary = makePlanSummary(main, control, comparisons);
    for (const auto& [key, value] : extra_summary) summary = summary.with(key, value);
    writeCase(folder, "", main, summary);
    return folder.commit();
}

}  // namespace atb::sim
