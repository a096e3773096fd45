#pragma once
// One experiment as plain data: which body and muscles, the posture, the loading, how to
// integrate, what to output and which metrics to report. All values SI.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compare/reference_spec.h"
#include "model/body.h"
#include "model/environment.h"
#include "model/musculature.h"
#include "model/run_limits.h"
#include "model/vector3.h"

namespace atb {

enum class BaseJoint { Weld, Free };

// Which part of the body is simulated and how it is held.
struct BodySelection {
    std::vector<std::string> segments;  // simulated segments; the rest are frozen in Ground
    std::string base;                   // root segment of the simulated tree
    BaseJoint base_joint = BaseJoint::Weld;
    std::vector<std::string> locked_joints;  // joints held at their initial angle (isometric)
};

// ATB yaw, pitch, roll of a segment frame relative to Ground (G.3-style absolute angles), and
// the segment's initial angular velocity relative to the vehicle, in its own axes (G.3's omega).
struct SegmentOrientation {
    Vector3 ypr_rad{};
    Vector3 w_S_rad_per_s{};
};

// Seating: the whole posed body is moved (in the x-z plane of Ground) until its deepest
// penetration into each named plane equals -clearance, i.e. it just rests on them.
struct Seating {
    std::vector<std::string> planes;
    double clearance_m = 0;
};

// Segments not listed keep the standing reference orientation (parallel to Ground).
struct Posture {
    // The centre of mass of the positioned segment (the base unless positioned_segment names
    // another, e.g. the pelvis of a body rooted at a welded foot) in Ground.
    Vector3 p_G_base_m{};
    std::string positioned_segment;
    std::map<std::string, SegmentOrientation> segments;
    std::optional<Seating> seating;
    // The initial velocity of the base's centre of mass relative to the vehicle, in vehicle
    // axes (G.2); a free base only. With the segments' angular velocities it sets every
    // joint's rate; by default the body starts at rest relative to the vehicle.
    Vector3 v_G_base_m_per_s{};
};

// A point mass rigidly held by a segment, e.g. a weight in the hand.
struct AddedMass {
    std::string name;
    std::string segment;
    Vector3 p_S_m{};
    double mass_kg = 0;
};

struct Loading {
    Vector3 gravity_G_m_per_s2{0, 0, 9.80665};  // Ground z points down, as in ATB
    std::vector<AddedMass> added_masses;
};

// ImplicitDamping: sim/implicit_damping_integrator.h (ROS34PW2, implicit in the stiff dampers);
// ImplicitDampingArk4 the same integrator with its fourth-order additive scheme (ARK4(3)6L[2]SA).
enum class IntegratorKind {
    RungeKuttaMerson,
    RungeKutta2,
    RungeKutta3,
    RungeKuttaFeldberg,
    CPodes,
    ExplicitEuler,
    ImplicitDamping,
    ImplicitDampingArk4
};

// The project's own integrator (sim/implicit_damping_integrator.h), with either scheme.
inline bool isImplicitDamping(IntegratorKind kind) {
    return kind == IntegratorKind::ImplicitDamping || kind == IntegratorKind::ImplicitDampingArk4;
}

struct SimulationSettings {
    double duration_s = 0.5;
    double output_interval_s = 0.001;
    IntegratorKind integrator = IntegratorKind::RungeKuttaMerson;
    double accuracy = 1e-6;
    double max_step_s = 0;    // 0: no limit
    double fixed_step_s = 0;  // > 0: every step this long, accepted whatever its error estimate
    double step_floor_s = 0;  // > 0: no step shorter; one that long is accepted whatever its error
    RunLimits limits;
};

// The angle between one axis of two segments, e.g. the included elbow angle.
struct SegmentAngleOutput {
    std::string name;  // column name
    std::string segment_a;
    std::string segment_b;
    int axis = 2;           // 0 x, 1 y, 2 z
    bool included = false;  // report 180 deg minus the angle between the axes
};

// The name of the vehicle where an output takes a reference segment.
inline const char* const kVehicleReference = "vehicle";

// A point fixed in a segment whose position (from the reference's origin), velocity and
// acceleration (as seen in the reference) are recorded in the axes of `relative_to`.
struct PointOutput {
    std::string name;
    std::string segment;
    Vector3 p_S_m{};
    std::string relative_to = kVehicleReference;
};

// An accelerometer fixed in a segment (ATB H.1): what it reads is the point's inertial
// acceleration (its acceleration relative to the vehicle plus the vehicle's), minus gravity
// unless subtract_gravity is false, in the axes of `axes` (the segment, another segment or the
// vehicle).
struct AccelerometerOutput {
    std::string name;
    std::string segment;
    Vector3 p_S_m{};
    bool subtract_gravity = true;  // false: the total acceleration (ATB H.1 with MSG > 0)
    std::string axes;              // the segment's name unless given
};

// A segment's angular velocity and acceleration relative to a reference segment or the vehicle,
// in the reference's axes (ATB H.5, H.4).
struct AngularOutput {
    std::string segment;
    std::string relative_to = kVehicleReference;
};

inline bool operator==(const AngularOutput& a, const AngularOutput& b) {
    return a.segment == b.segment && a.relative_to == b.relative_to;
}

// The force and moment a joint applies to its distal segment at the joint centre, in the axes of
// a segment or the vehicle (ATB H.9).
struct JointLoadOutput {
    std::string joint;
    std::string axes = kVehicleReference;
};

inline bool operator==(const JointLoadOutput& a, const JointLoadOutput& b) {
    return a.joint == b.joint && a.axes == b.axes;
}

// The sum of several time-series columns, e.g. the force of a chosen set of muscles.
struct SumOutput {
    std::string name;  // column name
    std::vector<std::string> columns;
};

enum class MetricKind { AtTime, Max, Min, AtCondition };
enum class CrossingDirection { RisesAbove, FallsBelow };

// A named number taken from the time series: a quantity at a time, its peak, or its value at the
// first time another quantity crosses a threshold.
struct MetricSpec {
    std::string name;
    std::string quantity;  // a time-series column, or "time"
    MetricKind kind = MetricKind::AtTime;
    double time_s = 0;
    std::string condition_quantity;
    CrossingDirection direction = CrossingDirection::RisesAbove;
    double threshold = 0;
    bool relative_to_initial = false;  // subtract the quantity's value at t = 0 first
    double scale = 1;                  // then multiply, e.g. -1000 for mm towards -y
    std::optional<double> reference;   // the report's value, for the summary
    std::string reference_note;
    std::string source_location;  // "file:line:col" of its definition, for later errors
};

struct Experiment {
    std::string name;
    std::string description;
    std::string source_file;
    Body body;
    BodySelection selection;
    Posture posture;
    Musculature musculature;
    std::vector<std::string> voluntary_groups;  // agonist groups for reciprocal inhibition
    Loading loading;
    SimulationSettings simulation;
    Environment environment;
    std::vector<std::string> segment_outputs;  // segments whose kinematics are recorded
    std::vector<PointOutput> point_outputs;
    std::vector<AccelerometerOutput> accelerometers;
    std::vector<SegmentAngleOutput> segment_angles;
    std::vector<AngularOutput> angular_outputs;
    std::vector<JointLoadOutput> joint_loads;
    std::vector<std::string> muscle_moment_joints;  // outputs.muscle_moments (sim/muscle_moments.h)
    std::vector<SumOutput> sums;
    std::vector<MetricSpec> metrics;
};

// A number computed from the main case and its control.
struct ComparisonSpec {
    enum class Kind { Difference, Lag };
    std::string name;
    Kind kind = Kind::Difference;
    std::string metric;        // Difference: the control's value minus the case's
    std::string quantity;      // Lag: a time-series column of both runs
    double until_s = 0;        // Lag: compare up to this time
    double max_shift_s = 0.1;  // Lag: shifts tried, -max_shift..max_shift
    std::optional<double> reference;
    std::string reference_note;
};

// What one experiment file asks to run: the case itself and, if the file declares one, its
// control (the same file with some values replaced), with the comparisons between them.
struct ExperimentPlan {
    Experiment main;
    std::optional<Experiment> control;
    std::vector<ComparisonSpec> comparisons;
    std::vector<compare::ReferenceSpec> references;  // `references:`, rated at the end of the run
};

}  // namespace atb
