#include "env/unloading_memory.h"

namespace atb::env {

bool needsUnloadingMemory(const Unloading& unloading) {
    return unloading.r_factor || unloading.spike;
}

}  // namespace atb::env
