#pragma once
// A joint's fields (ATB B.3-B.5, E.2-E.4, E.7): its names, number, segments and type; its location
// and axes in its two segments; its flexure and torsion, each a spring or an E.7 function; the
// numbers of its springs, damping and lock, one entry each: the key, the factor from the body
// file's units to SI (or whether it is a length or angles), the bounds and where the value lives.
// The body loader, the resolved writer and the tests' comparisons go through these lists, so a
// field is added here once. The units of an E.7 function's rows and the checks across joints
// (names unique, a tree of segments) stay in the loader.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/enum_field.h"
#include "io/field_keys.h"
#include "io/label_field.h"
#include "io/quantity.h"
#include "model/body.h"

namespace atb::io {

// Every field is required. Without a bound_message the number as written lies within [lo, hi];
// with one, its SI value lies above lo (at or above if lo_inclusive) and at most hi, else the
// error says bound_message.
template <class T>
struct JointNumberField {
    std::string key;
    double (*getFileFactor)(const UnitSystem&);
    double lo;
    double hi;
    bool lo_inclusive;
    std::string bound_message;
    double T::*member;
};

// A required vector: a point (a length, checked as a body length) or yaw, pitch, roll angles.
struct JointVectorField {
    std::string key;
    bool is_length;  // else angles
    Vector3 Joint::*member;
};

// A restoring torque of the joint (B.4): the spring `key`, or instead the E.7 function
// `function_key`, which replaces the spring (left at zero, as ATB sets it). A pin has none of the
// ball_only ones (its torsion).
struct JointTorqueField {
    std::string key;
    std::string function_key;
    bool ball_only;
    JointSpring Joint::*spring;
    std::optional<JointTorqueFunction> Joint::*function;
};

// The fields of an E.7 joint function: its kind and its rows, one per azimuth, of
// min_row_values..max_row_values numbers (|NTHETA|) each.
struct JointFunctionFields {
    EnumField<JointTorqueFunction, JointTorqueFunction::Kind> kind;
    std::string rows_key;
    std::size_t min_row_values;
    std::size_t max_row_values;
};

// The name, number and segments; `description` is accepted and not kept.
const std::vector<LabelField<Joint>>& getJointLabelFields();
const EnumField<Joint, JointType>& getJointTypeField();
const std::vector<JointVectorField>& getJointVectorFields();
const std::vector<JointTorqueField>& getJointTorqueFields();
const JointFunctionFields& getJointFunctionFields();

// A block of numbers of the joint (each of `getFields`): its damping, required, or its B.5 lock,
// which a joint that never locks has not (an optional member).
template <class T, class Member>
struct JointBlockField {
    std::string key;
    Member Joint::*member;
    const std::vector<JointNumberField<T>>& (*getFields)();
};

const JointBlockField<JointDamping, JointDamping>& getJointDampingBlock();
const JointBlockField<JointLock, std::optional<JointLock>>& getJointLockBlock();

const std::vector<JointNumberField<JointSpring>>& getJointSpringFields();
const std::vector<JointNumberField<JointDamping>>& getJointDampingFields();
const std::vector<JointNumberField<JointLock>>& getJointLockFields();

}  // namespace atb::io
