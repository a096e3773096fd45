#include "body/joint_resistance.h"

#include <cmath>

namespace atb::body {

using SimTK::Rotation;
using SimTK::Vec3;

namespace {

Matrix3 toMatrix3(const Rotation& R) {
    Matrix3 m{};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) m[i][k] = R[i][k];
    return m;
}

// From the proximal and distal bodies' rotations and angular velocities in Ground.
JointKinematics calcJointKinematics(const Rotation& R_GP, const Rotation& R_GD, const Vec3& w_GP,
                                    const Vec3& w_GD, const JointFrames& j) {
    const Rotation R_GJ1 = R_GP * j.R_P_J1;
    const Rotation R_GJ2 = R_GD * j.R_D_J2;
    JointKinematics k;
    k.R_J1J2 = ~R_GJ1 * R_GJ2;
    const Vec3 w_G = w_GD - w_GP;
    k.w_J1J2_J1 = ~R_GJ1 * w_G;
    k.angles = calcFlexureTorsion(toMatrix3(k.R_J1J2));
    return k;
}

}  // namespace

JointKinematics calcJointKinematics(const SimTK::State& s, const JointFrames& j) {
    return calcJointKinematics(j.proximal.getBodyRotation(s), j.distal.getBodyRotation(s),
                               j.proximal.getBodyAngularVelocity(s),
                               j.distal.getBodyAngularVelocity(s), j);
}

JointKinematics calcJointKinematics(const BodyKinematics& kinematics, const JointFrames& j) {
    return calcJointKinematics(kinematics.getBodyRotation(j.proximal),
                               kinematics.getBodyRotation(j.distal),
                               kinematics.getBodyAngularVelocity(j.proximal),
                               kinematics.getBodyAngularVelocity(j.distal), j);
}

namespace {

Vec3 getFlexureAxis(const JointKinematics& k) {
    return Vec3(k.angles.flexure_axis_J1[0], k.angles.flexure_axis_J1[1],
                k.angles.flexure_axis_J1[2]);
}

// The flexure spring's torque at the flexure angle theta (the rate from k), as spring and stop.
SpringTorqueParts calcFlexureParts(const JointKinematics& k, const Joint& joint, double theta_rad) {
    // Vispr: an E.7 function (JOINTF) replaces EFUNCT; FNTERP(θ, φ) for the flexure.
    if (joint.flexure_function)
        return {calcJointFunctionTorque(*joint.flexure_function, theta_rad, k.angles.azimuth_rad),
                0};
    return calcSpringTorqueParts(theta_rad, ~k.w_J1J2_J1 * getFlexureAxis(k), joint.flexure);
}

// The torsion spring's signed torque at the torsion angle psi (the rate from k), as spring and
// stop.
SpringTorqueParts calcTorsionParts(const JointKinematics& k, const Joint& joint, double psi_rad) {
    // Vispr: torsion = SIGN(FNTERP(|ψ|, φ), ψ) with φ = 0 for ψ >= 0 and −π for ψ < 0.
    if (joint.torsion_function)
        return {std::copysign(calcJointFunctionTorque(*joint.torsion_function, std::abs(psi_rad),
                                                      psi_rad < 0 ? -SimTK::Pi : 0.0),
                              psi_rad),
                0};
    return calcSpringTorqueParts(psi_rad, ~k.w_J1J2_J1 * k.R_J1J2.z(), joint.torsion);
}

double calcFlexureTorque(const JointKinematics& k, const Joint& joint, double theta_rad) {
    const SpringTorqueParts p = calcFlexureParts(k, joint, theta_rad);
    return p.spring + p.stop;
}

double calcTorsionTorque(const JointKinematics& k, const Joint& joint, double psi_rad) {
    const SpringTorqueParts p = calcTorsionParts(k, joint, psi_rad);
    return p.spring + p.stop;
}

// One spring's arguments: its angle against the stops and d|angle|/dt against the dissipation
// factor's saturation (which acts beyond the stop, or everywhere without one, unless ED = 1).
void appendSpringArguments(double angle_rad, double rate_rad_per_s, const JointSpring& spring,
                           bool by_function, const std::vector<double>& stops,
                           std::vector<sim::LawArgument>& out) {
    static const std::vector<double> saturation{-1 / kDissipationRateGain_s_per_rad,
                                                1 / kDissipationRateGain_s_per_rad};
    const bool stopped = spring.stop_angle_rad > 0;
    const bool beyond = !stopped || std::abs(angle_rad) >= spring.stop_angle_rad;
    const double widening = angle_rad == 0 ? 0.0 : std::copysign(rate_rad_per_s, angle_rad);
    // Both start a stiff branch: the stop's spring, and the band where X rises steeply.
    out.push_back({sim::CornerKind::JointStop, angle_rad, &stops, stopped && !by_function, true});
    out.push_back({sim::CornerKind::JointStopRate, widening, &saturation,
                   beyond && !by_function && spring.energy_dissipation != 1, true});
}

}  // namespace

JointResistance::JointResistance(const BodyKinematicsCache& kinematics,
                                 std::vector<JointFrames> joints)
    : m_kinematics(kinematics), m_joints(std::move(joints)) {
    for (const JointFrames& j : m_joints) m_corners.push_back(makeJointCorners(*j.joint));
}

JointResistance::JointCorners JointResistance::makeJointCorners(const Joint& joint) {
    const double flexureStop = joint.flexure.stop_angle_rad;
    const double torsionStop = joint.torsion.stop_angle_rad;
    JointCorners c;
    if (flexureStop > 0) c.flexure = {flexureStop};
    if (torsionStop > 0) c.torsion = {-torsionStop, torsionStop};
    c.coulomb = {joint.damping.coulomb_full_velocity_rad_per_s};
    return c;
}

