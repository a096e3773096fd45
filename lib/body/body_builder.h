#pragma once
// Body + selection + posture -> Simbody MobilizedBodies: the simulated segments as a tree from
// the base (welded to Ground or free) and from the segments fixed in the vehicle (welded to
// Ground; their joints to the tree close the loops as constraints), pin and ball joints at the
// GEBOD locations and axes,
// segment inertias with their rotated principal axes, added masses, passive joint torques.
// Segments that are not simulated stay where the posture puts them, fixed in Ground.

#include <map>
#include <string>
#include <vector>

#include "simbody_headers.h"

#include "body/joint_resistance.h"
#include "model/experiment.h"

namespace atb::body {

struct SimulatedJoint {
    JointFrames frames;
    SimTK::MobilizedBody mobilizer;  // the mobilized body created for this joint, unless closing
    bool locked = false;  // held at its posture angle for the whole run (selection.locked_joints)
    // A joint to a segment fixed in the vehicle is a constraint between the two bodies, the fixed
    // one welded to Ground: it closes the loop with the fewest constraint equations (3 for a
    // ball, 5 for a pin, where welding the segment to the tree would take 6).
    bool closing = false;
    std::vector<SimTK::Constraint>
        closures;  // of a closing joint: Ball (+ 2 ConstantAngle), or Weld
};

class BuiltBody {
public:
    // The segment's mobilized body and the point's station in it; a segment that is not
    // simulated maps to Ground at its posture pose.
    std::pair<SimTK::MobilizedBody, SimTK::Vec3> findStation(const std::string& segment,
                                                             const SimTK::Vec3& p_S) const;
    bool isSimulated(const std::string& segment) const { return m_mobods.count(segment) > 0; }
    const SimTK::MobilizedBody& getMobilizedBody(const std::string& segment) const;
    const SimTK::Transform& getPosturePose(const std::string& segment) const;
    const std::vector<SimulatedJoint>& getJoints() const { return m_joints; }
    const SimulatedJoint* findJoint(const Joint& joint) const;  // nullptr if not simulated
    // The passive joint torques' force element (nullptr if no joint is resisted).
    const JointResistance* getResistance() const { return m_resistance; }
    // The bodies' pose and velocity snapshot the force elements read (body/body_kinematics.h).
    const BodyKinematicsCache& getKinematics() const { return *m_kinematics; }

    // Sets the generalized coordinates of a default State to the posture. Throws InputError
    // if a joint cannot reach it (e.g. a pin asked to twist), naming the segment and the miss.
    void setPosture(SimTK::State& s) const;

    // Sets the generalized speeds of a posed State to the posture's initial velocities (the
    // base's, and each segment's angular velocity; unlisted segments at rest relative to the
    // vehicle). Throws InputError naming the segment if a joint cannot take them (a pin asked to
    // turn about another axis) or if they would move a fixed segment.
    void setVelocities(SimTK::State& s) const;

private:
    friend BuiltBody buildBody(SimTK::SimbodyMatterSubsystem&, SimTK::GeneralForceSubsystem&,
                               const Experiment&);
    const std::string& findSegmentName(const SimTK::MobilizedBody& b) const;
    void checkPosture(const SimTK::State& s) const;
    void checkVelocities(const SimTK::State& s) const;

    SimTK::MobilizedBody m_ground;
    const JointResistance* m_resistance = nullptr;
    const BodyKinematicsCache* m_kinematics = nullptr;
    std::map<std::string, SimTK::MobilizedBody> m_mobods;
    std::map<std::string, SimTK::Transform> m_X_GS;
    std::map<std::string, SimTK::Vec3> m_w_GS;  // initial angular velocities, in Ground
    SimTK::Vec3 m_v_G_base{0};
    std::vector<SimulatedJoint> m_joints;
    BaseJoint m_baseJoint = BaseJoint::Weld;
    std::string m_base;
};

BuiltBody buildBody(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                    const Experiment& experiment);

// The segment's mass properties about its frame origin (its centre of mass), with the principal
// inertia rotated into the segment frame, plus any added point masses.
SimTK::MassProperties calcSegmentMassProperties(const Segment& segment,
                                                const std::vector<AddedMass>& added);

}  // namespace atb::body
