// lib/io/experiment_writer.h: the resolved experiment loads back to the same Experiment, field by
// field, for every experiment in experiments/ (and its control case) and for one built to touch
// every field.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "io/experiment_loader.h"
#include "io/experiment_writer.h"
#include "io/added_mass_schema.h"
#include "io/environment_schema.h"
#include "io/joint_schema.h"
#include "io/loading_schema.h"
#include "io/metric_schema.h"
#include "io/muscle_parameter_schema.h"
#include "io/muscle_schema.h"
#include "io/output_schema.h"
#include "io/posture_schema.h"
#include "io/segment_schema.h"
#include "io/selection_schema.h"
#include "io/simulation_schema.h"
#include "io/yaml_node.h"
#include "support/joint_function_comparison.h"
#include "support/label_comparison.h"

namespace atb::io {
namespace {

constexpr double kRelativeRoundoff = 1e-12;

// Both sides of every musculature mechanism: a correction on the mirrored side, a second file
// published on the left and mirrored to the right with a via point, a ground point, a repeated
// group and file-level parameters in other units, and overrides on all, a group and a muscle.
// An environment of every kind: functions of each kind in other units (a polynomial with and
// without a range, a constant used as a force, a percentage, one function used several times),
// bounded (by the cut-area edge rule) and unbounded planes on the vehicle and on a segment,
// contacts with and without damping on several segments, segment-segment contacts (one with a
// segment not simulated), two belts, a pulse along an oblique direction and a fixed segment; the
// posture seated on two planes; and every kind of output.
const std::string kExperimentYaml = std::string(R"(
name: writer_round_trip
description: "every field of the resolved writer: ~ null, true, #"
body:
  file: )") + ATB_SOURCE_DIR + R"(/bodies/gebod_50th_male.yaml
  segments: [RUA, RLA]
  base: RUA
  base_joint: free
  locked_joints: [RE]
posture:
  base_position: [0.1 m, 2 in, -30 cm]
  base_velocity: [1 m/s, 0, -20 in/s]
  segments:
    RUA: {yaw: 5 deg, pitch: -10 deg, roll: 0.1 rad, angular_velocity: [0, 90 deg/s, 0.5 rad/s]}
    RLA: {pitch: -80 deg}
  seat_on: {planes: [pan, back], clearance: 2 mm}
musculature:
  - file: )" + ATB_SOURCE_DIR + R"(/muscles/elbow.yaml
    side: both
    corrections: {brachialis_l: origin_distal_half}
  - side: right
    include: [deltoid_anterior_r]
    inline:
      region: shoulder_test
      units: {length: in, force: lbf, time: ms}
      side: left
      defaults: {variant: atb1989, ftyp1: 30, rectim: 80, latch_release: 150}
      groups:
        - {name: elbow_flexors, antagonists: [elbow_extensors]}
        - {name: shoulder_flexors, action: flexion, antagonists: []}
      muscles:
        - muscle: deltoid
          section: anterior
          group: shoulder_flexors
          fscale: 50
          origin: {segment: ground, point: [1, -2, 3]}
          via: [{segment: LUA, point: [0.5, -0.25, -1]}, {segment: UT, point: [0, -6, -4]}]
          insertion: {segment: LUA, point: [0.3, -0.7, 2]}
          del: 20
          start_recruited: yes
          pre_strain: 0.1
        - muscle: deltoid
          section: posterior
          fscale: 40
          origin: {segment: UT, point: [-1, -6, -4]}
          insertion: {segment: LUA, point: [-0.3, -0.7, 2]}
muscle_parameters:
  all: {ftyp1: 40}
  groups: {elbow_extensors: {fmu: 30, rectim: 0.05 s, del: 0.01 s, clasp_knife_rate: 65 /s}}
  muscles:
    brachialis_r: {rest_length: 12 cm, pre_strain: 0.05, latch_release: 0.2 s, start_recruited: true,
                   variant: atb1989, clasp_knife_rate: 80 1/s}
voluntary_groups: [elbow_flexors, shoulder_flexors]
loading:
  gravity: [0, 0.5 in/s^2, 1 g]
  added_masses:
    - {name: dumbbell, segment: RLA, point: [0 in, 0.1 in, 8 in], mass: 10 lb}
    - {name: cuff, segment: RUA, point: [0.01 m, 0, 0], mass: 300 g}
environment:
  functions:
    pad_fd:
      table: [[0, 0], [0.5, 30], [2, 400]]
      x_unit: in
      y_unit: lbf
    pad_damping:
      polynomial: [1, 20, -0.5]
      range: [0.1, 3]
      x_unit: cm
      y_unit: kN
    open_polynomial:
      polynomial: [0, 500]
      x_unit: mm
      y_unit: N
    rate_ramp:
      table: [[-10, 0], [0, 0], [4, 1]]
      x_unit: in/s
    damping_constant: {constant: 3, y_unit: lbf, note: a constant fits any deflection}
    friction_table:
      quadratic_table: [[0, 0.3], [0.01, 0.5], [0.02, 0.6]]
      x_unit: m
    friction_half: {constant: 50, y_unit: "%"}
    webbing:
      table: [[0, 0], [0.1, 2], [1, 30]]
      y_unit: kN
    webbing_set: {table: [[0, 0.3], [0.5, 0.6]]}
    belt_mu: {table: [[0, 0.4], [1, 0.2]]}
    pad_r: {table: [[0, 0.8], [2, 0.4]], x_unit: cm}
    rate_push: {table: [[0, 0], [10, 5]], x_unit: in/s, y_unit: lbf}
    pad_spike: {table: [[0, 0], [2, 50], [4, 0]], x_unit: mm, y_unit: lbf}
    sled:
      half_sine: {peak: 9.4, duration: 100}
      x_unit: ms
      y_unit: g
  planes:
    - {name: pan, points: [[10, 8, -10], [28, 8, -12], [10, -8, -10]], unit: in, edge_rule: cut_area}
    - {name: back, segment: vehicle, points: [[0, 0, 0], [0.1 m, 0, -0.5 m], [0, -0.3 m, 0]],
       bounded: false}
    - {name: cuff_plate, segment: UT, points: [[1, 2, 3], [4, 5, 7], [1, -2, 3]], unit: cm, bounded: no}
  contacts:
    - {plane: pan, segments: [RUA, RLA], force: pad_fd, damping: pad_damping, rate_factor: rate_ramp,
       friction: friction_table, friction_velocity: 3 in/s, contact_point_fraction: 0.25,
       unloading: {r_factor: pad_r, permanent_set: 0.25, spike: pad_spike}}
    - {plane: back, segments: [RLA], force: open_polynomial, damping: damping_constant,
       rate_factor: rate_ramp, friction: friction_half}
    - {plane: cuff_plate, segments: [RUA], force: pad_fd, friction: friction_half,
       contact_point_fraction: 0, rate_force: rate_push}
  segment_contacts:
    - {segment: RUA, other_segment: UT, force: pad_fd, friction: friction_table,
       contact_point_fraction: 0.5}
    - {segment: RLA, other_segment: RUA, force: open_polynomial, damping: damping_constant,
       rate_factor: rate_ramp, friction: friction_half, friction_velocity: 1 in/s}
  belts:
    - name: strap
      force: webbing
      unloading: {r_factor: 0.1, permanent_set: webbing_set}
      slack: -5 mm
      max_iterations: 12
      tolerance: 0.5 mm
      unit: cm
      points:
        - {segment: vehicle, point: [10, -20, -30]}
        - {segment: RLA, point: [0, 1.5, 2], on_ellipsoid: true, leaves_path: true, friction: 0.3}
        - {segment: UT, point: [3, 0, -4], friction: belt_mu}
        - {segment: vehicle, point: [10, 20, -30]}
    - name: loose
      force: webbing
      points: [{segment: vehicle, point: [0.1 m, 0, 0]}, {segment: RUA, point: [0, 0.05 m, 0]}]
  pulse: {direction: [1, 2, -2], acceleration: sled}
  fixed_segments: [RUA]
simulation: {duration: 300 ms, output_interval: 1 ms, integrator: rk_feldberg, accuracy: 1e-7,
             max_step: 0.5 ms}
outputs:
  segments: [RLA, RUA]
  points:
    - {name: wrist, segment: RLA, point: [0, 0, 10 in]}
    - {name: elbow_tip, segment: RUA, point: [-1 cm, 0, 0.15 m], relative_to: UT}
  accelerometers:
    - {name: wrist_accel, segment: RLA, point: [0.5 in, 0, 10 in], axes: vehicle}
    - {name: arm_total, segment: RUA, point: [0, 0, 0], subtract_gravity: false}
  segment_angles:
    - {name: elbow_angle, segments: [RUA, RLA], axis: z, included: true}
    - {name: arm_x, segments: [UT, RUA], axis: x}
  angular:
    - {segment: RLA, relative_to: RUA}
    - {segment: RUA}
    - {segment: RLA, relative_to: H}
  joint_loads:
    - {joint: RE, axes: UT}
    - {joint: RE}
  muscle_moments: [RE]
  sums:
    - {name: both_angles, columns: [elbow_angle, arm_x]}
metrics:
  - {name: early, quantity: elbow_angle, at: 100 ms, reference: 12.5, reference_note: "Fig. 3: 12.5"}
  - {name: highest, quantity: arm_x, peak: max, scale: 0.5}
  - {name: lowest, quantity: arm_x, peak: min, reference: -1}
  - {name: wrist_drop_mm, quantity: point.wrist.z, at: 0.2 s, relative_to_initial: true, scale: -1000}
  - {name: lift_off, quantity: time, when: {quantity: elbow_angle, rises_above: 1.2}}
  - {name: drop, quantity: elbow_angle, when: {quantity: arm_x, falls_below: -0.3}}
)";

// Equal infinities (an open function range) are close too.
void expectClose(double expected, double actual, const std::string& field) {
    EXPECT_TRUE(actual == expected ||
                std::abs(actual - expected) <=
                    kRelativeRoundoff * std::max(std::abs(expected), std::abs(actual)))
        << field << ": expected " << expected << ", got " << actual;
}

void expectClose(const Vector3& expected, const Vector3& actual, const std::string& field) {
    for (int i = 0; i < 3; ++i)
        expectClose(expected[i], actual[i], field + "[" + std::to_string(i) + "]");
}

void expectClose(const std::optional<double>& expected, const std::optional<double>& actual,
                 const std::string& field) {
    ASSERT_EQ(expected.has_value(), actual.has_value()) << field;
    if (expected) expectClose(*expected, *actual, field);
}

void expectSegmentsEqual(const Segment& a, const Segment& b) {
    SCOPED_TRACE("segment " + a.name);
    testing::expectLabelsEqual(getSegmentLabelFields(), a, b, "segment");
    const SegmentMassField& mass = getSegmentMassField();
    expectClose(a.*mass.member, b.*mass.member, mass.key);
    for (const SegmentVectorField& f : getSegmentVectorFields())
        expectClose(f.get(a), f.get(b), f.key);
}

template <class T>
void expectJointNumbersEqual(const std::vector<JointNumberField<T>>& fields, const T& a, const T& b,
                             const std::string& which) {
    for (const JointNumberField<T>& f : fields)
        expectClose(a.*f.member, b.*f.member, which + "." + f.key);
}

void expectJointsEqual(const Joint& a, const Joint& b) {
    SCOPED_TRACE("joint " + a.name);
    testing::expectLabelsEqual(getJointLabelFields(), a, b, "joint");
    const EnumField<Joint, JointType>& type = getJointTypeField();
    EXPECT_EQ(a.*type.member, b.*type.member) << type.key;
    for (const JointVectorField& f : getJointVectorFields())
        expectClose(a.*f.member, b.*f.member, f.key);
    for (const JointTorqueField& f : getJointTorqueFields()) {
        expectJointNumbersEqual(getJointSpringFields(), a.*f.spring, b.*f.spring, f.key);
        testing::expectJointFunctionsEqual(
            a.*f.function, b.*f.function, f.function_key,
            [](double x, double y, const std::string& g) { expectClose(x, y, g); });
    }
    const auto& damping = getJointDampingBlock();
    expectJointNumbersEqual(damping.getFields(), a.*damping.member, b.*damping.member, damping.key);
    const auto& lock = getJointLockBlock();
    ASSERT_EQ((a.*lock.member).has_value(), (b.*lock.member).has_value()) << lock.key;
    if (a.*lock.member)
        expectJointNumbersEqual(lock.getFields(), *(a.*lock.member), *(b.*lock.member), lock.key);
}

// source_file is where the data was read from, so it differs by design.
void expectBodiesEqual(const Body& a, const Body& b) {
    testing::expectLabelsEqual(getBodyLabelFields(), a, b, "body");
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i)
        expectSegmentsEqual(a.segments[i], b.segments[i]);
    ASSERT_EQ(a.joints.size(), b.joints.size());
    for (std::size_t i = 0; i < a.joints.size(); ++i) expectJointsEqual(a.joints[i], b.joints[i]);
}

void expectSelectionsEqual(const BodySelection& a, const BodySelection& b) {
    for (const SelectionField& f : getSelectionFields())
        std::visit([&](auto m) { EXPECT_EQ(a.*m, b.*m) << "body." << f.key; }, f.member);
}

// Numbers and vectors to round-off, the rest exactly.
template <class V>
void expectValuesEqual(const V& a, const V& b, const std::string& key) {
    EXPECT_EQ(a, b) << key;
}

void expectValuesEqual(double a, double b, const std::string& key) { expectClose(a, b, key); }

void expectValuesEqual(const Vector3& a, const Vector3& b, const std::string& key) {
    expectClose(a, b, key);
}

void expectValuesEqual(const std::optional<double>& a, const std::optional<double>& b,
                       const std::string& key) {
    expectClose(a, b, key);
}

void expectValuesEqual(const std::map<std::string, SegmentOrientation>& a,
                       const std::map<std::string, SegmentOrientation>& b, const std::string& key) {
    ASSERT_EQ(a.size(), b.size()) << key;
    for (const auto& [name, o] : a) {
        ASSERT_EQ(b.count(name), 1u) << key << " " << name;
        for (const OrientationField& f : getOrientationFields())
            expectClose(o.*f.member, b.at(name).*f.member, key + "." + name + "." + f.key);
    }
}

void expectValuesEqual(const std::optional<Seating>& a, const std::optional<Seating>& b,
                       const std::string& key) {
    ASSERT_EQ(a.has_value(), b.has_value()) << key;
    if (!a) return;
    for (const SeatingField& f : getSeatingFields())
        std::visit([&](auto m) { expectValuesEqual((*a).*m, (*b).*m, key + "." + f.key); },
                   f.member);
}

void expectPosturesEqual(const Posture& a, const Posture& b) {
    for (const PostureField& f : getPostureFields())
        std::visit([&](auto m) { expectValuesEqual(a.*m, b.*m, "posture." + f.key); }, f.member);
}

void expectMusclesEqual(const MuscleSpec& a, const MuscleSpec& b) {
    SCOPED_TRACE("muscle " + a.id);
    EXPECT_EQ(a.id, b.id);
    testing::expectLabelsEqual(getMuscleLabelFields(), a, b, "muscle");
    EXPECT_EQ(a.side, b.side);
    EXPECT_EQ(a.region, b.region);
    const MuscleForceField& force = getMuscleForceField();
    expectClose(a.*force.member, b.*force.member, force.key);
    ASSERT_EQ(a.path.size(), b.path.size());
    for (std::size_t i = 0; i < a.path.size(); ++i) {
        EXPECT_EQ(a.path[i].segment, b.path[i].segment) << "path[" << i << "]";
        expectClose(a.path[i].p_S_m, b.path[i].p_S_m, "path[" + std::to_string(i) + "]");
    }
    for (const io::MuscleNumberField& f : io::getMuscleNumberFields())
        expectClose(f.get(a), f.get(b), f.key);
    EXPECT_EQ(a.variant, b.variant);
    EXPECT_EQ(a.start_recruited, b.start_recruited);
}

void expectMusculaturesEqual(const Musculature& a, const Musculature& b) {
    ASSERT_EQ(a.muscles.size(), b.muscles.size());
    for (std::size_t i = 0; i < a.muscles.size(); ++i)
        expectMusclesEqual(a.muscles[i], b.muscles[i]);
    ASSERT_EQ(a.groups.size(), b.groups.size());
    for (std::size_t i = 0; i < a.groups.size(); ++i)
        testing::expectLabelsEqual(getMuscleGroupLabelFields(), a.groups[i], b.groups[i],
                                   "group " + a.groups[i].name);
}

void expectValuesEqual(const std::vector<AddedMass>& a, const std::vector<AddedMass>& b,
                       const std::string& key) {
    ASSERT_EQ(a.size(), b.size()) << key;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (const AddedMassField& f : getAddedMassFields())
            std::visit(
                [&](auto m) {
                    expectValuesEqual(a[i].*m, b[i].*m,
                                      key + "[" + std::to_string(i) + "]." + f.key);
                },
                f.member);
}

void expectLoadingsEqual(const Loading& a, const Loading& b) {
    for (const LoadingField& f : getLoadingFields())
        std::visit([&](auto m) { expectValuesEqual(a.*m, b.*m, "loading." + f.key); }, f.member);
}

void expectSimulationsEqual(const SimulationSettings& a, const SimulationSettings& b) {
    for (const SimulationField& f : getSimulationFields()) expectClose(f.get(a), f.get(b), f.key);
    EXPECT_EQ(a.integrator, b.integrator);
}

void expectFunctionsEqual(const NamedFunction& a, const NamedFunction& b,
                          const std::string& field) {
    SCOPED_TRACE(field + " = function " + a.name);
    EXPECT_EQ(a.name, b.name);
    const Function1D& f = a.function;
    const Function1D& g = b.function;
    EXPECT_EQ(f.kind, g.kind);
    expectClose(f.constant, g.constant, "constant");
    ASSERT_EQ(f.points.size(), g.points.size());
    for (std::size_t i = 0; i < f.points.size(); ++i) {
        expectClose(f.points[i].first, g.points[i].first, "points[" + std::to_string(i) + "].x");
        expectClose(f.points[i].second, g.points[i].second, "points[" + std::to_string(i) + "].F");
    }
    ASSERT_EQ(f.coefficients.size(), g.coefficients.size());
    for (std::size_t i = 0; i < f.coefficients.size(); ++i)
        expectClose(f.coefficients[i], g.coefficients[i],
                    "coefficients[" + std::to_string(i) + "]");
    expectClose(f.x_min, g.x_min, "x_min");
    expectClose(f.x_max, g.x_max, "x_max");
}

void expectFunctionsEqual(const std::optional<NamedFunction>& a,
                          const std::optional<NamedFunction>& b, const std::string& field) {
    ASSERT_EQ(a.has_value(), b.has_value()) << field;
    if (a) expectFunctionsEqual(*a, *b, field);
}

void expectUnloadingsEqual(const Unloading& a, const Unloading& b) {
    for (const UnloadingField& k : getUnloadingFields())
        expectFunctionsEqual(a.*k.member, b.*k.member, "unloading." + k.key);
}

template <class T>
void expectFieldsEqual(const std::vector<FunctionField<T>>& fields, const T& a, const T& b) {
    for (const FunctionField<T>& k : fields) {
        const NamedFunction* f = k.get(a);
        const NamedFunction* g = k.get(b);
        ASSERT_EQ(f != nullptr, g != nullptr) << k.key;
        if (f) expectFunctionsEqual(*f, *g, k.key);
    }
}

template <class T>
void expectFieldsEqual(const std::vector<NumberField<T>>& fields, const T& a, const T& b) {
    for (const NumberField<T>& k : fields) expectClose(k.get(a), k.get(b), k.key);
}

template <class V>
void expectPlaneValuesEqual(const Plane& a, const Plane& b, V Plane::*m, const std::string& key) {
    EXPECT_EQ(a.*m, b.*m) << key;
}

void expectPlaneValuesEqual(const Plane& a, const Plane& b,
                            const std::vector<PlaneCorner>& (*getCorners)(), const std::string&) {
    for (const PlaneCorner& c : getCorners()) expectClose(a.*c.member, b.*c.member, c.name);
}

void expectPlaneValuesEqual(const Plane&, const Plane&, std::monostate, const std::string&) {}

void expectPlanesEqual(const Plane& a, const Plane& b) {
    SCOPED_TRACE("plane " + a.name);
    for (const PlaneField& f : getPlaneFields())
        std::visit([&](auto m) { expectPlaneValuesEqual(a, b, m, f.key); }, f.member);
}

void expectContactLawsEqual(const ContactLaw& a, const ContactLaw& b) {
    expectFieldsEqual(getContactLawFunctionFields(), a, b);
    expectUnloadingsEqual(a.unloading, b.unloading);
    expectFieldsEqual(getContactLawNumberFields(), a, b);
}

void expectContactsEqual(const PlaneContact& a, const PlaneContact& b) {
    SCOPED_TRACE("contact " + a.segment + " on " + a.plane);
    EXPECT_EQ(a.plane, b.plane);
    EXPECT_EQ(a.segment, b.segment);
    expectContactLawsEqual(a, b);
}

void expectSegmentContactsEqual(const SegmentContact& a, const SegmentContact& b) {
    SCOPED_TRACE("segment contact " + a.segment + " with " + a.other_segment);
    EXPECT_EQ(a.segment, b.segment);
    EXPECT_EQ(a.other_segment, b.other_segment);
    expectContactLawsEqual(a, b);
}

void expectBeltsEqual(const Belt& a, const Belt& b) {
    SCOPED_TRACE("belt " + a.name);
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_EQ(a.points[i].segment, b.points[i].segment) << "points[" << i << "]";
        expectClose(a.points[i].p_S_m, b.points[i].p_S_m, "points[" + std::to_string(i) + "]");
        SCOPED_TRACE("points[" + std::to_string(i) + "]");
        for (const FlagField<BeltPoint>& k : getBeltPointFlagFields())
            EXPECT_EQ(a.points[i].*k.member, b.points[i].*k.member) << k.key;
        expectFieldsEqual(getBeltPointFunctionFields(), a.points[i], b.points[i]);
    }
    expectFieldsEqual(getBeltFunctionFields(), a, b);
    expectUnloadingsEqual(a.unloading, b.unloading);
    expectFieldsEqual(getBeltNumberFields(), a, b);
}

