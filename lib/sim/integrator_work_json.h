#pragma once
// summary.json's `integrator_work` (docs/outputs-summary.md) from a run's IntegratorWork.

#include "io/json_writer.h"
#include "sim/integrator_work.h"

namespace atb::sim {

// `steps`: the run's accepted steps (rejected_attempts = attempts - steps).
io::JsonValue makeIntegratorWorkJson(const IntegratorWork& work, long steps);

}  // namespace atb::sim
