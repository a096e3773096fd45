#include "muscle/curves.h"

#include <algorithm>
#include <cmath>

namespace atb::muscle {

double calcParallelElasticForce(double strain, const ParallelElasticParams& p) {
    if (strain <= 0) return 0;
    return calcParallelElasticForceAtb1989(strain, p);  // eq. 2
}

double calcParallelElasticForceAtb1989(double strain, const ParallelElasticParams& p) {
    return p.scale * std::expm1(p.exponent * strain);  // listing: FSP=.0016296*(EXP(7.6616*D)-1.)
}

double calcDampingForce(double strain_rate_per_s, const DampingParams& p) {
    return strain_rate_per_s > 0 ? p.eta_d_s * strain_rate_per_s : 0;  // eq. 4
}

double calcDampingForceAtb1989(double normalized_velocity, const DampingParams& p) {
    return normalized_velocity > 0 ? p.atb1989_coefficient * normalized_velocity : 0;
}

double calcLengthTension(double strain, const LengthTensionParams& p) {
    const double f_l = p.offset + p.amplitude * std::exp(-p.decay * strain) *
                                      std::sin(p.frequency * (strain + p.phase_strain));  // eq. 11
    return std::max(f_l, 0.0);
}

double calcForceVelocity(double normalized_velocity, const ForceVelocityParams& p) {
    // For v -> -infinity the exponential overflows to +infinity and f_v takes its limit 0.
    const double x = -p.gain * std::sinh(p.slope * normalized_velocity + p.shift);
    return p.numerator / (p.offset + std::exp(x));  // eq. 12, first term
}

double calcActiveState(double activation_g, const ActiveStateParams& p) {
    const double k_g2 = p.k * activation_g * activation_g;
    return (p.q0 + k_g2) / (1 + k_g2);  // eq. 30
}

double calcRecruitedArea(double n, const RecruitmentAreaParams& p) {
    return std::pow(p.u0, 1 - n);  // eq. 35
}

}  // namespace atb::muscle
