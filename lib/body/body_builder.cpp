#include "body/body_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "body/frames.h"
#include "body/posture.h"
#include "model/input_error.h"

namespace atb::body {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// Simbody's pin turns about the z axis of its frames; ATB's pin turns about the joint y axis.
const Transform& getPinAxisFromJointFrame() {
    static const Transform X_J_pin(Rotation(-SimTK::Pi / 2, SimTK::XAxis));  // pin z = joint y
    return X_J_pin;
}

Transform getJointFrame(const Vector3& ypr, const Vector3& p) {
    return Transform(calcRotationFromYpr(ypr), toVec3(p));
}

MobilizedBody addJointMobilizer(MobilizedBody& parent, const Transform& X_parent_J,
                                const SimTK::Body::Rigid& child, const Transform& X_child_J,
                                const Joint& joint, MobilizedBody::Direction direction) {
    if (joint.type == JointType::Pin)
        return MobilizedBody::Pin(parent, X_parent_J * getPinAxisFromJointFrame(), child,
                                  X_child_J * getPinAxisFromJointFrame(), direction);
    return MobilizedBody::Ball(parent, X_parent_J, child, X_child_J, direction);
}

bool contains(const std::vector<std::string>& items, const std::string& item) {
    return std::find(items.begin(), items.end(), item) != items.end();
}

std::vector<AddedMass> findAddedMasses(const Experiment& e, const std::string& segment) {
    std::vector<AddedMass> out;
    for (const AddedMass& a : e.loading.added_masses)
        if (a.segment == segment) out.push_back(a);
    return out;
}

// The joint between two built bodies as constraints: a ball holds the joint centres together; a
// pin also keeps its axis (joint y) perpendicular to the distal joint x and z axes; a locked
// joint welds the two bodies in their posture poses.
std::vector<SimTK::Constraint> addClosingConstraints(const BuiltBody& built, const Joint& j,
                                                     bool locked) {
    MobilizedBody p = built.getMobilizedBody(j.proximal);  // handles to the same bodies
    MobilizedBody d = built.getMobilizedBody(j.distal);
    if (locked) {
        const Transform X_PD = ~built.getPosturePose(j.proximal) * built.getPosturePose(j.distal);
        return {SimTK::Constraint::Weld(p, X_PD, d, Transform())};
    }
    std::vector<SimTK::Constraint> closures{
        SimTK::Constraint::Ball(p, toVec3(j.p_P_J_m), d, toVec3(j.p_D_J_m))};
    if (j.type != JointType::Pin) return closures;
    const Rotation R_P_J = calcRotationFromYpr(j.ypr_P_J_rad);
    const Rotation R_D_J = calcRotationFromYpr(j.ypr_D_J_rad);
    for (const Vec3& axis : {R_D_J.x(), R_D_J.z()})
        closures.push_back(SimTK::Constraint::ConstantAngle(p, SimTK::UnitVec3(R_P_J.y()), d,
                                                            SimTK::UnitVec3(axis)));
    return closures;
}

}  // namespace

const SimulatedJoint* BuiltBody::findJoint(const Joint& joint) const {
    for (const SimulatedJoint& j : m_joints)
        if (j.frames.joint == &joint) return &j;
    return nullptr;
}

SimTK::MassProperties calcSegmentMassProperties(const Segment& segment,
                                                const std::vector<AddedMass>& added) {
    const Rotation R_SP = calcRotationFromYpr(segment.principal_axes_ypr_rad);
    const SimTK::Inertia I_P(toVec3(segment.principal_inertia_kgm2));
    SimTK::Inertia I_S = I_P.reexpress(~R_SP);  // about the CG, in the segment frame
    double mass = segment.mass_kg;
    Vec3 moment(0);  // first moment of mass about the segment origin
    for (const AddedMass& a : added) {
        const Vec3 p = toVec3(a.p_S_m);
        I_S += SimTK::Inertia(p, a.mass_kg);  // point mass about the origin
        mass += a.mass_kg;
        moment += a.mass_kg * p;
    }
    return SimTK::MassProperties(mass, moment / mass, I_S);
}

