#pragma once
// The report's origin/insertion sensitivity (VII.B): a muscle attachment point P moves along
// the line from a joint centre J through P, by a fraction of its distance |P - J|.

#include <string>

#include "model/experiment.h"
#include "model/vector3.h"
#include "study/study.h"

namespace atb::study {

// J + (1 + fraction) (P - J): away from J for fraction > 0, towards it for fraction < 0.
Vector3 calcDisplacedPoint(const Vector3& p_S_P, const Vector3& p_S_J, double fraction);

// The centre of `joint` in the frame of `segment` ("ground" for Ground) with the body in the
// experiment's posture: read from the joint for its own two segments, otherwise carried over
// through the posture's segment poses.
Vector3 calcJointCentreIn(const Experiment& experiment, const Joint& joint,
                          const std::string& segment);

// Moves the origin (first path point) and insertion (last) of each listed muscle; via points
// stay. The rest lengths follow, as they are taken from the path in the initial posture.
void displaceAttachments(Experiment& experiment, const AttachmentDisplacement& displacement);

}  // namespace atb::study
