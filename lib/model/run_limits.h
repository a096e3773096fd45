#pragma once
// A run's budget, part of the simulation settings (simulation.max_wall_time, max_steps,
// min_step, max_output_rows). docs/guarantees.md lists them with their defaults.

namespace atb {

struct RunLimits {
    double max_wall_time_s = 3600;  // the integration's wall-clock time
    long max_steps = 10000000;      // integrator steps in all
    // A stall: the mean step over RunBudget::kStallWindowSteps steps is below this.
    double min_step_s = 1e-10;
    long max_output_rows = 1000000;  // rows of timeseries.csv, the t = 0 row included
};

}  // namespace atb
