#include "sim/output_sampler.h"

#include <algorithm>
#include <cmath>

#include "body/frames.h"
#include "body/joint_resistance.h"
#include "body/lateral_flexion.h"
#include "env/vehicle_pulse.h"
#include "io/did_you_mean.h"
#include "io/quantity.h"
#include "model/input_error.h"
#include "sim/muscle_moments.h"

namespace atb::sim {

using SimTK::State;
using SimTK::Vec3;

namespace {
constexpr double kDegreesPerRadian = 57.295779513082320876798;

ReferenceFrame findReferenceFrame(const body::BuiltBody& b, const std::string& name) {
    if (name == kVehicleReference)
        return {b.findStation("ground", SimTK::Vec3(0)).first, SimTK::Rotation()};
    if (b.isSimulated(name)) return {b.getMobilizedBody(name), SimTK::Rotation()};
    const SimTK::Transform& X_GS = b.getPosturePose(name);
    return {b.findStation(name, SimTK::Vec3(0)).first, X_GS.R(), X_GS.p()};
}

SimTK::Rotation calcReferenceRotationInGround(const State& s, const ReferenceFrame& ref) {
    return ref.body.getBodyRotation(s) * ref.R_BR;
}

// The moment and force the joint applies to its distal segment at the joint centre, in Ground:
// the mobilizer's reaction (on its body at M for a forward mobilizer, on its parent at F for a
// reversed one; M and F coincide at the centre), which holds a locked joint's prescribed torque
// too, or for a closing joint its constraints' reaction, plus the passive joint torque, a pure
// couple (body/joint_resistance.h).
// The force and moment (at the joint centre, in Ground) that a closing joint's constraints apply
// to the distal body. Simbody reports constraint forces with the sign of the equations' left-hand
// side, so the applied ones are their negatives, taken about the body origin.
SimTK::SpatialVec calcClosureLoadOnDistalInGround(const State& s, const body::SimulatedJoint& j) {
    const SimTK::MobilizedBody& distal = j.frames.distal;
    const Vec3 p_GJ = distal.findStationLocationInGround(s, body::toVec3(j.frames.joint->p_D_J_m));
    const Vec3 p_GJ_from_origin = p_GJ - distal.getBodyOriginLocation(s);
    SimTK::SpatialVec F_G(Vec3(0), Vec3(0));
    for (const SimTK::Constraint& c : j.closures) {
        const SimTK::Vector_<SimTK::SpatialVec> forces = c.getConstrainedBodyForcesAsVector(s);
        for (SimTK::ConstrainedBodyIndex k(0); k < c.getNumConstrainedBodies(); ++k) {
            if (c.getMobilizedBodyFromConstrainedBody(k).getMobilizedBodyIndex() !=
                distal.getMobilizedBodyIndex())
                continue;
            const Vec3 f_G = -forces[k][1];
            F_G[1] += f_G;
            F_G[0] += -forces[k][0] - SimTK::cross(p_GJ_from_origin, f_G);  // about the centre
        }
    }
    return F_G;
}

SimTK::SpatialVec calcJointLoadOnDistalInGround(const State& s, const body::SimulatedJoint& j) {
    const SimTK::MobilizedBody& m = j.mobilizer;
    const bool forward =
        !j.closing && m.getMobilizedBodyIndex() == j.frames.distal.getMobilizedBodyIndex();
    SimTK::SpatialVec F_G = j.closing ? calcClosureLoadOnDistalInGround(s, j)
                            : forward ? m.findMobilizerReactionOnBodyAtMInGround(s)
                                      : m.findMobilizerReactionOnParentAtFInGround(s);
    if (!j.locked) {
        const SimTK::Rotation R_GJ1 = j.frames.proximal.getBodyRotation(s) * j.frames.R_P_J1;
        F_G[0] += R_GJ1 * body::calcPassiveJointTorque(body::calcJointKinematics(s, j.frames),
                                                       *j.frames.joint);
    }
    return F_G;
}
}  // namespace

OutputSampler::OutputSampler(const ModelSystem& model) : m_model(model) {
    add("time", [](const State& s) { return s.getTime(); });
    for (const muscle::MuscleForceImpl* m : model.getMuscles()) addMuscleColumns(*m);
    addGroupColumns();
    for (const body::SimulatedJoint& j : model.getBody().getJoints()) addJointColumns(j);
    for (const std::string& segment : model.getExperiment().segment_outputs)
        addSegmentKinematics(segment);
    for (const PointOutput& point : model.getExperiment().point_outputs) addPointKinematics(point);
    for (const AccelerometerOutput& a : model.getExperiment().accelerometers) addAccelerometer(a);
    for (const SegmentAngleOutput& a : model.getExperiment().segment_angles) addSegmentAngle(a);
    for (const AngularOutput& a : model.getExperiment().angular_outputs) addAngularColumns(a);
    for (const JointLoadOutput& j : model.getExperiment().joint_loads) addJointLoadColumns(j);
    for (const std::string& joint : model.getExperiment().muscle_moment_joints)
        for (auto& [column, probe] : makeMuscleMomentColumns(model, joint))
            add(column, std::move(probe));
    addContactColumns();
    addSegmentContactColumns();
    addBeltColumns();
    addEnergyColumns();
    for (const SumOutput& sum : model.getExperiment().sums) addSum(sum);
}

void OutputSampler::add(const std::string& column, Probe probe, SimTK::Stage stage) {
    m_columns.push_back(column);
    m_probes.push_back(std::move(probe));
    m_stages.push_back(stage);
    m_requiredStage = std::max(m_requiredStage, stage);
}

void OutputSampler::addAcceleration(const std::string& column, Probe probe) {
    add(column, std::move(probe), SimTK::Stage::Acceleration);
}

void OutputSampler::addMuscleColumns(const muscle::MuscleForceImpl& m) {
    const std::string p = "muscle." + m.getConfig().id + ".";
    const auto dyn = [&m](const State& s) -> const muscle::MuscleDynamics& {
        return m.getDynamics(s);
    };
    add(p + "force", [dyn](const State& s) { return dyn(s).force_N; });
    add(p + "length", [dyn](const State& s) { return dyn(s).length_m; });
    add(p + "strain", [dyn](const State& s) { return dyn(s).strain; });
    add(p + "strain_rate", [dyn](const State& s) { return dyn(s).strain_rate_per_s; });
    add(p + "recruitment", [dyn](const State& s) { return dyn(s).n; });
    add(p + "activation", [&m](const State& s) { return m.getActivation(s); });
    add(p + "f_l", [dyn](const State& s) { return dyn(s).terms.f_l; });
    add(p + "f_v", [dyn](const State& s) { return dyn(s).terms.f_v; });
    add(p + "f_pe", [dyn](const State& s) { return dyn(s).terms.f_pe; });
    add(p + "f_de", [dyn](const State& s) { return dyn(s).terms.f_de; });
    add(p + "f", [dyn](const State& s) { return dyn(s).f; });
    add(p + "latched", [&m](const State& s) { return m.isLatched(s) ? 1.0 : 0.0; });
    add(p + "fatigue_dose", [&m](const State& s) { return m.getFatigueDose(s); });
    add(p + "time_past_endurance", [&m](const State& s) { return m.getTimePastEndurance(s); });
    add(p + "work", [&m](const State& s) { return m.getWork(s); });
}

void OutputSampler::addGroupColumns() {
    for (const MuscleGroup& g : m_model.getExperiment().musculature.groups) {
        std::vector<const muscle::MuscleForceImpl*> members;
        for (const muscle::MuscleForceImpl* m : m_model.getMuscles())
            for (const MuscleSpec& spec : m_model.getExperiment().musculature.muscles)
                if (spec.id == m->getConfig().id && spec.group == g.name) members.push_back(m);
        if (members.empty()) continue;
        add("group." + g.name + ".force", [members](const State& s) {
            double sum = 0;
            for (const muscle::MuscleForceImpl* m : members) sum += m->getDynamics(s).force_N;
            return sum;
        });
    }
}

void OutputSampler::addJointColumns(const body::SimulatedJoint& j) {
    const std::string p = "joint." + j.frames.joint->name + ".";
    const body::JointFrames frames = j.frames;
    if (j.frames.joint->lock && !j.locked) {  // B.5 locking: 1 while the lock holds the joint
        const SimTK::MobilizedBody mobilizer = j.mobilizer;
        add(p + "locked",
            [mobilizer](const State& s) { return mobilizer.isLocked(s) ? 1.0 : 0.0; });
    }
    if (j.frames.joint->type == JointType::Pin) {
        // The pin angle about the joint y axis from the joint's neutral, positive when the
        // distal z axis turns towards the proximal +x (flexion for knee and elbow).
        add(p + "angle_deg", [frames](const State& s) {
            const SimTK::Rotation R = body::calcJointKinematics(s, frames).R_J1J2;
            return std::atan2(R[0][2], R[2][2]) * kDegreesPerRadian;
        });
        const SimTK::MobilizedBody mobilizer = j.mobilizer;
        const ModelSystem* model = &m_model;
        // Generalized force of all muscles on the pin: their torque about the pin axis (a pin
        // closed by constraints has no generalized coordinate, so no column).
        if (!j.closing)
            add(p + "muscle_torque", [mobilizer, model](const State& s) {
                return model->calcMuscleGeneralizedForces(s)[mobilizer.getFirstUIndex(s)];
            });
        // The passive torque on the distal segment about the pin axis (joint y).
        add(p + "passive_torque", [frames](const State& s) {
            return body::calcPassiveJointTorque(body::calcJointKinematics(s, frames),
                                                *frames.joint)[1];
        });
        return;
    }
    add(p + "passive_torque", [frames](const State& s) {
        return body::calcPassiveJointTorque(body::calcJointKinematics(s, frames), *frames.joint)
            .norm();
    });
    add(p + "flexure_deg", [frames](const State& s) {
        return body::calcJointKinematics(s, frames).angles.flexure_rad * kDegreesPerRadian;
    });
    add(p + "azimuth_deg", [frames](const State& s) {
        return body::calcJointKinematics(s, frames).angles.azimuth_rad * kDegreesPerRadian;
    });
    add(p + "torsion_deg", [frames](const State& s) {
        return body::calcJointKinematics(s, frames).angles.torsion_rad * kDegreesPerRadian;
    });
    add(p + "lateral_flexion_deg", [frames](const State& s) {
        return body::calcLateralFlexionAngle(body::calcJointKinematics(s, frames).R_J1J2) *
               kDegreesPerRadian;
    });
}

void OutputSampler::addSegmentAngle(const SegmentAngleOutput& a) {
    const body::BuiltBody& b = m_model.getBody();
    const auto axisInGround = [&b](const std::string& segment, int axis, const State& s) {
        const SimTK::Rotation R_GS = b.isSimulated(segment)
                                         ? b.getMobilizedBody(segment).getBodyRotation(s)
                                         : b.getPosturePose(segment).R();
        return SimTK::UnitVec3(R_GS.col(axis));
    };
    add(a.name, [a, axisInGround](const State& s) {
        const double c =
            ~axisInGround(a.segment_a, a.axis, s) * axisInGround(a.segment_b, a.axis, s);
        const double angle = std::acos(std::clamp(c, -1.0, 1.0)) * kDegreesPerRadian;
        return a.included ? 180.0 - angle : angle;
    });
}

// The segment frame's origin (its anatomical centre of mass) relative to the vehicle, its ATB
// yaw, pitch and roll, and the origin's velocity and acceleration.
void OutputSampler::addSegmentKinematics(const std::string& segment) {
    const std::string p = "segment." + segment + ".";
    const SimTK::MobilizedBody body = m_model.getBody().getMobilizedBody(segment);
    addStationColumns(p, body, SimTK::Vec3(0),
                      findReferenceFrame(m_model.getBody(), kVehicleReference));
    addYawPitchRollColumns(p, [body](const State& s) { return body.getBodyRotation(s); });
    add(p + "lateral_tilt_deg", [body](const State& s) {
        return body::calcLateralTiltAngle(body.getBodyRotation(s)) * kDegreesPerRadian;
    });
}

// ATB's yaw, pitch and roll (z-y-x body sequence, deg) of the rotation R_RS(s).
void OutputSampler::addYawPitchRollColumns(const std::string& prefix,
                                           std::function<SimTK::Rotation(const State&)> R_RS) {
    const char* angles[] = {"yaw_deg", "pitch_deg", "roll_deg"};
    for (int i = 0; i < 3; ++i)
        add(prefix + angles[i], [R_RS, i](const State& s) {
            const SimTK::Vec3 ypr = R_RS(s).convertThreeAxesRotationToThreeAngles(
                SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis);
            return ypr[i] * kDegreesPerRadian;
        });
}

// Per plane contact: the normal force (N), deflection (m) and friction force in Ground (N).
void OutputSampler::addContactColumns() {
    const env::PlaneContactForce* contacts = m_model.getContacts();
    if (!contacts) return;
    for (std::size_t i = 0; i < contacts->getPairs().size(); ++i) {
        const PlaneContact& c = *contacts->getPairs()[i].spec;
        const std::string p = "contact." + c.plane + "." + c.segment + ".";
        add(p + "force", [contacts, i](const State& s) {
            return contacts->calcContactState(s, i).normal_force_N;
        });
        add(p + "deflection", [contacts, i](const State& s) {
            return contacts->calcContactState(s, i).deflection_m;
        });
        for (int axis = 0; axis < 3; ++axis)
            add(p + "friction." + "xyz"[axis], [contacts, i, axis](const State& s) {
                return contacts->calcContactState(s, i).friction_G[axis];
            });
    }
}

// Per segment-segment contact, as for the planes: the normal force (N) and deflection (m, minus
// the gap while apart).
void OutputSampler::addSegmentContactColumns() {
    const env::SegmentContactForce* contacts = m_model.getSegmentContacts();
    if (!contacts) return;
    for (std::size_t i = 0; i < contacts->getPairs().size(); ++i) {
        const SegmentContact& c = *contacts->getPairs()[i].spec;
        const std::string p = "segment_contact." + c.segment + "." + c.other_segment + ".";
        add(p + "force", [contacts, i](const State& s) {
            return contacts->calcContactState(s, i).normal_force_N;
        });
        add(p + "deflection", [contacts, i](const State& s) {
            return contacts->calcContactState(s, i).deflection_m;
        });
    }
}

// Per belt: the largest span tension and the end spans' tensions (N), as ATB reports them, and
// the number of belt points the belt lies on (ends included).
void OutputSampler::addBeltColumns() {
    const auto& belts = m_model.getBelts();
    for (std::size_t i = 0; i < belts.size(); ++i) {
        const env::BeltForce* belt = belts[i];
        const std::string p = "belt." + m_model.getExperiment().environment.belts[i].name + ".";
        add(p + "max_force",
            [belt](const State& s) { return belt->calcBeltState(s).max_tension_N; });
        add(p + "first_force",
            [belt](const State& s) { return belt->calcBeltState(s).span_tension_N.front(); });
        add(p + "last_force",
            [belt](const State& s) { return belt->calcBeltState(s).span_tension_N.back(); });
        add(p + "points_on_path", [belt](const State& s) {
            return static_cast<double>(belt->getPath(s).stations.size());
        });
    }
}

void OutputSampler::addPointKinematics(const PointOutput& point) {
    addStationColumns("point." + point.name + ".",
                      m_model.getBody().getMobilizedBody(point.segment), body::toVec3(point.p_S_m),
                      findReferenceFrame(m_model.getBody(), point.relative_to));
}

// What an accelerometer fixed in the segment reads, in g (9.80665 m/s^2) along the axes of
// `a.axes` (the segment's own unless another segment or the vehicle is named), and its magnitude.
// The kinematics are relative to the vehicle, which does not rotate, so the station's inertial
// acceleration is its acceleration in Ground plus the vehicle's a(t) (env/vehicle_pulse.h); an
// accelerometer reads that minus gravity (ATB H.1, MSG < 0).
void OutputSampler::addAccelerometer(const AccelerometerOutput& a) {
    const SimTK::MobilizedBody body = m_model.getBody().getMobilizedBody(a.segment);
    const SimTK::Vec3 p_B = body::toVec3(a.p_S_m);
    const Experiment& e = m_model.getExperiment();
    const SimTK::Vec3 g_G =
        a.subtract_gravity ? body::toVec3(e.loading.gravity_G_m_per_s2) : SimTK::Vec3(0);
    const VehiclePulse* pulse = e.environment.pulse ? &*e.environment.pulse : nullptr;
    const double g0 = io::findUnitFactor("g", io::Dimension::Acceleration);
    const ReferenceFrame axes_R = findReferenceFrame(m_model.getBody(), a.axes);
    const auto read_B = [body, p_B, g_G, pulse, g0, axes_R](const State& s) {
        SimTK::Vec3 a_G = body.findStationAccelerationInGround(s, p_B) - g_G;
        if (pulse) a_G += env::calcVehicleAcceleration(*pulse, s.getTime());
        return SimTK::Vec3(~calcReferenceRotationInGround(s, axes_R) * a_G / g0);
    };
    const std::string p = "accel." + a.name + ".";
    const char* axes[] = {"x_g", "y_g", "z_g"};
    for (int i = 0; i < 3; ++i)
        addAcceleration(p + axes[i], [read_B, i](const State& s) { return read_B(s)[i]; });
    addAcceleration(p + "resultant_g", [read_B](const State& s) { return read_B(s).norm(); });
}

// The segment's angular velocity relative to the reference (rad/s) and its angular acceleration
// (rad/s^2) in the reference's axes (ATB H.5, H.4). [U] The acceleration is the time derivative
// of the relative angular velocity as seen in the reference, alpha_GS - alpha_GR - w_GR x w_GS
// (Simbody's findBodyAngularAccelerationInAnotherBody), so the al* columns are the rates of
// the w* columns; for a reference that does not rotate it is the difference of the absolute
// angular accelerations.
void OutputSampler::addAngularColumns(const AngularOutput& a) {
    const SimTK::MobilizedBody body = m_model.getBody().getMobilizedBody(a.segment);
    const ReferenceFrame ref = findReferenceFrame(m_model.getBody(), a.relative_to);
    const auto w_R = [body, ref](const State& s) {
        return SimTK::Vec3(~ref.R_BR * body.findBodyAngularVelocityInAnotherBody(s, ref.body));
    };
    const auto alpha_R = [body, ref](const State& s) {
        return SimTK::Vec3(~ref.R_BR * body.findBodyAngularAccelerationInAnotherBody(s, ref.body));
    };
    const std::string p = "angular." + a.segment + "." + a.relative_to + ".";
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
        add(p + "w" + axes[i], [w_R, i](const State& s) { return w_R(s)[i]; });
    for (int i = 0; i < 3; ++i)
        addAcceleration(p + "al" + axes[i], [alpha_R, i](const State& s) { return alpha_R(s)[i]; });
    addYawPitchRollColumns(p, [body, ref](const State& s) {
        return ~calcReferenceRotationInGround(s, ref) * body.getBodyRotation(s);
    });
}

// The force (N) and moment (N m) the joint applies to its distal segment at the joint centre
// (ATB H.9), in the axes of the named segment or the vehicle: from the mobilizer's reaction or
// the constraint forces, so at Stage::Acceleration.
void OutputSampler::addJointLoadColumns(const JointLoadOutput& load) {
    const Experiment& e = m_model.getExperiment();
    const body::SimulatedJoint* joint = m_model.getBody().findJoint(*e.body.findJoint(load.joint));
    const ReferenceFrame ref = findReferenceFrame(m_model.getBody(), load.axes);
    const auto F_R = [joint, ref](const State& s) {
        const SimTK::Rotation R_RG = ~calcReferenceRotationInGround(s, ref);
        const SimTK::SpatialVec F_G = calcJointLoadOnDistalInGround(s, *joint);
        return SimTK::SpatialVec(R_RG * F_G[0], R_RG * F_G[1]);
    };
    const std::string p = "joint_load." + load.joint + "." + load.axes + ".";
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
        addAcceleration(p + "f" + axes[i], [F_R, i](const State& s) { return F_R(s)[1][i]; });
    for (int i = 0; i < 3; ++i)
        addAcceleration(p + "m" + axes[i], [F_R, i](const State& s) { return F_R(s)[0][i]; });
}

// Position (m) of a station from the reference's origin, and its velocity (m/s) and acceleration
// (m/s^2) as seen in the reference (the time derivatives in R), all in R's axes.
void OutputSampler::addStationColumns(const std::string& prefix, const SimTK::MobilizedBody& body,
                                      const SimTK::Vec3& p_B, const ReferenceFrame& ref) {
    const auto p_R = [body, p_B, ref](const State& s) {
        return ~ref.R_BR *
               (body.findStationLocationInAnotherBody(s, p_B, ref.body) - ref.p_B_origin);
    };
    const auto v_R = [body, p_B, ref](const State& s) {
        return ~ref.R_BR * body.findStationVelocityInAnotherBody(s, p_B, ref.body);
    };
    const auto a_R = [body, p_B, ref](const State& s) {
        return ~ref.R_BR * body.findStationAccelerationInAnotherBody(s, p_B, ref.body);
    };
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        add(prefix + axes[i], [p_R, i](const State& s) { return p_R(s)[i]; });
        add(prefix + "v" + axes[i], [v_R, i](const State& s) { return v_R(s)[i]; });
        addAcceleration(prefix + "a" + axes[i], [a_R, i](const State& s) { return a_R(s)[i]; });
    }
}

