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

}  // namespace

JointKinematics calcJointKinematics(const SimTK::State& s, const JointFrames& j) {
    const Rotation R_GJ1 = j.proximal.getBodyRotation(s) * j.R_P_J1;
    const Rotation R_GJ2 = j.distal.getBodyRotation(s) * j.R_D_J2;
    JointKinematics k;
    k.R_J1J2 = ~R_GJ1 * R_GJ2;
    const Vec3 w_G = j.distal.getBodyAngularVelocity(s) - j.proximal.getBodyAngularVelocity(s);
    k.w_J1J2_J1 = ~R_GJ1 * w_G;
    k.angles = calcFlexureTorsion(toMatrix3(k.R_J1J2));
    return k;
}

PassiveJointTorque calcPassiveJointTorqueParts(const JointKinematics& k, const Joint& joint) {
    const Vec3 axis_J1(k.angles.flexure_axis_J1[0], k.angles.flexure_axis_J1[1],
                       k.angles.flexure_axis_J1[2]);
    const double flexureRate = ~k.w_J1J2_J1 * axis_J1;
    // Vispr: an E.7 function (JOINTF) replaces EFUNCT; FNTERP(θ, φ) for the flexure.
    const SpringTorqueParts flexure =
            joint.flexure_function
                    ? SpringTorqueParts{calcJointFunctionTorque(*joint.flexure_function,
                                                                k.angles.flexure_rad,
                                                                k.angles.azimuth_rad), 0}
                    : calcSpringTorqueParts(k.angles.flexure_rad, flexureRate, joint.flexure);
    PassiveJointTorque t;
    t.spring_J1 = -flexure.spring * axis_J1;
    t.stop_J1 = -flexure.stop * axis_J1;
    if (joint.type == JointType::Ball) {
        const Vec3 z_J2_J1 = k.R_J1J2.z();
        const double torsionRate = ~k.w_J1J2_J1 * z_J2_J1;
        const double psi = k.angles.torsion_rad;
        // Vispr: torsion = SIGN(FNTERP(|ψ|, φ), ψ) with φ = 0 for ψ >= 0 and −π for ψ < 0.
        const SpringTorqueParts torsion =
                joint.torsion_function
                        ? SpringTorqueParts{std::copysign(
                                  calcJointFunctionTorque(*joint.torsion_function, std::abs(psi),
                                                          psi < 0 ? -SimTK::Pi : 0.0),
                                  psi), 0}
                        : calcSpringTorqueParts(psi, torsionRate, joint.torsion);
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

void JointResistance::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    for (const JointFrames& j : m_joints) {
        const JointKinematics k = calcJointKinematics(s, j);
        const Vec3 torque_G = j.proximal.getBodyRotation(s) * j.R_P_J1 *
                              calcPassiveJointTorque(k, *j.joint);
        j.distal.applyBodyTorque(s, torque_G, bodyForces);
        j.proximal.applyBodyTorque(s, -torque_G, bodyForces);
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
