#pragma once
// The F.9 memories (env/unloading_law.h) of one force element's contact pairs or belt spans, kept
// in the Simbody State as one step variable (env/step_variable.h): forces read the memory of the
// step start and the element's realizePosition computes the update from the current deflections,
// ATB's once-per-step update of its unloading memory.

#include <vector>

#include "simbody_headers.h"

#include "env/step_variable.h"
#include "env/unloading_law.h"

namespace atb::env {

using UnloadingMemoryVariable = StepVariable<std::vector<UnloadingMemory>>;

// Whether the rule needs a memory: an R function or a spike (without them it is elastic).
bool needsUnloadingMemory(const Unloading& unloading);

}  // namespace atb::env