void expectPulsesEqual(const std::optional<VehiclePulse>& a, const std::optional<VehiclePulse>& b) {
    ASSERT_EQ(a.has_value(), b.has_value()) << "pulse";
    if (!a) return;
    SCOPED_TRACE("pulse");
    for (const DirectionField<VehiclePulse>& k : getPulseDirectionFields())
        expectClose((*a).*k.member, (*b).*k.member, k.key);
    expectFieldsEqual(getPulseFunctionFields(), *a, *b);
}

void expectEnvironmentsEqual(const Environment& a, const Environment& b) {
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (std::size_t i = 0; i < a.planes.size(); ++i) expectPlanesEqual(a.planes[i], b.planes[i]);
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (std::size_t i = 0; i < a.contacts.size(); ++i)
        expectContactsEqual(a.contacts[i], b.contacts[i]);
    ASSERT_EQ(a.segment_contacts.size(), b.segment_contacts.size());
    for (std::size_t i = 0; i < a.segment_contacts.size(); ++i)
        expectSegmentContactsEqual(a.segment_contacts[i], b.segment_contacts[i]);
    ASSERT_EQ(a.belts.size(), b.belts.size());
    for (std::size_t i = 0; i < a.belts.size(); ++i) expectBeltsEqual(a.belts[i], b.belts[i]);
    expectPulsesEqual(a.pulse, b.pulse);
    EXPECT_EQ(a.fixed_segments, b.fixed_segments);
}

