#pragma once
// The fields of the experiment's listed outputs (outputs.points, accelerometers, segment_angles,
// angular, joint_loads and sums), one entry each: the key, what it names (which says how the
// loader checks it) and where it lives. The loader, the resolved writer and the tests' comparisons
// go through these lists, so a field is added here once; defaults that depend on another field (an
// accelerometer's axes are its segment's) and the checks across outputs stay in the loader.

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "io/field_keys.h"
#include "model/experiment.h"

namespace atb::io {

template <class T>
struct OutputField {
    enum class Kind {
        Name,              // a column name
        SimulatedSegment,  // a simulated segment
        SimulatedJoint,    // a joint between two simulated segments
        Reference,         // a segment of the body (simulated or not) or the vehicle
        Point,             // a point in the segment's axes, a length with its unit per axis
        Flag,
        SegmentPair,  // two segments [A, B] of the body (simulated or not)
        Axis,         // x, y or z (model/enum_names.h)
        Columns,      // a list of at least one column name
    };
    std::string key;
    Kind kind;
    bool required;
    std::variant<std::string T::*, Vector3 T::*, bool T::*, int T::*, std::vector<std::string> T::*,
                 std::array<std::string T::*, 2>>
        member;  // as the kind says
};

const std::vector<OutputField<PointOutput>>& getPointOutputFields();
const std::vector<OutputField<AccelerometerOutput>>& getAccelerometerFields();
const std::vector<OutputField<SegmentAngleOutput>>& getSegmentAngleFields();
const std::vector<OutputField<AngularOutput>>& getAngularOutputFields();
const std::vector<OutputField<JointLoadOutput>>& getJointLoadOutputFields();
const std::vector<OutputField<SumOutput>>& getSumFields();

}  // namespace atb::io
