#pragma once
// The keys of a run's summary.json (docs/outputs-summary.md): the run's own, each muscle's and each
// metric's or comparison's. sim/run_outputs.cpp writes the file with these and
// plot/run_folder_reader.cpp reads it with them, so a key is named here once and writer and reader
// cannot drift apart.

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

const SummaryKeys& getSummaryKeys();
const SummaryMuscleKeys& getSummaryMuscleKeys();
const SummaryMetricKeys& getSummaryMetricKeys();

}  // namespace atb::io