template <class T, class V>
void expectOutputMembersEqual(const T& a, const T& b, V T::*m, const std::string& key) {
    expectValuesEqual(a.*m, b.*m, key);
}

template <class T>
void expectOutputMembersEqual(const T& a, const T& b, const std::array<std::string T::*, 2>& pair,
                              const std::string& key) {
    for (std::string T::*m : pair) EXPECT_EQ(a.*m, b.*m) << key;
}

template <class T>
void expectOutputsEqual(const std::vector<T>& a, const std::vector<T>& b,
                        const std::vector<OutputField<T>>& fields, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE(what + "[" + std::to_string(i) + "]");
        for (const OutputField<T>& f : fields)
            std::visit([&](const auto& m) { expectOutputMembersEqual(a[i], b[i], m, f.key); },
                       f.member);
    }
}

template <class V>
void expectMetricMembersEqual(const MetricSpec& a, const MetricSpec& b, V MetricSpec::*m,
                              const std::string& key) {
    expectValuesEqual(a.*m, b.*m, key);
}

void expectMetricMembersEqual(const MetricSpec& a, const MetricSpec& b,
                              const ConditionFields& (*getFields)(), const std::string& key) {
    const ConditionFields& f = getFields();
    EXPECT_EQ(a.*f.quantity, b.*f.quantity) << key << "." << f.quantity_key;
    EXPECT_EQ(a.*f.direction, b.*f.direction) << key;
    expectClose(a.*f.threshold, b.*f.threshold, key + ".threshold");
}

