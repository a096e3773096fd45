#include "model/enum_names.h"

namespace atb {

const EnumNames<BaseJoint>& getBaseJointNames() {
    static const EnumNames<BaseJoint> names{{BaseJoint::Weld, "weld"}, {BaseJoint::Free, "free"}};
    return names;
}

const EnumNames<Side>& getSideNames() {
    static const EnumNames<Side> names{{Side::Right, "right"}, {Side::Left, "left"}};
    return names;
}

const EnumNames<IntegratorKind>& getIntegratorNames() {
    static const EnumNames<IntegratorKind> names{
        {IntegratorKind::RungeKuttaMerson, "rk_merson"},
        {IntegratorKind::RungeKutta2, "rk2"},
        {IntegratorKind::RungeKutta3, "rk3"},
        {IntegratorKind::RungeKuttaFeldberg, "rk_feldberg"},
        {IntegratorKind::CPodes, "cpodes"},
        {IntegratorKind::ExplicitEuler, "explicit_euler"},
        {IntegratorKind::ImplicitDamping, "implicit_damping"},
        {IntegratorKind::ImplicitDampingArk4, "implicit_damping_ark4"}};
    return names;
}

const EnumNames<MuscleVariant>& getMuscleVariantNames() {
    static const EnumNames<MuscleVariant> names{{MuscleVariant::Freivalds, "freivalds"},
                                                {MuscleVariant::Atb1989, "atb1989"}};
    return names;
}

const EnumNames<PlaneEdgeRule>& getPlaneEdgeRuleNames() {
    static const EnumNames<PlaneEdgeRule> names{{PlaneEdgeRule::ContactPoint, "contact_point"},
                                                {PlaneEdgeRule::CutArea, "cut_area"}};
    return names;
}

const EnumNames<int>& getAxisNames() {
    static const EnumNames<int> names{{0, "x"}, {1, "y"}, {2, "z"}};
    return names;
}

const EnumNames<MetricKind>& getMetricPeakNames() {
    static const EnumNames<MetricKind> names{{MetricKind::Max, "max"}, {MetricKind::Min, "min"}};
    return names;
}

const EnumNames<CrossingDirection>& getCrossingDirectionNames() {
    static const EnumNames<CrossingDirection> names{{CrossingDirection::RisesAbove, "rises_above"},
                                                    {CrossingDirection::FallsBelow, "falls_below"}};
    return names;
}

const EnumNames<JointType>& getJointTypeNames() {
    static const EnumNames<JointType> names{{JointType::Ball, "ball"}, {JointType::Pin, "pin"}};
    return names;
}

const EnumNames<JointTorqueFunction::Kind>& getJointFunctionKindNames() {
    static const EnumNames<JointTorqueFunction::Kind> names{
        {JointTorqueFunction::Kind::Polynomial, "polynomial"},
        {JointTorqueFunction::Kind::Table, "table"}};
    return names;
}

}  // namespace atb