void OutputSampler::addEnergyColumns() {
    const SimTK::MultibodySystem& system = m_model.getSystem();
    add("energy.kinetic", [&system](const State& s) { return system.calcKineticEnergy(s); });
    add("energy.potential", [&system](const State& s) { return system.calcPotentialEnergy(s); });
    const auto& muscles = m_model.getMuscles();
    add("energy.muscle_work", [&muscles](const State& s) {
        double sum = 0;
        for (const muscle::MuscleForceImpl* m : muscles) sum += m->getWork(s);
        return sum;
    });
}

void OutputSampler::addSum(const SumOutput& sum) {
    std::vector<std::size_t> parts;
    for (const std::string& column : sum.columns) {
        const auto it = std::find(m_columns.begin(), m_columns.end(), column);
        if (it == m_columns.end())
            throw InputError(m_model.getExperiment().source_file + ": outputs.sums '" + sum.name +
                             "': unknown column '" + column + "'" +
                             io::didYouMean(column, m_columns));
        parts.push_back(static_cast<std::size_t>(it - m_columns.begin()));
    }
    std::vector<Probe> probes;
    SimTK::Stage stage = SimTK::Stage::Dynamics;
    for (std::size_t i : parts) {
        probes.push_back(m_probes[i]);
        stage = std::max(stage, m_stages[i]);
    }
    Probe probe = [probes](const State& s) {
        double total = 0;
        for (const Probe& p : probes) total += p(s);
        return total;
    };
    add(sum.name, std::move(probe), stage);
}

std::vector<double> OutputSampler::sample(const State& s) const {
    std::vector<double> row;
    row.reserve(m_probes.size());
    for (const Probe& p : m_probes) row.push_back(p(s));
    return row;
}

}  // namespace atb::sim
