#include "body/joint_lock_law.h"

#include <algorithm>
#include <cmath>

namespace atb::body {

bool calcNextLocked(bool locked, const JointLockInputs& in, const JointLock& lock) {
    return calcLockWitness(locked, in, lock) > 0 ? !locked : locked;
}

double calcLockWitness(bool locked, const JointLockInputs& in, const JointLock& lock) {
    if (locked) return std::abs(in.lock_moment_Nm) / lock.lock_torque_Nm - 1;
    return std::min(1 - std::abs(in.passive_torque_Nm) / lock.unlock_torque_Nm,
                    1 - std::abs(in.speed_rad_per_s) / lock.unlock_speed_rad_per_s);
}

}  // namespace atb::body
