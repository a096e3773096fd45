#include "env/unloading_memory.h"

#include <utility>

namespace atb::env {

using Memories = SimTK::Value<std::vector<UnloadingMemory>>;

void UnloadingMemoryVariable::allocate(SimTK::State& s, std::vector<UnloadingMemory> initial) const {
    // The memory changes forces (Dynamics); its update needs the deflections (Position).
    m_index = s.allocateAutoUpdateDiscreteVariable(m_forces.getMySubsystemIndex(),
                                                   SimTK::Stage::Dynamics,
                                                   new Memories(std::move(initial)),
                                                   SimTK::Stage::Position);
}

const std::vector<UnloadingMemory>& UnloadingMemoryVariable::get(const SimTK::State& s) const {
    return Memories::downcast(s.getDiscreteVariable(m_forces.getMySubsystemIndex(), m_index));
}

void UnloadingMemoryVariable::setUpdate(const SimTK::State& s, std::vector<UnloadingMemory> next) const {
    const SimTK::SubsystemIndex sx = m_forces.getMySubsystemIndex();
    Memories::updDowncast(s.updDiscreteVarUpdateValue(sx, m_index)) = std::move(next);
    s.markDiscreteVarUpdateValueRealized(sx, m_index);
}

bool needsUnloadingMemory(const Unloading& unloading) {
    return unloading.r_factor || unloading.spike;
}

}  // namespace atb::env
