#include "io/summary_schema.h"

namespace atb::io {

const SummaryKeys& getSummaryKeys() {
    static const SummaryKeys keys{"experiment",       "description",     "source_file",
                                  "status",           "error",           "requested_duration_s",
                                  "simulated_time_s", "wall_time_s",     "integrator_steps",
                                  "realizations",     "integrator_work", "muscles",
                                  "metrics",          "peaks",           "warnings",
                                  "control",          "comparisons"};
    return keys;
}

const SummaryIntegratorWorkKeys& getSummaryIntegratorWorkKeys() {
    static const SummaryIntegratorWorkKeys keys{"attempts",
                                                "rejected_attempts",
                                                "error_test_failures",
                                                "projections",
                                                "realizations_by_purpose",
                                                "partial_realizations_by_purpose",
                                                "accepted_stages",
                                                "rejected_stages",
                                                "step_ends",
                                                "outputs",
                                                "event_brackets",
                                                "retaken_steps",
                                                "after_events",
                                                "corner_steps",
                                                "force_jacobian_refreshes",
                                                "mass_matrix_refreshes",
                                                "events"};
    return keys;
}

const SummaryMuscleKeys& getSummaryMuscleKeys() {
    static const SummaryMuscleKeys keys{"id", "fscale_N", "peak_force_N", "clasp_knife_trips",
                                        "note"};
    return keys;
}

const SummaryMetricKeys& getSummaryMetricKeys() {
    static const SummaryMetricKeys keys{"value",     "unit",           "peak_at", "peak_note",
                                        "reference", "reference_note", "note",    "difference_of"};
    return keys;
}

const SummaryPeakKeys& getSummaryPeakKeys() {
    static const SummaryPeakKeys keys{"belts",          "plane_contacts", "segment_contacts",
                                      "accelerometers", "muscles",        "head_displacement",
                                      "name",           "quantity",       "time_s",
                                      "segment",        "peak",           "peak_time_s",
                                      "final",          "final_xyz",      "final_time_s"};
    return keys;
}

}  // namespace atb::io
