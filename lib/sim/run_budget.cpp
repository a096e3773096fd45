#include "sim/run_budget.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "io/simulation_schema.h"
#include "model/input_error.h"

namespace atb::sim {

namespace {

template <typename... Values>
std::string format(const char* pattern, Values... values) {
    char text[320];
    std::snprintf(text, sizeof text, pattern, static_cast<double>(values)...);
    return text;
}

}  // namespace

double calcOutputRows(const SimulationSettings& settings) {
    return std::round(settings.duration_s / settings.output_interval_s) + 1;
}

void checkOutputSize(const SimulationSettings& settings, std::size_t columns) {
    const double rows = calcOutputRows(settings);
    if (rows > settings.limits.max_output_rows)
        throw InputError(
            format("the run would write %.4g output rows (duration %g s / output interval %g s), "
                   "more than ",
                   rows, settings.duration_s, settings.output_interval_s) +
            io::getSimulationPath(io::getSimulationKeys().max_output_rows) +
            format(" = %.0f", settings.limits.max_output_rows));
    const double bytes = rows * static_cast<double>(columns) * kBytesPerOutputValue;
    if (bytes > kMaxOutputBytes)
        throw InputError(
            format("the output would take about %.3g GB (%.4g rows x %.0f columns), more than the "
                   "limit of %g GB: choose a longer output interval or a shorter duration",
                   bytes / 1e9, rows, columns, kMaxOutputBytes / 1e9));
}

RunBudget::RunBudget(const RunLimits& limits, double duration_s)
    : m_limits(limits), m_duration_s(duration_s), m_start(std::chrono::steady_clock::now()) {}

void RunBudget::checkProgress(long steps, double time_s) {
    checkProgressAt(
        steps, time_s,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count());
}

void RunBudget::checkProgressAt(long steps, double time_s, double wall_s) {
    const io::SimulationKeys& keys = io::getSimulationKeys();  // a path is built only to fail
    if (wall_s > kProjectAfter_s) {
        const double projected_s = time_s > 0 ? wall_s * m_duration_s / time_s : INFINITY;
        if (projected_s > m_limits.max_wall_time_s)
            throw RunBudgetExceeded(
                format("run budget: at its pace so far (t = %.6g s after %.1f s of wall-clock "
                       "time) the run would need %.3g s to reach %g s, more than ",
                       time_s, wall_s, projected_s, m_duration_s) +
                io::getSimulationPath(keys.max_wall_time) +
                format(" = %g s", m_limits.max_wall_time_s));
    }
    if (wall_s > m_limits.max_wall_time_s)
        throw RunBudgetExceeded(format("run budget: %.1f s of wall-clock time used (", wall_s) +
                                io::getSimulationPath(keys.max_wall_time) +
                                format(" = %g s) at t = %.6g s", m_limits.max_wall_time_s, time_s));
    if (steps > m_limits.max_steps)
        throw RunBudgetExceeded(format("run budget: %.0f integrator steps taken (", steps) +
                                io::getSimulationPath(keys.max_steps) +
                                format(" = %.0f) at t = %.6g s", m_limits.max_steps, time_s));
    if (steps - m_windowSteps < kStallWindowSteps) return;
    const double mean_s = (time_s - m_windowTime_s) / static_cast<double>(steps - m_windowSteps);
    if (mean_s < m_limits.min_step_s)
        throw RunBudgetExceeded(
            format("the integration stalled at t = %.6g s: its mean step over the last "
                   "%.0f steps was %.3g s, below ",
                   time_s, steps - m_windowSteps, mean_s) +
            io::getSimulationPath(keys.min_step));
    m_windowSteps = steps;
    m_windowTime_s = time_s;
}

}  // namespace atb::sim
