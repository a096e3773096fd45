#pragma once
// Conversions between the plain model data and Simbody frames, with ATB's angle convention.

#include "simbody_headers.h"

#include "model/vector3.h"

namespace atb::body {

inline SimTK::Vec3 toVec3(const Vector3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

// ATB yaw, pitch, roll (z-y-x body-fixed sequence, src/ROT.FOR): R = Rz(yaw) Ry(pitch) Rx(roll),
// so a frame pitched +a has its z axis tilted towards +x of its parent.
inline SimTK::Rotation calcRotationFromYpr(const Vector3& ypr_rad) {
    return SimTK::Rotation(SimTK::BodyRotationSequence, ypr_rad[0], SimTK::ZAxis, ypr_rad[1],
                           SimTK::YAxis, ypr_rad[2], SimTK::XAxis);
}

}  // namespace atb::body
