#pragma once
// The ATB V.3 passive joint torque laws as pure functions of joint angles and rates: the
// spring with a joint stop and energy dissipation (EFUNCT), viscous plus smoothed Coulomb
// damping (VISCOS), and the flexure/torsion decomposition of a ball joint (Vispr).
// All quantities are SI: angles in rad, rates in rad/s, torques in N·m. The loader converts the
// B.4/B.5 cards (lb·in/deg^n, deg, lb·in·s/deg, deg/s) before they reach these functions.
//
// Sign convention. The torques returned here are the magnitude of the passive torque with the
// sign of the deflection (spring) or of the rate (damping), i.e. positive for a positive angle
// or rate when the coefficients are non-negative. They resist the motion, so the caller applies
// -T about the joint axis the angle or rate is measured about.

#include <array>

#include "model/body.h"

namespace atb::body {

// A 3x3 matrix stored by rows: m[i][j] is the entry in row i, column j (0-based).
using Matrix3 = std::array<std::array<double, 3>, 3>;

// EFUNCT's gain from the rate of |θ| to Q: Q saturates at |d|θ|/dt| = 0.1 rad/s.
constexpr double kDissipationRateGain_s_per_rad = 10;

// The energy-dissipation factor X of ATB EFUNCT, the scale applied to the stop torque:
//     X = ½ [1 + ED + Q (1 − ED)],   Q = clamp(SIGN(10·θ̇, θ·θ̇), −1, 1),
// where Fortran SIGN(a, b) is |a| with the sign of b, so Q = 10·|θ̇|·sign(θ·θ̇) = 10·d|θ|/dt
// (clamped). X = 1 while |θ| grows at 0.1 rad/s or faster (loading), X = ED while it shrinks
// at 0.1 rad/s or faster (unloading), and X varies linearly in between; at rest X = (1 + ED)/2.
// The gain 10 is in s/rad: ATB evaluates EFUNCT in rad and s, so it carries over to SI as is.
// For 0 <= ED <= 1 the result lies in [ED, 1].
double calcSpringDissipationFactor(double angle_rad, double angular_rate_rad_per_s,
                                   double energy_dissipation);

// The ATB spring with a joint stop (EFUNCT), for a flexure angle θ >= 0 or a signed torsion
// angle θ, with θ̇ its rate and θs = spring.stop_angle_rad:
//     T = K1·θ                                      for |θ| < θs,
//     T = K1·θ + sign(θ)·X·(K2 + K3·z)·z²,  z = |θ| − θs,   for |θ| >= θs,
// with X from calcSpringDissipationFactor(θ, θ̇, ED). If θs <= 0 there is no stop: EFUNCT then
// returns T = X·K1·θ and ignores K2 and K3. T and dT/dθ are continuous at the stop, since the
// stop term starts as z². The result has the sign of θ for non-negative coefficients; apply -T
// about the axis. Vispr's rates are the distal-minus-proximal angular velocity along the
// flexure axis (flexure) or along zJ2 (torsion).
double calcSpringTorque(double angle_rad, double angular_rate_rad_per_s, const JointSpring& spring);

// calcSpringTorque split into its two terms, spring + stop = T exactly: the linear spring
// K1·θ (X·K1·θ without a stop) and the stop term sign(θ)·X·(K2 + K3·z)·z² (0 inside the stop).
struct SpringTorqueParts {
    double spring = 0;
    double stop = 0;
};
SpringTorqueParts calcSpringTorqueParts(double angle_rad, double angular_rate_rad_per_s,
                                        const JointSpring& spring);

// The elastic potential of calcSpringTorque taken with ED = 1, V(θ) = ∫₀^θ T dθ:
//     V = K1·θ²/2                               for |θ| < θs (and for any θ if θs <= 0),
//     V = K1·θ²/2 + K2·z³/3 + K3·z⁴/4           for |θ| >= θs, z = |θ| − θs.
// It ignores spring.energy_dissipation. With ED < 1 the spring is not conservative: only the
// loading branch (X = 1) equals dV/dθ; unloading returns the fraction ED of the stop energy,
// and at rest beyond the stop X = (1 + ED)/2, so V is then no potential of the applied torque.
double calcSpringPotentialEnergy(double angle_rad, const JointSpring& spring);

// The ATB E.7 joint torque function (FNTERP) at flexure θ in [0, π] and azimuth φ in [−π, π]:
// each row's g_i(θ) as documented at JointTorqueFunction (a polynomial in θ − θ0, zero below
// θ0, or a table linear in θ at θ_j = j·π/(NTHETA − 1)), then linear interpolation in φ
// between the neighbouring rows φ_i = −π + i·2π/NPHI, wrapping from the last row to the first
// (φ = π is φ = −π), and the result clipped to >= 0. It is a magnitude: Vispr applies −g about
// the flexure axis, and for torsion −sign(ψ)·g(|ψ|, φ) with φ = 0 for ψ >= 0, −π for ψ < 0.
double calcJointFunctionTorque(const JointTorqueFunction& f, double theta_rad, double phi_rad);

// The ATB damping coefficient (VISCOS), c = Cv + Cc/Z in N·m·s/rad, for the angular speed
// |ω| of the joint's relative angular velocity:
//     Z = |ω|                      if |ω| >= ωc,
//     Z = ωc / (2 − |ω|/ωc)        if |ω| <  ωc,     ωc = d.coulomb_full_velocity_rad_per_s.
// The torque c·ω is then viscous plus a Coulomb friction that rises from 0 (linearly, slope
// 2·Cc/ωc) to Cc at |ω| = ωc and stays at Cc beyond; it is C¹ at ωc. A ball joint applies
// -c(|ω|)·ω to the relative angular velocity vector ω, as ATB Vispr does.
// Requires ωc > 0 (ATB stops with error 294 otherwise); the loader must check it.
double calcDampingCoefficient(double angular_speed_rad_per_s, const JointDamping& d);

// The Coulomb part Cc/Z of calcDampingCoefficient (the smoothed friction), in N·m·s/rad.
double calcFrictionCoefficient(double angular_speed_rad_per_s, const JointDamping& d);

// The damping torque (Cv + Cc/Z)·ω for a signed rate ω about one axis, with Z as in
// calcDampingCoefficient. It has the sign of ω; apply -T about the axis.
double calcDampingTorque(double angular_rate_rad_per_s, const JointDamping& d);

// The ball-joint angles of ATB Vispr. J1 is the joint frame fixed in the proximal segment, J2
// the one fixed in the distal segment; the joint z axes are the flexure reference axes.
struct FlexureTorsion {
    double flexure_rad = 0;  // θ = angle between zJ1 and zJ2, in [0, π]
    double azimuth_rad = 0;  // φ = direction of zJ2 projected on the J1 x-y plane, in [−π, π]
    double torsion_rad = 0;  // ψ = twist about the joint z axes, in [−π, π]
    Vector3 flexure_axis_J1{0, 1, 0};  // unit(zJ1 × zJ2) in J1; about it the flexure is +θ
};

// Splits the relative orientation R_J1J2 of a ball joint into flexure, azimuth and torsion.
// R_J1J2[i][k] = xJ1_i · xJ2_k: its columns are the J2 axes expressed in J1. This is the
// matrix Vispr calls HD3: with DOT33(A, B) = AᵀB, segment direction cosines D whose rows are
// the segment axes in inertial coordinates, and joint matrices HT whose columns are the joint
// axes in segment coordinates, Vispr forms HD3 = (D_P'·HT_P)'·(D_D'·HT_D) = R_J1J2.
// With zJ2 = (r02, r12, r22) in J1 (column 2):
//     θ = atan2(√(r02² + r12²), r22)   (= acos(zJ1·zJ2) of Vispr, accurate near 0 and π and
//                                        defined for a slightly non-orthonormal input),
//     φ = atan2(r12, r02),              axis = (−r12, r02, 0) / √(r02² + r12²),
//     ψ = atan2(r10 − r01, r00 + r11)   (Vispr's HD3(2,1) − HD3(1,2), HD3(1,1) + HD3(2,2)).
// Why ψ is the twist: write R = Rz(φ)·Ry(θ)·Rz(γ) (every rotation has this form). Then
// Rz(φ)·Ry(θ)·Rz(−φ) is the swing by θ about the axis above that takes zJ1 to zJ2, and
// R = swing · Rz(φ + γ); direct expansion gives r10 − r01 = (1 + cos θ)·sin(φ + γ) and
// r00 + r11 = (1 + cos θ)·cos(φ + γ), so ψ = φ + γ, the twist left after the swing.
// Degenerate cases: when sin θ = √(r02² + r12²) < 1e-12 (θ = 0 or π) the axis is taken as the
// J1 y axis (the pin axis) and φ = 0; when 1 + cos θ = √((r10 − r01)² + (r00 + r11)²) < 1e-12
// (θ = π) ψ is undefined and returned as 0.
FlexureTorsion calcFlexureTorsion(const Matrix3& R_J1J2);

}  // namespace atb::body