// source_location (where the metric was read, a field of no list) differs by design.
void expectMetricsEqual(const MetricSpec& a, const MetricSpec& b) {
    SCOPED_TRACE("metric " + a.name);
    for (const MetricField& f : getMetricFields())
        std::visit([&](auto m) { expectMetricMembersEqual(a, b, m, f.key); }, f.member);
}

void expectExperimentsEqual(const Experiment& a, const Experiment& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.description, b.description);
    expectBodiesEqual(a.body, b.body);
    expectSelectionsEqual(a.selection, b.selection);
    expectPosturesEqual(a.posture, b.posture);
    expectMusculaturesEqual(a.musculature, b.musculature);
    EXPECT_EQ(a.voluntary_groups, b.voluntary_groups);
    expectLoadingsEqual(a.loading, b.loading);
    expectSimulationsEqual(a.simulation, b.simulation);
    expectEnvironmentsEqual(a.environment, b.environment);
    EXPECT_EQ(a.segment_outputs, b.segment_outputs);
    expectOutputsEqual(a.point_outputs, b.point_outputs, getPointOutputFields(), "points");
    expectOutputsEqual(a.accelerometers, b.accelerometers, getAccelerometerFields(),
                       "accelerometers");
    expectOutputsEqual(a.segment_angles, b.segment_angles, getSegmentAngleFields(),
                       "segment_angles");
    expectOutputsEqual(a.angular_outputs, b.angular_outputs, getAngularOutputFields(), "angular");
    expectOutputsEqual(a.joint_loads, b.joint_loads, getJointLoadOutputFields(), "joint_loads");
    EXPECT_EQ(a.muscle_moment_joints, b.muscle_moment_joints);
    expectOutputsEqual(a.sums, b.sums, getSumFields(), "sums");
    ASSERT_EQ(a.metrics.size(), b.metrics.size());
    for (std::size_t i = 0; i < a.metrics.size(); ++i)
        expectMetricsEqual(a.metrics[i], b.metrics[i]);
}

