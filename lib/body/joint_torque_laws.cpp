#include "body/joint_torque_laws.h"

#include <algorithm>
#include <cmath>

namespace atb::body {

namespace {

// Below this, sin θ (for the flexure axis) or 1 + cos θ (for the torsion) counts as zero.
constexpr double kDegenerateTolerance = 1e-12;

constexpr double kPi = 3.14159265358979323846;

// One E.7 row g_i(θ): polynomial rows θ0, c1..cn give Σ c_k (θ − θ0)^k for θ >= θ0, else 0;
// table rows are torques at θ_j = j·π/(n − 1), linear in θ (held beyond the ends).
double calcJointFunctionRow(JointTorqueFunction::Kind kind, const std::vector<double>& row,
                            double theta_rad) {
    if (kind == JointTorqueFunction::Kind::Polynomial) {
        const double delta = theta_rad - row[0];
        if (delta < 0) return 0;
        double g = 0;  // Horner: ((c_n Δ + c_{n−1}) Δ + ... + c1) Δ
        for (std::size_t k = row.size() - 1; k >= 1; --k) g = (g + row[k]) * delta;
        return g;
    }
    const double position =
        std::clamp(theta_rad, 0.0, kPi) / kPi * static_cast<double>(row.size() - 1);
    const std::size_t j = std::min(static_cast<std::size_t>(position), row.size() - 2);
    const double t = position - static_cast<double>(j);
    return (1 - t) * row[j] + t * row[j + 1];
}

}  // namespace

double calcJointFunctionTorque(const JointTorqueFunction& f, double theta_rad, double phi_rad) {
    // FNTERP: rows at φ_i = −π + i·2π/NPHI; φ is wrapped so that φ = π falls on row 0.
    const std::size_t n = f.rows.size();
    double u =
        std::fmod((phi_rad + kPi) / (2 * kPi) * static_cast<double>(n), static_cast<double>(n));
    if (u < 0) u += static_cast<double>(n);
    const std::size_t i = std::min(static_cast<std::size_t>(u), n - 1);
    const double t = u - static_cast<double>(i);
    const double below = calcJointFunctionRow(f.kind, f.rows[i], theta_rad);
    const double above = t > 0 ? calcJointFunctionRow(f.kind, f.rows[(i + 1) % n], theta_rad) : 0;
    return std::max(0.0, (1 - t) * below + t * above);
}

double calcSpringDissipationFactor(double angle_rad, double angular_rate_rad_per_s,
                                   double energy_dissipation) {
    // EFUNCT: Q = SIGN(10·THD, TH·THD), clamped to [−1, 1]; X = ½ (1 + ED + Q (1 − ED)).
    const double q =
        std::clamp(std::copysign(kDissipationRateGain_s_per_rad * std::abs(angular_rate_rad_per_s),
                                 angle_rad * angular_rate_rad_per_s),
                   -1.0, 1.0);
    return 0.5 * (1 + energy_dissipation + q * (1 - energy_dissipation));
}

SpringTorqueParts calcSpringTorqueParts(double angle_rad, double angular_rate_rad_per_s,
                                        const JointSpring& spring) {
    const double linear = spring.k1_Nm_per_rad * angle_rad;
    const double x =
        calcSpringDissipationFactor(angle_rad, angular_rate_rad_per_s, spring.energy_dissipation);
    // EFUNCT: with no stop angle the factor X scales the linear term and K2, K3 are unused.
    if (spring.stop_angle_rad <= 0) return {x * linear, 0};
    if (std::abs(angle_rad) < spring.stop_angle_rad) return {linear, 0};
    const double z = std::abs(angle_rad) - spring.stop_angle_rad;
    const double stop = x * (spring.k2_Nm_per_rad2 + spring.k3_Nm_per_rad3 * z) * z * z;
    return {linear, std::copysign(stop, angle_rad)};
}

double calcSpringTorque(double angle_rad, double angular_rate_rad_per_s,
                        const JointSpring& spring) {
    const SpringTorqueParts parts =
        calcSpringTorqueParts(angle_rad, angular_rate_rad_per_s, spring);
    return parts.spring + parts.stop;
}

double calcSpringPotentialEnergy(double angle_rad, const JointSpring& spring) {
    const double linear = 0.5 * spring.k1_Nm_per_rad * angle_rad * angle_rad;
    if (spring.stop_angle_rad <= 0 || std::abs(angle_rad) < spring.stop_angle_rad) {
        return linear;
    }
    const double z = std::abs(angle_rad) - spring.stop_angle_rad;
    return linear + (spring.k2_Nm_per_rad2 / 3 + spring.k3_Nm_per_rad3 * z / 4) * z * z * z;
}

double calcFrictionCoefficient(double angular_speed_rad_per_s, const JointDamping& d) {
    // VISCOS: Z = ZD, or ωc / (2 − ZD/ωc) below ωc; the Coulomb part is Cc/Z.
    const double speed = std::abs(angular_speed_rad_per_s);
    const double full = d.coulomb_full_velocity_rad_per_s;
    const double z = speed >= full ? speed : full / (2 - speed / full);
    return d.coulomb_Nm / z;
}

double calcDampingCoefficient(double angular_speed_rad_per_s, const JointDamping& d) {
    return d.viscous_Nms_per_rad + calcFrictionCoefficient(angular_speed_rad_per_s, d);  // VISCOS
}

double calcDampingTorque(double angular_rate_rad_per_s, const JointDamping& d) {
    return calcDampingCoefficient(angular_rate_rad_per_s, d) * angular_rate_rad_per_s;
}

FlexureTorsion calcFlexureTorsion(const Matrix3& R_J1J2) {
    const auto& r = R_J1J2;
    FlexureTorsion result;

    // Vispr: flexure θ = acos(HD3(3,3)), written as atan2 of sin θ and cos θ of zJ2 in J1.
    const double sin_flexure = std::hypot(r[0][2], r[1][2]);
    result.flexure_rad = std::atan2(sin_flexure, r[2][2]);

    // Vispr: azimuth φ = atan2(HD3(2,3), HD3(1,3)); the flexure axis zJ1 × zJ2, normalized.
    if (sin_flexure >= kDegenerateTolerance) {
        result.azimuth_rad = std::atan2(r[1][2], r[0][2]);
        result.flexure_axis_J1 = {-r[1][2] / sin_flexure, r[0][2] / sin_flexure, 0};
    }

    // Vispr: torsion ψ = atan2(HD3(2,1) − HD3(1,2), HD3(1,1) + HD3(2,2)); both arguments are
    // (1 + cos θ) times sin ψ and cos ψ, so ψ is undefined at θ = π.
    const double twist_sin = r[1][0] - r[0][1];
    const double twist_cos = r[0][0] + r[1][1];
    if (std::hypot(twist_sin, twist_cos) >= kDegenerateTolerance) {
        result.torsion_rad = std::atan2(twist_sin, twist_cos);
    }
    return result;
}

}  // namespace atb::body
