#pragma once
// Integrates a ModelSystem over the experiment's duration, sampling outputs at every output
// interval, and evaluates the metrics. An integrator failure ends the run with what was
// computed so far and the error.

#include <functional>
#include <string>
#include <vector>

#include "sim/metrics.h"
#include "sim/model_system.h"
#include "sim/time_series.h"

namespace atb::sim {

struct RunStatistics {
    double simulated_s = 0;
    double wall_s = 0;
    long steps = 0;
    long realizations = 0;                                  // to Stage::Acceleration
    long partial_realizations = 0;                          // below it (sim/stepper.h)
    std::vector<std::pair<std::string, int>> reflex_trips;  // muscle id, clasp-knife trips
};

struct SimulationResult {
    bool completed = false;
    std::string error;
    TimeSeries series;
    TimeSeries poses;  // the same rows' segment poses and belt paths (sim/pose_sampler.h)
    RunStatistics statistics;
    std::vector<MetricValue> metrics;
    std::vector<std::string> warnings;
};

// Called after each output row with the simulated time.
using ProgressCallback = std::function<void(double time_s)>;

SimulationResult runSimulation(const ModelSystem& model, const ProgressCallback& progress = {});

}  // namespace atb::sim