void expectRoundTrip(const Experiment& original) {
    const std::string text = writeResolvedExperiment(original);
    Experiment reloaded;
    ASSERT_NO_THROW(reloaded = loadExperiment(YamlNode::parse(text, "resolved"))) << text;
    expectExperimentsEqual(original, reloaded);
    EXPECT_EQ(writeResolvedExperiment(original), text) << "writing twice gave different text";
}

const MuscleSpec& findMuscle(const Experiment& e, const std::string& id) {
    for (const MuscleSpec& m : e.musculature.muscles)
        if (m.id == id) return m;
    throw std::runtime_error("no muscle " + id);
}

TEST(ExperimentWriter, BuiltExperimentRoundTrips) {
    const Experiment e = loadExperiment(YamlNode::parse(kExperimentYaml, "writer_test.yaml"));
    // The fixture touches what it is meant to.
    ASSERT_EQ(e.musculature.muscles.size(), 21u);
    ASSERT_EQ(e.musculature.groups.size(), 5u);
    EXPECT_NE(findMuscle(e, "brachialis_l").note.find("origin_distal_half"), std::string::npos);
    EXPECT_TRUE(findMuscle(e, "brachialis_r").rest_length_m.has_value());
    const MuscleSpec& deltoid = findMuscle(e, "deltoid_anterior_r");
    EXPECT_EQ(deltoid.path.size(), 4u);
    EXPECT_EQ(deltoid.path[1].segment, "RUA");
    EXPECT_EQ(deltoid.variant, MuscleVariant::Atb1989);
    EXPECT_TRUE(deltoid.latch_release_s.has_value());
    EXPECT_EQ(findMuscle(e, "brachialis_r").clasp_knife_rate_per_s, 80);
    EXPECT_EQ(findMuscle(e, "triceps_brachii_long_head_r").clasp_knife_rate_per_s, 65);
    EXPECT_EQ(findMuscle(e, "biceps_brachii_long_head_r").clasp_knife_rate_per_s, 50);
    ASSERT_TRUE(e.posture.seating.has_value());
    EXPECT_EQ(e.environment.planes.size(), 3u);
    EXPECT_FALSE(e.environment.planes[1].bounded);
    EXPECT_EQ(e.environment.planes[0].edge_rule, PlaneEdgeRule::CutArea);
    ASSERT_EQ(e.environment.contacts.size(), 4u);
    EXPECT_TRUE(e.environment.contacts[0].damping.has_value());
    EXPECT_FALSE(e.environment.contacts[3].damping.has_value());
    EXPECT_EQ(e.environment.contacts[2].damping->function.kind, Function1D::Kind::Constant);
    EXPECT_EQ(e.environment.contacts[0].damping->function.kind, Function1D::Kind::Polynomial);
    EXPECT_NE(e.environment.contacts[0].damping->function.x_min, 0);
    EXPECT_EQ(e.environment.contacts[2].force.function.x_max,
              std::numeric_limits<double>::infinity());
    ASSERT_EQ(e.environment.segment_contacts.size(), 2u);
    EXPECT_EQ(e.environment.segment_contacts[0].other_segment, "UT");
    EXPECT_TRUE(e.environment.segment_contacts[1].damping.has_value());
    EXPECT_NEAR(e.environment.segment_contacts[1].friction_velocity_m_per_s, 0.0254, 1e-15);
    const Unloading& pad = e.environment.contacts[0].unloading;
    ASSERT_TRUE(pad.r_factor && pad.permanent_set && pad.spike);
    EXPECT_EQ(pad.r_factor->name, "pad_r");
    EXPECT_EQ(pad.permanent_set->name, "");  // an inline number
    EXPECT_EQ(pad.permanent_set->function.constant, 0.25);
    EXPECT_NEAR(pad.spike->function.points[1].first, 0.002, 1e-15);  // mm -> m
    EXPECT_FALSE(e.environment.contacts[3].unloading.r_factor.has_value());
    EXPECT_EQ(e.environment.belts.size(), 2u);
    EXPECT_EQ(e.environment.belts[0].unloading.r_factor->function.constant, 0.1);
    EXPECT_TRUE(e.environment.belts[0].points[1].on_ellipsoid);
    EXPECT_FALSE(e.environment.belts[0].points[2].on_ellipsoid);
    EXPECT_EQ(e.environment.belts[0].points[1].friction->function.constant, 0.3);
    EXPECT_EQ(e.environment.belts[0].points[2].friction->name, "belt_mu");
    EXPECT_FALSE(e.environment.belts[0].points[0].friction);
    EXPECT_EQ(e.environment.belts[0].max_iterations, 12);
    EXPECT_NEAR(e.environment.belts[0].tolerance_m, 5e-4, 1e-15);
    EXPECT_EQ(e.environment.belts[1].max_iterations, 10);  // the defaults
    EXPECT_EQ(e.environment.belts[1].tolerance_m, 1e-6);
    ASSERT_TRUE(e.environment.pulse.has_value());
    EXPECT_EQ(e.environment.fixed_segments.size(), 1u);
    EXPECT_EQ(e.segment_outputs.size(), 2u);
    EXPECT_EQ(e.point_outputs.size(), 2u);
    ASSERT_EQ(e.accelerometers.size(), 2u);
    EXPECT_TRUE(e.accelerometers[0].subtract_gravity);
    EXPECT_FALSE(e.accelerometers[1].subtract_gravity);
    EXPECT_EQ(e.accelerometers[0].axes, "vehicle");
    EXPECT_EQ(e.accelerometers[1].axes, "RUA");  // its own segment unless given
    EXPECT_EQ(e.point_outputs[1].relative_to, "UT");
    EXPECT_EQ(e.point_outputs[0].relative_to, "vehicle");
    ASSERT_EQ(e.angular_outputs.size(), 3u);
    EXPECT_EQ(e.angular_outputs[1].relative_to, "vehicle");
    ASSERT_EQ(e.joint_loads.size(), 2u);
    EXPECT_EQ(e.joint_loads[1].axes, "vehicle");
    EXPECT_EQ(e.muscle_moment_joints, std::vector<std::string>{"RE"});
    EXPECT_TRUE(e.metrics[3].relative_to_initial);
    expectRoundTrip(e);
}

