#pragma once
// Seating a posed body (posture.seat_on): the whole body is translated in Ground's x-z plane
// until its deepest penetration into each named plane equals -clearance, so it starts resting
// on the seat pan and back with no initial penetration.

#include "model/experiment.h"

namespace atb::sim {

// The posture with its base position moved; unchanged without posture.seating. Throws
// InputError if a seating plane has no contact or is not fixed in the vehicle, or if the body
// cannot be placed (e.g. two parallel planes).
Posture calcSeatedPosture(const Experiment& experiment);

}  // namespace atb::sim
