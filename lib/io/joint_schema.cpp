#include "io/joint_schema.h"

#include <limits>

namespace atb::io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

double getNoFactor(const UnitSystem&) { return 1; }
double getTorqueFactor(const UnitSystem& u) { return u.torque(); }
double getAngularVelocityFactor(const UnitSystem& u) { return u.angularVelocity(); }

// B.5 fields 4-6 (`lock:`) are each > 0: with T_lock = 0 ATB never locks, and with a zero unlock
// threshold the rule could never lock the joint, so such a joint has no lock.
const char* const kLockBound = "must be > 0 (a joint that never locks has no lock)";

}  // namespace

const std::vector<LabelField<Joint>>& getJointLabelFields() {
    static const std::vector<LabelField<Joint>> fields{
        {"name", true, &Joint::name},
        {"number", true, &Joint::number},
        {"description", false, std::monostate{}},
        {"proximal", true, &Joint::proximal, true},
        {"distal", true, &Joint::distal, true},
    };
    return fields;
}

const EnumField<Joint, JointType>& getJointTypeField() {
    static const EnumField<Joint, JointType> field{"type", getJointTypeNames, "joint type", true,
                                                   &Joint::type};
    return field;
}

const std::vector<JointVectorField>& getJointVectorFields() {
    static const std::vector<JointVectorField> fields{
        {"location_in_proximal", true, &Joint::p_P_J_m},
        {"location_in_distal", true, &Joint::p_D_J_m},
        {"axes_ypr_in_proximal", false, &Joint::ypr_P_J_rad},
        {"axes_ypr_in_distal", false, &Joint::ypr_D_J_rad},
    };
    return fields;
}

const std::vector<JointTorqueField>& getJointTorqueFields() {
    static const std::vector<JointTorqueField> fields{
        {"flexure", "flexure_function", false, &Joint::flexure, &Joint::flexure_function},
        {"torsion", "torsion_function", true, &Joint::torsion, &Joint::torsion_function},
    };
    return fields;
}

const JointFunctionFields& getJointFunctionFields() {
    using F = JointTorqueFunction;
    static const JointFunctionFields fields{
        {"kind", getJointFunctionKindNames, "joint function kind", true, &F::kind}, "rows", 2, 50};
    return fields;
}

const std::vector<JointNumberField<JointSpring>>& getJointSpringFields() {
    using S = JointSpring;
    static const std::vector<JointNumberField<S>> fields{
        {"k1", [](const UnitSystem& u) { return u.torquePerAngle(1); }, -kInf, kInf, true, "",
         &S::k1_Nm_per_rad},
        {"k2", [](const UnitSystem& u) { return u.torquePerAngle(2); }, -kInf, kInf, true, "",
         &S::k2_Nm_per_rad2},
        {"k3", [](const UnitSystem& u) { return u.torquePerAngle(3); }, -kInf, kInf, true, "",
         &S::k3_Nm_per_rad3},
        {"energy_dissipation", getNoFactor, 0, 1, true, "", &S::energy_dissipation},
        {"stop", [](const UnitSystem& u) { return u.angle_rad; }, 0, kPi, true,
         "out of range: the stop angle must be within [0, 180] deg", &S::stop_angle_rad},
    };
    return fields;
}

const std::vector<JointNumberField<JointDamping>>& getJointDampingFields() {
    using D = JointDamping;
    static const std::vector<JointNumberField<D>> fields{
        {"viscous", [](const UnitSystem& u) { return u.viscousTorque(); }, 0, 1e12, true, "",
         &D::viscous_Nms_per_rad},
        {"coulomb", getTorqueFactor, 0, 1e12, true, "", &D::coulomb_Nm},
        {"coulomb_full_velocity", getAngularVelocityFactor, 0, kInf, false,
         "must be > 0 (ATB stops with error 294)", &D::coulomb_full_velocity_rad_per_s},
    };
    return fields;
}

const std::vector<JointNumberField<JointLock>>& getJointLockFields() {
    using L = JointLock;
    static const std::vector<JointNumberField<L>> fields{
        {"torque_limit", getTorqueFactor, 0, kInf, false, kLockBound, &L::lock_torque_Nm},
        {"unlock_torque", getTorqueFactor, 0, kInf, false, kLockBound, &L::unlock_torque_Nm},
        {"unlock_speed", getAngularVelocityFactor, 0, kInf, false, kLockBound,
         &L::unlock_speed_rad_per_s},
    };
    return fields;
}

const JointBlockField<JointDamping, JointDamping>& getJointDampingBlock() {
    static const JointBlockField<JointDamping, JointDamping> block{"damping", &Joint::damping,
                                                                   getJointDampingFields};
    return block;
}

const JointBlockField<JointLock, std::optional<JointLock>>& getJointLockBlock() {
    static const JointBlockField<JointLock, std::optional<JointLock>> block{"lock", &Joint::lock,
                                                                            getJointLockFields};
    return block;
}

}  // namespace atb::io
