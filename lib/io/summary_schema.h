#pragma once
// The keys of a run's summary.json (docs/outputs-summary.md): the run's own, each muscle's, each
// metric's or comparison's and the peaks'. sim/run_outputs.cpp and sim/peaks_report.cpp write the
// file with these and plot/run_folder_reader.cpp reads it with them, so a key is named here once
// and writer and reader cannot drift apart.

#include <string>

namespace atb::io {

struct SummaryKeys {
    std::string experiment;
    std::string description;
    std::string source_file;
    std::string status;
    std::string error;
    std::string requested_duration_s;
    std::string simulated_time_s;
    std::string wall_time_s;
    std::string integrator_steps;
    std::string realizations;
    std::string integrator_work;
    std::string muscles;
    std::string metrics;
    std::string peaks;
    std::string warnings;
    std::string control;      // the control case's own summary
    std::string comparisons;  // the comparisons' values, as the metrics'
};

// A muscle of `muscles`.
struct SummaryMuscleKeys {
    std::string id;
    std::string fscale_N;
    std::string peak_force_N;
    std::string clasp_knife_trips;
    std::string note;
};

// The parts of `integrator_work` (sim/integrator_work_json.cpp): every integrator's attempts,
// Simbody's projections, and the implicit-damping integrator's realizations by purpose (under
// realizations_by_purpose, those below Stage::Acceleration under partial_realizations_by_purpose)
// and its other work.
struct SummaryIntegratorWorkKeys {
    std::string attempts;
    std::string rejected_attempts;
    std::string error_test_failures;
    std::string projections;
    std::string realizations_by_purpose;
    std::string partial_realizations_by_purpose;  // below Stage::Acceleration, the same parts
    std::string accepted_stages;
    std::string rejected_stages;
    std::string step_ends;
    std::string outputs;
    std::string event_brackets;
    std::string retaken_steps;
    std::string after_events;
    std::string corner_steps;
    std::string force_jacobian_refreshes;
    std::string mass_matrix_refreshes;
    std::string events;
};

// A metric of `metrics` or a comparison of `comparisons` (under its name).
struct SummaryMetricKeys {
    std::string value;
    std::string unit;
    std::string peak_at;
    std::string peak_note;
    std::string reference;
    std::string reference_note;
    std::string note;
    std::string difference_of;
};

// The parts of `peaks` (sim/peaks_report.cpp), a peak's keys and the head displacement's; a peak
// gives its value, unit, peak_at and note under the metrics' keys.
struct SummaryPeakKeys {
    std::string belts;
    std::string plane_contacts;
    std::string segment_contacts;
    std::string accelerometers;
    std::string muscles;
    std::string head_displacement;
    std::string name;
    std::string quantity;
    std::string time_s;
    std::string segment;
    std::string peak;
    std::string peak_time_s;
    std::string final;
    std::string final_xyz;
    std::string final_time_s;
};

const SummaryKeys& getSummaryKeys();
const SummaryIntegratorWorkKeys& getSummaryIntegratorWorkKeys();
const SummaryMuscleKeys& getSummaryMuscleKeys();
const SummaryMetricKeys& getSummaryMetricKeys();
const SummaryPeakKeys& getSummaryPeakKeys();

}  // namespace atb::io
