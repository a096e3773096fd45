#pragma once
// The F.9 memories (env/unloading_law.h) of one force element's contact pairs or belt spans, kept
// in the Simbody State as one auto-update discrete variable (shared/notes/simbody-3.7-notes.md
// section 1). Forces read the memory of the step start; the element's realizePosition computes
// the update from the current deflections, and the integrator swaps it in at the start of every
// step: ATB's once-per-step update of its unloading memory.

#include <vector>

#include "simbody_headers.h"

#include "env/unloading_law.h"

namespace atb::env {

class UnloadingMemoryVariable {
public:
    explicit UnloadingMemoryVariable(const SimTK::GeneralForceSubsystem& forces) : m_forces(forces) {}

    // From the element's realizeTopology(); one memory per pair or span.
    void allocate(SimTK::State& s, std::vector<UnloadingMemory> initial) const;

    // The memories of the current step.
    const std::vector<UnloadingMemory>& get(const SimTK::State& s) const;

    // The memories for the next step, computed from a State realized to Stage::Position.
    void setUpdate(const SimTK::State& s, std::vector<UnloadingMemory> next) const;

private:
    const SimTK::GeneralForceSubsystem& m_forces;
    mutable SimTK::DiscreteVariableIndex m_index;  // allocated in realizeTopology()
};

// Whether the rule needs a memory: an R function or a spike (without them it is elastic).
bool needsUnloadingMemory(const Unloading& unloading);

}  // namespace atb::env
