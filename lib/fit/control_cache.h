#pragma once
// The control case's runs, shared by the evaluations of a fit: a control that the free
// parameters do not change (a muscle parameter, when the control has no muscles) runs once.
// The key is the control's fully resolved experiment text, so a parameter that does change it
// (a joint stiffness, say) gets a run of its own. Safe to use from several threads: one of them
// runs a missing control while the others wanting it wait.

#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "model/experiment.h"
#include "sim/simulation.h"

namespace atb::fit {

class ControlCache {
public:
    using Result = std::shared_ptr<const sim::SimulationResult>;

    // The control's result, run now if no earlier call ran the same control.
    Result get(const Experiment& control);
    int getRunCount() const;

private:
    mutable std::mutex m_mutex;
    std::map<std::string, std::shared_future<Result>> m_runs;
};

}  // namespace atb::fit
