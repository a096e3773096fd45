#pragma once
// Switches a muscle's recruitment between rising, falling and holding: when a moving
// recruitment reaches its command it is set exactly onto it and holds; when the command changes
// (after the delay DEL, under reciprocal inhibition, after a clasp-knife release) it moves again
// at 1/RECTIM. Between events the recruitment rate is constant, so the report's ramp is exact.

#include "simbody_headers.h"

#include "muscle/muscle_force.h"

namespace atb::muscle {

class RecruitmentEvent : public SimTK::TriggeredEventHandler {
public:
    explicit RecruitmentEvent(const MuscleForceImpl& muscle);

    SimTK::Real getValue(const SimTK::State& s) const override {
        return m_muscle.calcRecruitmentWitness(s);
    }
    void handleEvent(SimTK::State& s, SimTK::Real, bool& shouldTerminate) const override {
        m_muscle.updateRecruitmentDirection(s);
        shouldTerminate = false;
    }

private:
    const MuscleForceImpl& m_muscle;
};

}  // namespace atb::muscle
