#pragma once
// One complete muscle in a Simbody system: the force element with its states, the event that
// switches its recruitment, and its clasp-knife reflex.

#include "simbody_headers.h"

#include "muscle/clasp_knife_reflex.h"
#include "muscle/muscle_force.h"

namespace atb::muscle {

struct AddedMuscle {
    const MuscleForceImpl& force;
    const ClaspKnifeReflex& reflex;
};

// The system owns what is added; the references stay valid as long as it lives.
AddedMuscle addMuscle(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
                      const body::BodyKinematicsCache& kinematics, MuscleForceConfig config);

}  // namespace atb::muscle