// A two-segment inline body in ATB English units whose ball joint has E.7 joint functions: a
// polynomial flexure function of two phi rows and a tabulated torsion function, and a B.5 lock.
const std::string kJointFunctionYaml = R"(
name: joint_function_round_trip
body:
  inline:
    name: two_segments
    units: {length: in, force: lbf, time: s, angle: deg}
    segments:
      - {name: UA, number: 1, weight: 4, principal_inertia: [0.1, 0.1, 0.02],
         contact_ellipsoid: {semi_axes: [2, 2, 6], center: [0, 0, 0]}}
      - {name: LA, number: 2, weight: 3, principal_inertia: [0.08, 0.08, 0.01],
         contact_ellipsoid: {semi_axes: [1.5, 1.5, 5], center: [0, 0, 0]}}
    joints:
      - name: E
        number: 1
        proximal: UA
        distal: LA
        type: ball
        location_in_proximal: [0, 0, 6]
        location_in_distal: [0, 0, -5]
        axes_ypr_in_proximal: [0, 0, 0]
        axes_ypr_in_distal: [0, -30, 0]
        flexure_function:
          kind: polynomial
          rows: [[30, 90.307, 271.48, 218.8, 45.722], [34, 60.391, 131.69, 19.235, -44.791]]
        torsion_function: {kind: table, rows: [[0, 10, 40]]}
        damping: {viscous: 0.3, coulomb: 0, coulomb_full_velocity: 30}
        lock: {torque_limit: 400, unlock_torque: 20, unlock_speed: 6}
  segments: [UA, LA]
  base: UA
