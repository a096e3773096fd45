#include "io/muscle_parameter_schema.h"

namespace atb::io {

std::vector<std::string> MuscleParameterPartKeys::getAll() const { return {all, groups, muscles}; }

const MuscleModelKeys& getMuscleModelKeys() {
    static const MuscleModelKeys keys{"variant", "start_recruited"};
    return keys;
}

const MuscleParameterPartKeys& getMuscleParameterParts() {
    static const MuscleParameterPartKeys keys{"all", "groups", "muscles"};
    return keys;
}

const std::vector<MuscleNumberField>& getMuscleNumberFields() {
    static const std::vector<MuscleNumberField> fields{
        {"ftyp1", Dimension::Dimensionless, 0, 100, true, "",
         [](const MuscleSpec& m) -> std::optional<double> { return m.motor_units.ftyp1_percent; },
         [](MuscleSpec& m, double x) { m.motor_units.ftyp1_percent = x; }, true},
        {"fmu", Dimension::Dimensionless, 0, 100, true, "",
         [](const MuscleSpec& m) -> std::optional<double> { return m.motor_units.fmu_percent; },
         [](MuscleSpec& m, double x) { m.motor_units.fmu_percent = x; }, true},
        {"rectim", Dimension::Time, 0, 0, false, "RECTIM must be > 0 s",
         [](const MuscleSpec& m) -> std::optional<double> { return m.motor_units.rectim_s; },
         [](MuscleSpec& m, double x) { m.motor_units.rectim_s = x; }, true},
        {"del", Dimension::Time, 0, 0, true, "DEL must be >= 0 s",
         [](const MuscleSpec& m) -> std::optional<double> { return m.motor_units.del_s; },
         [](MuscleSpec& m, double x) { m.motor_units.del_s = x; }, true},
        {"rest_length", Dimension::Length, kMinRestLength_m, 0, true,
         "rest length must be at least 1 mm", [](const MuscleSpec& m) { return m.rest_length_m; },
         [](MuscleSpec& m, double x) { m.rest_length_m = x; }, true},
        {"pre_strain", Dimension::Dimensionless, -0.9, 10, true, "",
         [](const MuscleSpec& m) { return m.pre_strain; },
         [](MuscleSpec& m, double x) { m.pre_strain = x; }, true},
        {"latch_release", Dimension::Time, 0, 0, false, "latch release time must be > 0 s",
         [](const MuscleSpec& m) { return m.latch_release_s; },
         [](MuscleSpec& m, double x) { m.latch_release_s = x; }, true},
        {"clasp_knife_rate", Dimension::Rate, 0, 0, false, "must be > 0 /s",
         [](const MuscleSpec& m) -> std::optional<double> { return m.clasp_knife_rate_per_s; },
         [](MuscleSpec& m, double x) { m.clasp_knife_rate_per_s = x; }, true},
        {"fscale_factor", Dimension::Dimensionless, 0, 100, true, "",
         [](const MuscleSpec& m) -> std::optional<double> { return m.fscale_factor; },
         [](MuscleSpec& m, double x) { m.fscale_factor = x; }, false},
    };
    return fields;
}

}  // namespace atb::io
