#pragma once
// What an integrator's run cost besides its steps and realizations: its attempts and, for the
// implicit-damping integrator (sim/implicit_damping_integrator.h), where its realizations went
// and how often it formed its matrices. Carried into RunStatistics (sim/simulation.h),
// summary.json's `integrator_work` (docs/outputs-summary.md) and `atb bench --integrators`.

#include <optional>
#include <string>

namespace atb::sim {

// The implicit-damping integrator's realizations (to Stage::Acceleration) by purpose; they add
// up to its realizations.
struct RealizationCounts {
    long accepted_stages = 0;  // the stages of the attempts that were accepted
    long rejected_stages = 0;  // the stages of the attempts the error test rejected
    long step_ends = 0;        // the accepted steps' ends, and the initial state
    long outputs = 0;          // output times inside a step: its interpolated states
    long event_brackets = 0;   // the interpolated states that localize an event
    long retaken_steps = 0;    // stages and end of the steps re-taken to an event's bracket
    long after_events = 0;     // the states the event handlers changed

    long getTotal() const;
};

struct ImplicitDampingWork {
    RealizationCounts realizations;
    // Realizations that stopped below Stage::Acceleration, not in `realizations`: the output
    // times and event brackets whose columns and witnesses need no accelerations.
    RealizationCounts partial_realizations;
    long rejected_attempts = 0;
    long corner_steps = 0;              // steps ended at a corner of a stiff force law
    long force_jacobian_refreshes = 0;  // the force elements' D and K blocks formed
    long mass_matrix_refreshes = 0;     // M (calcM) and the constraint rows formed
    long events = 0;                    // event handlings
};

struct IntegratorWork {
    long attempts = 0;                // steps attempted: the accepted and the rejected ones
    long error_test_failures = 0;     // attempts rejected by the error test
    std::optional<long> projections;  // Simbody's integrators: Q and U projections that moved y
    std::optional<ImplicitDampingWork> implicit_damping;  // the implicit-damping integrators
};

// One line for `atb bench`: the rejected attempts, and for the implicit-damping integrator the
// realizations by purpose, its corner steps, refreshes and events.
std::string describeIntegratorWork(const IntegratorWork& work, long steps);

}  // namespace atb::sim