simulation: {duration: 10 ms, output_interval: 1 ms}
)";

// Verify the E.7 joint functions load with theta0 in the file's angle unit and only the torque
// unit applied to the coefficients (per rad^k as ATB), and are written back in SI exactly.
TEST(ExperimentWriter, JointFunctionsRoundTripInSI) {
    const Experiment e = loadExperiment(YamlNode::parse(kJointFunctionYaml, "writer_test.yaml"));
    ASSERT_EQ(e.body.joints.size(), 1u);
    const Joint& joint = e.body.joints[0];
    ASSERT_TRUE(joint.flexure_function.has_value());
    ASSERT_TRUE(joint.torsion_function.has_value());
    const double lbin = 0.45359237 * 9.80665 * 0.0254;  // lbf in in N m
    const JointTorqueFunction& flexure = *joint.flexure_function;
    EXPECT_EQ(flexure.kind, JointTorqueFunction::Kind::Polynomial);
    EXPECT_EQ(flexure.phi_rows, 2);
    ASSERT_EQ(flexure.rows.size(), 2u);
    expectClose(34 * 3.14159265358979323846 / 180, flexure.rows[1][0], "theta0");
    expectClose(-44.791 * lbin, flexure.rows[1][4], "c4");
    EXPECT_EQ(joint.torsion_function->kind, JointTorqueFunction::Kind::Table);
    expectClose(40 * lbin, joint.torsion_function->rows[0][2], "table value");
    EXPECT_EQ(joint.flexure.k1_Nm_per_rad, 0);  // the function replaces the spring
    const std::string text = writeResolvedExperiment(e);
    EXPECT_NE(text.find("flexure_function"), std::string::npos) << text;
    EXPECT_EQ(text.find("flexure:"), std::string::npos) << text;
    expectRoundTrip(e);
}

// Verify the lock loads in the file's torque (lbf in) and angular velocity (deg/s) units, is
// written back in SI and loads back the same; a joint without `lock` has none.
TEST(ExperimentWriter, JointLockRoundTripsInSI) {
    const Experiment e = loadExperiment(YamlNode::parse(kJointFunctionYaml, "writer_test.yaml"));
    ASSERT_TRUE(e.body.joints[0].lock.has_value());
    const JointLock& lock = *e.body.joints[0].lock;
    const double lbin = 0.45359237 * 9.80665 * 0.0254;  // lbf in in N m
    expectClose(400 * lbin, lock.lock_torque_Nm, "torque_limit");
    expectClose(20 * lbin, lock.unlock_torque_Nm, "unlock_torque");
    expectClose(6 * 3.14159265358979323846 / 180, lock.unlock_speed_rad_per_s, "unlock_speed");
    const std::string text = writeResolvedExperiment(e);
    EXPECT_NE(text.find("lock: {torque_limit:"), std::string::npos) << text;
    expectRoundTrip(e);
    const Experiment shipped = loadExperiment(YamlNode::parse(kExperimentYaml, "writer_test.yaml"));
    for (const Joint& j : shipped.body.joints) EXPECT_FALSE(j.lock.has_value()) << j.name;
}

