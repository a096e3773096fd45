#pragma once
// The budget of one run (RunLimits): checked up front against the output the settings imply
// (rows, memory), and during the integration against wall-clock time, integrator steps and
// stalls. A stepping loop calls checkProgress() at least every kStepsPerCheck integrator steps;
// an exhausted budget throws RunBudgetExceeded, which ends the run as failed with that reason
// and the rows computed so far.

#include <chrono>
#include <cstddef>
#include <stdexcept>

#include "model/experiment.h"

namespace atb::sim {

class RunBudgetExceeded : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bytes per output value: the stored double and its CSV text.
constexpr double kBytesPerOutputValue = 32;
// The most memory the output may take (rows x columns x kBytesPerOutputValue).
constexpr double kMaxOutputBytes = 2e9;

// Rows the settings imply (one per output interval plus the t = 0 row), as a double so that
// absurd settings (1e-300 s intervals) do not overflow.
double calcOutputRows(const SimulationSettings& settings);

// Throws InputError (with the numbers) if the output would exceed max_output_rows or
// kMaxOutputBytes.
void checkOutputSize(const SimulationSettings& settings, std::size_t columns);

class RunBudget {
public:
    // Integrator steps between two checks (Integrator::setInternalStepLimit).
    static constexpr int kStepsPerCheck = 100;
    // Steps over which the mean step is compared with min_step.
    static constexpr long kStallWindowSteps = 1000;

    // Wall-clock time after which the run's pace is projected to its end.
    static constexpr double kProjectAfter_s = 10;

    // The wall clock starts here; duration_s is the simulated time the run is to reach.
    RunBudget(const RunLimits& limits, double duration_s);

    // Throws RunBudgetExceeded if the run has used its time or steps, has stalled, or, after
    // kProjectAfter_s, would at its pace so far need more than max_wall_time to reach its end.
    void checkProgress(long steps, double time_s);
    // The same at a given wall-clock time since the start.
    void checkProgressAt(long steps, double time_s, double wall_s);

private:
    RunLimits m_limits;
    double m_duration_s;
    std::chrono::steady_clock::time_point m_start;
    long m_windowSteps = 0;
    double m_windowTime_s = 0;
};

}  // namespace atb::sim
