#pragma once
// Where every segment of the body is in Ground for a posture.

#include <map>
#include <string>

#include "simbody_headers.h"

#include "model/body.h"
#include "model/experiment.h"

namespace atb::body {

// X_GS of every segment: orientations from the posture (segments it does not list stay parallel
// to Ground, the standing reference), positions chained through the joint centres outwards from
// the base, then all moved so that the positioned segment's (default: the base's) centre of mass
// is at posture.p_G_base_m. Joint centres coincide exactly.
std::map<std::string, SimTK::Transform> calcSegmentPoses(const Body& body, const Posture& posture,
                                                         const std::string& base);

}  // namespace atb::body
