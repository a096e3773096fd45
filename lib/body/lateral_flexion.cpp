#include "body/lateral_flexion.h"

#include <algorithm>
#include <cmath>

namespace atb::body {

double calcLateralFlexionAngle(const SimTK::Rotation& R_PD) {
    const SimTK::Vec3 z_D_P = R_PD.z();
    return std::atan2(-z_D_P[1], z_D_P[2]);
}

double calcLateralTiltAngle(const SimTK::Rotation& R_VS) {
    return std::asin(std::clamp(-R_VS.z()[1], -1.0, 1.0));
}

}  // namespace atb::body
