#include "muscle/muscle.h"

#include "muscle/recruitment_event.h"

namespace atb::muscle {

AddedMuscle addMuscle(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
                      const body::BodyKinematicsCache& kinematics, MuscleForceConfig config) {
    auto* force = new MuscleForceImpl(forces, kinematics, std::move(config));
    SimTK::Force::Custom(forces, force);  // the force element owns the implementation
    system.addEventHandler(new RecruitmentEvent(*force));
    auto* reflex = new ClaspKnifeReflex(*force);
    system.addEventHandler(reflex);
    return {*force, *reflex};
}

}  // namespace atb::muscle
