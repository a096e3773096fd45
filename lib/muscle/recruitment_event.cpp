#include "muscle/recruitment_event.h"

namespace atb::muscle {

RecruitmentEvent::RecruitmentEvent(const MuscleForceImpl& muscle)
    : SimTK::TriggeredEventHandler(SimTK::Stage::Dynamics), m_muscle(muscle) {
    getTriggerInfo().setTriggerOnRisingSignTransition(true);
    getTriggerInfo().setTriggerOnFallingSignTransition(false);
}

}  // namespace atb::muscle