BuiltBody buildBody(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                    const Experiment& e) {
    BuiltBody built;
    built.m_kinematics = &addBodyKinematics(forces);
    built.m_ground = matter.Ground();
    built.m_base = e.selection.base;
    built.m_baseJoint = contains(e.environment.fixed_segments, e.selection.base)
                            ? BaseJoint::Weld
                            : e.selection.base_joint;
    built.m_X_GS = calcSegmentPoses(e.body, e.posture, e.selection.base);
    for (const std::string& name : e.selection.segments) {
        const auto o = e.posture.segments.find(name);
        const Vec3 w_S = o == e.posture.segments.end() ? Vec3(0) : toVec3(o->second.w_S_rad_per_s);
        built.m_w_GS[name] = built.m_X_GS.at(name).R() * w_S;
    }
    built.m_v_G_base = toVec3(e.posture.v_G_base_m_per_s);
    const std::vector<std::string>& simulated = e.selection.segments;
    const auto makeBody = [&](const std::string& name) {
        return SimTK::Body::Rigid(
            calcSegmentMassProperties(*e.body.findSegment(name), findAddedMasses(e, name)));
    };
    const SimTK::Body::Rigid baseBody = makeBody(e.selection.base);
    built.m_mobods[e.selection.base] =
        built.m_baseJoint == BaseJoint::Weld
            ? MobilizedBody(MobilizedBody::Weld(matter.Ground(), built.m_X_GS.at(e.selection.base),
                                                baseBody, Transform()))
            : MobilizedBody(
                  MobilizedBody::Free(matter.Ground(), Transform(), baseBody, Transform()));

    // Segments fixed in the vehicle are roots of their own, welded to Ground.
    const auto isFixedRoot = [&e](const std::string& name) {
        return name != e.selection.base && contains(e.environment.fixed_segments, name);
    };
    for (const std::string& f : e.environment.fixed_segments)
        if (isFixedRoot(f))
            built.m_mobods[f] =
                MobilizedBody::Weld(matter.Ground(), built.m_X_GS.at(f), makeBody(f), Transform());
    std::vector<JointFrames> resisted;
    // Grows the tree by every joint with one side built; from a fixed segment only if asked.
    const auto grow = [&](bool fromFixed) {
        for (bool grew = true; grew;) {
            grew = false;
            for (const Joint& j : e.body.joints) {
                if (!contains(simulated, j.proximal) || !contains(simulated, j.distal)) continue;
                const bool haveP = built.m_mobods.count(j.proximal) > 0;
                const bool haveD = built.m_mobods.count(j.distal) > 0;
                if (haveP == haveD || (!fromFixed && isFixedRoot(haveP ? j.proximal : j.distal)))
                    continue;
                const Transform X_P_J = getJointFrame(j.ypr_P_J_rad, j.p_P_J_m);
                const Transform X_D_J = getJointFrame(j.ypr_D_J_rad, j.p_D_J_m);
                // A joint met from its distal side gets a reversed mobilizer, so q keeps its
                // meaning.
                MobilizedBody child =
                    haveP ? addJointMobilizer(built.m_mobods[j.proximal], X_P_J, makeBody(j.distal),
                                              X_D_J, j, MobilizedBody::Forward)
                          : addJointMobilizer(built.m_mobods[j.distal], X_D_J, makeBody(j.proximal),
                                              X_P_J, j, MobilizedBody::Reverse);
                built.m_mobods[haveP ? j.distal : j.proximal] = child;
                JointFrames frames{&j, built.m_mobods[j.proximal], built.m_mobods[j.distal],
                                   X_P_J.R(), X_D_J.R()};
                const bool locked = contains(e.selection.locked_joints, j.name);
                if (locked)
                    SimTK::Motion::Steady(child, 0);
                else
                    resisted.push_back(frames);
                built.m_joints.push_back({frames, child, locked, false});
                grew = true;
            }
        }
    };
    grow(false);  // the base's tree, and each fixed segment's, not yet through fixed segments
    grow(true);   // what only a fixed segment reaches
    for (const Joint& j : e.body.joints) {
        if (!contains(simulated, j.proximal) || !contains(simulated, j.distal) ||
            built.findJoint(j) != nullptr)
            continue;
        JointFrames frames{&j, built.m_mobods[j.proximal], built.m_mobods[j.distal],
                           calcRotationFromYpr(j.ypr_P_J_rad), calcRotationFromYpr(j.ypr_D_J_rad)};
        const bool locked = contains(e.selection.locked_joints, j.name);
        if (j.lock && !locked)
            throw InputError(
                e.source_file + ": joint " + j.name +
                " has a lock (B.5 T_lock) but "
                "joins a segment fixed in the vehicle, so it is closed by constraints, "
                "which cannot lock; remove its lock or the fixed segment");
        if (!locked) resisted.push_back(frames);
        built.m_joints.push_back(
            {frames, MobilizedBody(), locked, true, addClosingConstraints(built, j, locked)});
    }
    if (built.m_mobods.size() != simulated.size())
        throw InputError(e.source_file + ": the simulated segments are not one tree through " +
                         e.selection.base);
    if (!resisted.empty()) {
        auto* resistance = new JointResistance(*built.m_kinematics, std::move(resisted));
        SimTK::Force::Custom(forces, resistance);  // owns it
        built.m_resistance = resistance;
    }
    return built;
}