// Each function once, by its name, with SI units (or none) matching how it is used.
TEST(ExperimentWriter, FunctionsAreWrittenOnceInSI) {
    const Experiment e = loadExperiment(YamlNode::parse(kExperimentYaml, "writer_test.yaml"));
    const YamlNode resolved = YamlNode::parse(writeResolvedExperiment(e), "resolved");
    const YamlNode functions = resolved.at("environment").at("functions");
    const std::vector<std::string> expected{
        "pad_fd",         "pad_r",           "pad_spike",        "pad_damping",   "rate_ramp",
        "friction_table", "open_polynomial", "damping_constant", "friction_half", "rate_push",
        "webbing",        "webbing_set",     "belt_mu",          "sled"};
    EXPECT_EQ(functions.keys(), expected);
    // Inline factors stay numbers on their uses; F.9 functions of strain have no x unit.
    const YamlNode contact = resolved.at("environment").at("contacts").elements()[0];
    EXPECT_EQ(contact.at("unloading").at("permanent_set").asDouble(), 0.25);
    EXPECT_EQ(contact.at("unloading").at("spike").asString(), "pad_spike");
    EXPECT_FALSE(functions.at("webbing_set").has("x_unit"));
    EXPECT_EQ(functions.at("pad_spike").at("x_unit").asString(), "m");
    const std::set<std::string> si{"m", "m/s", "s", "N", "m/s^2"};
    for (const auto& [name, f] : functions.entries()) {
        SCOPED_TRACE("function " + name);
        for (const char* key : {"x_unit", "y_unit"}) {
            if (auto unit = f.find(key)) {
                EXPECT_EQ(si.count(unit->asString()), 1u) << unit->asString();
            }
        }
    }
    EXPECT_EQ(functions.at("pad_fd").at("x_unit").asString(), "m");
    EXPECT_EQ(functions.at("pad_fd").at("y_unit").asString(), "N");
    EXPECT_EQ(functions.at("rate_ramp").at("x_unit").asString(), "m/s");
    EXPECT_FALSE(functions.at("rate_ramp").has("y_unit"));
    EXPECT_FALSE(functions.at("webbing").has("x_unit"));
    EXPECT_EQ(functions.at("sled").at("x_unit").asString(), "s");
    EXPECT_EQ(functions.at("sled").at("y_unit").asString(), "m/s^2");
    EXPECT_FALSE(functions.at("damping_constant").has("x_unit"));
    EXPECT_FALSE(functions.at("friction_half").has("y_unit"));
    EXPECT_TRUE(functions.at("pad_damping").has("range"));
    EXPECT_FALSE(functions.at("open_polynomial").has("range"));
}

TEST(ExperimentWriter, HeaderSaysGeneratedResolvedAndSI) {
    const Experiment e = loadExperiment(YamlNode::parse(kExperimentYaml, "writer_test.yaml"));
    const std::string text = writeResolvedExperiment(e);
    EXPECT_EQ(text.rfind("# Generated", 0), 0u) << text.substr(0, 200);
    EXPECT_NE(text.find("resolved"), std::string::npos);
    EXPECT_NE(text.find("SI"), std::string::npos);
}

// A study (sweep, sensitivity) names its base experiment and is no experiment itself.
bool isStudyFile(const std::string& path) { return YamlNode::loadFile(path).has("base"); }

// The main case as loadExperiment reads it (control: and comparisons: belong to the plan, not to
// one case) and the control case, which a resolved file of its own re-runs.
TEST(ExperimentWriter, ShippedExperimentsRoundTrip) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(ATB_SOURCE_DIR) / "experiments";
    std::vector<fs::path> files;
    if (fs::is_directory(folder))
        for (const fs::directory_entry& f : fs::directory_iterator(folder))
            if (f.path().extension() == ".yaml" && !isStudyFile(f.path().string()))
                files.push_back(f.path());
    if (files.empty()) GTEST_SKIP() << "no experiments in " << folder;
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        expectRoundTrip(loadExperimentFile(file.string()));
        const ExperimentPlan plan = loadExperimentPlan(file.string());
        if (plan.control) {
            SCOPED_TRACE("control " + plan.control->name);
            expectRoundTrip(*plan.control);
        }
    }
}

// The whole-body experiment keeps its seat, belt, pulse and fixed feet through the round trip.
TEST(ExperimentWriter, ShippedLateralExperimentKeepsItsEnvironment) {
    const std::string file = std::string(ATB_SOURCE_DIR) + "/experiments/lateral_2gy.yaml";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
    const Experiment e = loadExperimentFile(file);
    ASSERT_TRUE(e.posture.seating.has_value());
    EXPECT_EQ(e.environment.planes.size(), 3u);
    EXPECT_EQ(e.environment.contacts.size(), 9u);
    EXPECT_EQ(e.environment.belts.size(), 1u);
    EXPECT_TRUE(e.environment.pulse.has_value());
    EXPECT_EQ(e.environment.fixed_segments, std::vector<std::string>{"LF"});
    EXPECT_EQ(e.selection.base, "RF");
    EXPECT_EQ(e.posture.positioned_segment, "LT");
    const Experiment reloaded =
        loadExperiment(YamlNode::parse(writeResolvedExperiment(e), "resolved"));
    expectExperimentsEqual(e, reloaded);
    EXPECT_EQ(reloaded.environment.contacts.size(), 9u);
    EXPECT_TRUE(reloaded.posture.seating.has_value());
}

}  // namespace
}  // namespace atb::io
