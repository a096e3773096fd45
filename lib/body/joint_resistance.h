#pragma once
// ATB passive joint torques as one Simbody force element: for every simulated joint the
// flexure spring with its stop (or E.7 joint function) about unit(zJ1 x zJ2), the torsion spring
// (or function) about zJ2 (ball joints), and viscous plus smoothed Coulomb damping on the
// relative angular velocity (ATB Vispr).
// Equal and opposite torques act on the two segments.

#include <vector>

#include "simbody_headers.h"

#include "body/body_kinematics.h"
#include "body/joint_torque_laws.h"
#include "model/body.h"
#include "sim/force_jacobian.h"
#include "sim/law_corners.h"

namespace atb::body {

// A joint between two mobilized bodies, with its joint frames fixed in each.
struct JointFrames {
    const Joint* joint = nullptr;
    SimTK::MobilizedBody proximal;
    SimTK::MobilizedBody distal;
    SimTK::Rotation R_P_J1;  // proximal joint frame in the proximal segment
    SimTK::Rotation R_D_J2;  // distal joint frame in the distal segment
};

// The relative orientation R_J1J2 and angular velocity of J2 in J1 (expressed in J1).
struct JointKinematics {
    SimTK::Rotation R_J1J2;
    SimTK::Vec3 w_J1J2_J1;
    FlexureTorsion angles;
};

JointKinematics calcJointKinematics(const SimTK::State& s, const JointFrames& j);
// The same from a realization's body snapshot (bit-identical).
JointKinematics calcJointKinematics(const BodyKinematics& kinematics, const JointFrames& j);

// The torque on the distal segment by its four sources, each expressed in J1: the linear
// springs (or E.7 functions) of flexure and torsion, their joint stops, the viscous damping
// Cv·ω and the smoothed Coulomb friction (Cc/Z)·ω.
struct PassiveJointTorque {
    SimTK::Vec3 spring_J1{0};
    SimTK::Vec3 stop_J1{0};
    SimTK::Vec3 damping_J1{0};
    SimTK::Vec3 friction_J1{0};

    SimTK::Vec3 calcTotal() const { return spring_J1 + stop_J1 + damping_J1 + friction_J1; }
};

PassiveJointTorque calcPassiveJointTorqueParts(const JointKinematics& k, const Joint& joint);

// The torque on the distal segment, expressed in J1 (the proximal gets its negative): the sum
// of calcPassiveJointTorqueParts.
SimTK::Vec3 calcPassiveJointTorque(const JointKinematics& k, const Joint& joint);

class JointResistance : public SimTK::Force::Custom::Implementation,
                        public sim::ForceJacobianSource,
                        public sim::LawCornerSource {
public:
    // Reads the bodies' kinematics from `kinematics` (it must outlive the force).
    JointResistance(const BodyKinematicsCache& kinematics, std::vector<JointFrames> joints);

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // The elastic energy of the springs taken with ED = 1 (exact when every ED is 1). A spring
    // replaced by an E.7 joint function contributes nothing: g(θ, φ) interpolated in φ is no
    // gradient of a potential of the joint orientation in general, so no energy is defined for it.
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
    bool dependsOnlyOnPositions() const override { return false; }
    // Per joint an angular block: -d(torque)/d(relative angular velocity) of calcPassiveJointTorque
    // (viscous and smoothed Coulomb damping, the stop's dissipation factor X) and the flexure and
    // torsion springs' slopes.
    void addForceJacobian(const SimTK::State& s, sim::ForceJacobian& jacobian) const override;
    // Per joint (sim/law_corners.h): the flexure's (and a ball's torsion's) stop angle and the
    // stop's dissipation factor saturating at d|angle|/dt = +-0.1 rad/s (acting beyond the stop,
    // or everywhere without one), and the Coulomb friction's full strength.
    void appendLawArguments(const SimTK::State& s,
                            std::vector<sim::LawArgument>& out) const override;

private:
    // A joint's law corners: the stops in the flexure and torsion angles, the dissipation
    // factor's in d|angle|/dt, the Coulomb friction's in the angular speed.
    struct JointCorners {
        std::vector<double> flexure, torsion, coulomb;
    };
    static JointCorners makeJointCorners(const Joint& joint);

    const BodyKinematicsCache& m_kinematics;
    std::vector<JointFrames> m_joints;
    std::vector<JointCorners> m_corners;
};

}  // namespace atb::body
