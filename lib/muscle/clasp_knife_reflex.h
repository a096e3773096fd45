#pragma once
// The Golgi tendon organ's clasp-knife reflex (report section IV.C): a normalised force rise
// faster than 50 FMAX/s sets the muscle's latch, after which its force is 0. The rise is the
// filtered-force estimate (f - phi)/tau_f, so the event is localised by the integrator rather
// than sampled per call as in the listing. With a release time, a second crossing clears it.

#include "simbody_headers.h"

#include "muscle/muscle_force.h"

namespace atb::muscle {

class ClaspKnifeReflex : public SimTK::TriggeredEventHandler {
public:
    explicit ClaspKnifeReflex(const MuscleForceImpl& muscle);

    // Witness: the rise rate minus the threshold while unlatched; while latched, the time
    // until release (or -1 if the latch holds for ever). Rising crossings fire.
    SimTK::Real getValue(const SimTK::State& s) const override;
    void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& shouldTerminate) const override;

    int getNumberOfTrips() const { return m_trips; }

private:
    const MuscleForceImpl& m_muscle;
    mutable int m_trips = 0;
};

}  // namespace atb::muscle