std::pair<MobilizedBody, Vec3> BuiltBody::findStation(const std::string& segment,
                                                      const Vec3& p_S) const {
    if (segment == "ground") return {m_ground, p_S};
    if (const auto it = m_mobods.find(segment); it != m_mobods.end()) return {it->second, p_S};
    return {m_ground, m_X_GS.at(segment) * p_S};
}

const MobilizedBody& BuiltBody::getMobilizedBody(const std::string& segment) const {
    return m_mobods.at(segment);
}

const Transform& BuiltBody::getPosturePose(const std::string& segment) const {
    return m_X_GS.at(segment);
}

void BuiltBody::setPosture(SimTK::State& s) const {
    if (m_baseJoint == BaseJoint::Free)
        m_mobods.at(m_base).setQToFitTransform(s, m_X_GS.at(m_base));
    for (const SimulatedJoint& j : m_joints) {
        if (j.closing) continue;
        const MobilizedBody& child = j.mobilizer;
        const MobilizedBody& parent = child.getParentMobilizedBody();
        const Transform X_GF = m_X_GS.at(findSegmentName(parent)) * child.getDefaultInboardFrame();
        const Transform X_GM = m_X_GS.at(findSegmentName(child)) * child.getDefaultOutboardFrame();
        child.setQToFitTransform(s, ~X_GF * X_GM);
    }
    checkPosture(s);
}

// Each mobilizer's speeds from the relative angular velocity of its two segments, in its inboard
// frame F; a pin takes the part along its axis, which checkVelocities() then verifies.
void BuiltBody::setVelocities(SimTK::State& s) const {
    m_ground.getMatterSubsystem().getSystem().realize(s, SimTK::Stage::Position);
    if (m_baseJoint == BaseJoint::Free) {
        const MobilizedBody& base = m_mobods.at(m_base);
        base.setUToFitAngularVelocity(s, m_w_GS.at(m_base));
        base.setUToFitLinearVelocity(s, m_v_G_base);
    }
    for (const SimulatedJoint& j : m_joints) {
        if (j.closing) continue;
        const MobilizedBody& child = j.mobilizer;
        const std::string& parent = findSegmentName(child.getParentMobilizedBody());
        const Rotation R_GF = m_X_GS.at(parent).R() * child.getDefaultInboardFrame().R();
        child.setUToFitAngularVelocity(
            s, ~R_GF * (m_w_GS.at(findSegmentName(child)) - m_w_GS.at(parent)));
    }
    checkVelocities(s);
}

void BuiltBody::checkVelocities(const SimTK::State& s) const {
    m_ground.getMatterSubsystem().getSystem().realize(s, SimTK::Stage::Velocity);
    constexpr double kTolerance = 1e-9;  // rad/s and m/s
    for (const auto& [name, mobod] : m_mobods) {
        const double miss = (mobod.getBodyAngularVelocity(s) - m_w_GS.at(name)).norm();
        if (miss > kTolerance)
            throw InputError("posture: segment " + name +
                             " cannot take the angular velocity asked "
                             "for (its joint misses it by " +
                             std::to_string(miss * 180 / SimTK::Pi) + " deg/s)");
    }
    if ((m_mobods.at(m_base).getBodyOriginVelocity(s) - m_v_G_base).norm() > kTolerance)
        throw InputError("posture: base_velocity needs a free base (body.base_joint: free)");
    if (s.getNUErr() > 0 && s.getUErr().normInf() > kTolerance)
        throw InputError(
            "posture: the initial velocities move a segment fixed in the vehicle "
            "(environment.fixed_segments) or break a joint to one");
}

const std::string& BuiltBody::findSegmentName(const MobilizedBody& b) const {
    for (const auto& [name, mobod] : m_mobods)
        if (mobod.getMobilizedBodyIndex() == b.getMobilizedBodyIndex()) return name;
    throw std::logic_error("BuiltBody: a mobilized body without a segment");
}

void BuiltBody::checkPosture(const SimTK::State& s) const {
    const SimTK::System& system = m_ground.getMatterSubsystem().getSystem();
    system.realize(s, SimTK::Stage::Position);
    constexpr double kTolerance = 1e-6;  // rad and m
    for (const auto& [name, mobod] : m_mobods) {
        const Transform& wanted = m_X_GS.at(name);
        const Transform X_wanted_actual = ~wanted * mobod.getBodyTransform(s);
        const double angle = X_wanted_actual.R().convertRotationToAngleAxis()[0];
        const double offset = X_wanted_actual.p().norm();
        if (std::abs(angle) > kTolerance || offset > kTolerance)
            throw InputError("posture: segment " + name +
                             " cannot take the orientation asked for "
                             "(its joint misses it by " +
                             std::to_string(angle * 180 / SimTK::Pi) + " deg, " +
                             std::to_string(offset * 1000) + " mm)");
    }
}

}  // namespace atb::body
