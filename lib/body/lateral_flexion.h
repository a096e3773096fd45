#pragma once
// Lateral bending angles that do not mix in the other rotations, for explaining the 2 g lateral
// run: ATB's z-y-x roll of a segment that also yaws and pitches is not its sideways lean.
// Frames follow ATB: x forward, y right, z down (standing). Both angles are positive in the
// sense of a positive ATB roll (a rotation about +x, which turns z towards -y: a segment above
// the joint leans to the right, +y).

#include "simbody_headers.h"

namespace atb::body {

// The lateral flexion of a joint from R_PD, the distal frame's axes in the proximal frame (its
// columns): the angle of the distal z axis in the proximal y-z plane,
//     atan2(-z_D . y_P, z_D . z_P),
// in (-pi, pi]. A rotation by a about the proximal x axis gives a, after any rotation about the
// proximal y axis (flexion) too; a rotation about the proximal y or z axis alone (flexion,
// torsion) gives 0.
double calcLateralFlexionAngle(const SimTK::Rotation& R_PD);

// The lateral tilt of a segment from R_VS, its axes in the vehicle frame: the signed angle of its
// z axis against the vehicle's x-z plane, asin(-z_S . y_V), in [-pi/2, pi/2]. A roll r after
// any pitch gives r; a yaw alone gives 0.
double calcLateralTiltAngle(const SimTK::Rotation& R_VS);

}  // namespace atb::body
