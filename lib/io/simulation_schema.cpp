#include "io/simulation_schema.h"

#include "io/experiment_schema.h"

namespace atb::io {

const SimulationKeys& getSimulationKeys() {
    static const SimulationKeys keys{"integrator", "duration",   "output_interval",
                                     "fixed_step", "step_floor", "max_wall_time",
                                     "max_steps",  "min_step",   "max_output_rows"};
    return keys;
}

std::string getSimulationPath(const std::string& key) {
    return getExperimentKeys().simulation + "." + key;
}

const std::vector<SimulationField>& getSimulationFields() {
    using Kind = SimulationField::Kind;
    using S = SimulationSettings;
    const SimulationKeys& keys = getSimulationKeys();
    static const std::vector<SimulationField> fields{
        {keys.duration, Kind::PositiveTime, 0, 0, [](const S& s) { return s.duration_s; },
         [](S& s, double x) { s.duration_s = x; }, nullptr},
        {keys.output_interval, Kind::PositiveTime, 0, 0,
         [](const S& s) { return s.output_interval_s; },
         [](S& s, double x) { s.output_interval_s = x; }, nullptr},
        {"accuracy", Kind::Number, 1e-12, 0.1, [](const S& s) { return s.accuracy; },
         [](S& s, double x) { s.accuracy = x; }, nullptr},
        {"max_step", Kind::PositiveTime, 0, 0, [](const S& s) { return s.max_step_s; },
         [](S& s, double x) { s.max_step_s = x; }, [](const S& s) { return s.max_step_s > 0; }},
        {keys.fixed_step, Kind::PositiveTime, 0, 0, [](const S& s) { return s.fixed_step_s; },
         [](S& s, double x) { s.fixed_step_s = x; }, [](const S& s) { return s.fixed_step_s > 0; }},
        {keys.step_floor, Kind::PositiveTime, 0, 0, [](const S& s) { return s.step_floor_s; },
         [](S& s, double x) { s.step_floor_s = x; }, [](const S& s) { return s.step_floor_s > 0; }},
        {keys.max_wall_time, Kind::PositiveTime, 0, 0,
         [](const S& s) { return s.limits.max_wall_time_s; },
         [](S& s, double x) { s.limits.max_wall_time_s = x; }, nullptr},
        {keys.max_steps, Kind::Count, 1, 1e15,
         [](const S& s) { return static_cast<double>(s.limits.max_steps); },
         [](S& s, double x) { s.limits.max_steps = static_cast<long>(x); }, nullptr},
        {keys.min_step, Kind::NonNegativeTime, 0, 0, [](const S& s) { return s.limits.min_step_s; },
         [](S& s, double x) { s.limits.min_step_s = x; }, nullptr},
        {keys.max_output_rows, Kind::Count, 2, 1e12,
         [](const S& s) { return static_cast<double>(s.limits.max_output_rows); },
         [](S& s, double x) { s.limits.max_output_rows = static_cast<long>(x); }, nullptr},
    };
    return fields;
}

}  // namespace atb::io