void JointResistance::appendLawArguments(const SimTK::State& s,
                                         std::vector<sim::LawArgument>& out) const {
    const BodyKinematics kinematics = m_kinematics.getKinematics(s);
    for (std::size_t i = 0; i < m_joints.size(); ++i) {
        const Joint& joint = *m_joints[i].joint;
        const JointKinematics k = calcJointKinematics(kinematics, m_joints[i]);
        const JointCorners& c = m_corners[i];
        appendSpringArguments(k.angles.flexure_rad, ~k.w_J1J2_J1 * getFlexureAxis(k), joint.flexure,
                              joint.flexure_function.has_value(), c.flexure, out);
        if (joint.type == JointType::Ball)
            appendSpringArguments(k.angles.torsion_rad, ~k.w_J1J2_J1 * k.R_J1J2.z(), joint.torsion,
                                  joint.torsion_function.has_value(), c.torsion, out);
        out.push_back({sim::CornerKind::JointCoulomb, k.w_J1J2_J1.norm(), &c.coulomb,
                       joint.damping.coulomb_Nm > 0, false});
    }
}

PassiveJointTorque calcPassiveJointTorqueParts(const JointKinematics& k, const Joint& joint) {
    const Vec3 axis_J1 = getFlexureAxis(k);
    const SpringTorqueParts flexure = calcFlexureParts(k, joint, k.angles.flexure_rad);
    PassiveJointTorque t;
    t.spring_J1 = -flexure.spring * axis_J1;
    t.stop_J1 = -flexure.stop * axis_J1;
    if (joint.type == JointType::Ball) {
        const Vec3 z_J2_J1 = k.R_J1J2.z();
        const SpringTorqueParts torsion = calcTorsionParts(k, joint, k.angles.torsion_rad);
        t.spring_J1 -= torsion.spring * z_J2_J1;
        t.stop_J1 -= torsion.stop * z_J2_J1;
    }
    const double speed = k.w_J1J2_J1.norm();
    t.damping_J1 = -joint.damping.viscous_Nms_per_rad * k.w_J1J2_J1;
    t.friction_J1 = -calcFrictionCoefficient(speed, joint.damping) * k.w_J1J2_J1;
    return t;
}

Vec3 calcPassiveJointTorque(const JointKinematics& k, const Joint& joint) {
    return calcPassiveJointTorqueParts(k, joint).calcTotal();
}

void JointResistance::calcForce(const SimTK::State& s,
                                SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    const BodyKinematics kinematics = m_kinematics.getKinematics(s);
    for (const JointFrames& j : m_joints) {
        const JointKinematics k = calcJointKinematics(kinematics, j);
        const Vec3 torque_G =
            kinematics.getBodyRotation(j.proximal) * j.R_P_J1 * calcPassiveJointTorque(k, *j.joint);
        bodyForces[j.distal.getMobilizedBodyIndex()][0] += torque_G;  // as applyBodyTorque
        bodyForces[j.proximal.getMobilizedBodyIndex()][0] += -torque_G;
    }
}

void JointResistance::addForceJacobian(const SimTK::State& s, sim::ForceJacobian& jacobian) const {
    // Differences well inside the laws' smoothing widths (EFUNCT's X saturates at 0.1 rad/s).
    constexpr double kRateStep_rad_per_s = 1e-4;
    constexpr double kAngleStep_rad = 1e-6;
    const BodyKinematics kinematics = m_kinematics.getKinematics(s);
    for (const JointFrames& j : m_joints) {
        const JointKinematics k = calcJointKinematics(kinematics, j);
        const Rotation R_GJ1 = kinematics.getBodyRotation(j.proximal) * j.R_P_J1;
        const auto torque_G = [&](const Vec3& w_G) {
            JointKinematics perturbed = k;
            perturbed.w_J1J2_J1 = ~R_GJ1 * w_G;
            return R_GJ1 * calcPassiveJointTorque(perturbed, *j.joint);
        };
        // Stiffness: the springs' slopes about their axes (a small rotation about the flexure
        // axis changes the flexure angle by its component along it, likewise the torsion).
        const Vec3 axis_G = R_GJ1 * getFlexureAxis(k);
        const auto flexure = [&](double theta) { return calcFlexureTorque(k, *j.joint, theta); };
        SimTK::Mat33 S_G =
            sim::calcSlope(flexure, k.angles.flexure_rad, kAngleStep_rad) * (axis_G * ~axis_G);
        if (j.joint->type == JointType::Ball) {
            const Vec3 z_G = R_GJ1 * k.R_J1J2.z();
            const auto torsion = [&](double psi) { return calcTorsionTorque(k, *j.joint, psi); };
            S_G += sim::calcSlope(torsion, k.angles.torsion_rad, kAngleStep_rad) * (z_G * ~z_G);
        }
        jacobian.addAngularBlock(
            j.distal, j.proximal,
            sim::calcNegativeSlope(torque_G, R_GJ1 * k.w_J1J2_J1, kRateStep_rad_per_s), S_G);
    }
}

SimTK::Real JointResistance::calcPotentialEnergy(const SimTK::State& s) const {
    double energy = 0;
    for (const JointFrames& j : m_joints) {
        const JointKinematics k = calcJointKinematics(s, j);
        if (!j.joint->flexure_function)
            energy += calcSpringPotentialEnergy(k.angles.flexure_rad, j.joint->flexure);
        if (j.joint->type == JointType::Ball && !j.joint->torsion_function)
            energy += calcSpringPotentialEnergy(k.angles.torsion_rad, j.joint->torsion);
    }
    return energy;
}

}  // namespace atb::body
