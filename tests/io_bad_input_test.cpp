// lib/io: every kind of bad experiment input is rejected with an atb::InputError whose message
// names the file, the line, the field path as the loader spells it, the offending value and a
// reason. Each case edits one line of a small valid experiment written to a temporary folder.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include "support/temp_folder.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/experiment_loader.h"
#include "model/input_error.h"

namespace atb::io {
namespace {

namespace fs = std::filesystem;

const std::string kSource = ATB_SOURCE_DIR;

// A valid experiment touching every section the cases below break. Line numbers are computed
// from this text (see findLine), never written by hand.
const std::string kBaseExperiment = R"(name: bad_input
body:
  file: )" + kSource + R"(/bodies/gebod_50th_male.yaml
  segments: [RUA, RLA]
  base: RUA
  base_joint: weld
  locked_joints: [RE]
posture:
  segments:
    RLA: {pitch: 90 deg}
musculature:
  - file: )" + kSource + R"(/muscles/elbow.yaml
    side: right
    include: [brachialis_r, biceps_brachii_long_head_r]
    corrections: {brachialis_r: insertion_from_report_elbow}
muscle_parameters:
  all: {fmu: 100, rectim: 0.1 s}
loading:
  gravity: [0, 0, 1 g]
  added_masses:
    - {name: dumbbell, segment: RLA, point: [0, 0, 0.1 m], mass: 2 kg}
environment:
  functions:
    pad: {table: [[0, 0], [1, 100]], x_unit: in, y_unit: lbf}
    slip: {constant: 0.3}
    webbing: {table: [[0, 0], [1, 20000]], y_unit: N}
    webbing_set: {table: [[0, 0.5], [1, 0.5]]}
  segment_contacts:
    - {segment: RUA, other_segment: UT, force: pad, friction: slip}
  belts:
    - name: strap
      force: webbing
      unloading: {r_factor: 0.1, permanent_set: webbing_set}
      points:
        - {segment: vehicle, point: [0.3 m, 0, 0]}
        - {segment: RUA, point: [0, 0.05 m, 0], on_ellipsoid: true}
simulation:
  duration: 0.5 s
  output_interval: 1 ms
  accuracy: 1.0e-6
metrics:
  - name: torque
    quantity: joint.RE.muscle_torque
    at: 0.5 s
)";

// A two-segment body, in the body files' own unit system, for errors inside a body file.
const std::string kSmallBody = R"(name: two_links
units: {length: in, force: lbf, time: s, angle: deg}
segments:
  - {name: A, number: 1, weight: 10, principal_inertia: [0.1, 0.1, 0.1],
     contact_ellipsoid: {semi_axes: [2, 2, 6], center: [0, 0, 0]}}
  - name: B
    number: 2
    weight: 3.4
    principal_inertia: [0.05, 0.05, 0.01]
    contact_ellipsoid: {semi_axes: [2, 2, 6], center: [0, 0, 0]}
joints:
  - name: J
    number: 1
    proximal: A
    distal: B
    type: pin
    location_in_proximal: [0, 0, 6]
    location_in_distal: [0, 0, -6]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, 0, 0]
    flexure: {k1: 0, k2: 0, k3: 0, energy_dissipation: 0, stop: 180}
    damping: {viscous: 0, coulomb: 0, coulomb_full_velocity: 1}
)";

// One muscle between the two links of kSmallBody, for errors inside a muscle file.
const std::string kSmallMuscles = R"(region: test
units: {length: in, force: lbf, time: s}
side: right
muscles:
  - muscle: flexor
    fscale: 10
    origin: {segment: A, point: [0, 0, 0]}
    insertion: {segment: B, point: [0, 0, 0]}
)";

// The experiment that uses kSmallBody (body.yaml) and kSmallMuscles (muscles.yaml).
const std::string kSmallExperiment = R"(name: small
body:
  file: body.yaml
  base: A
musculature:
  - file: muscles.yaml
simulation:
  duration: 0.1 s
)";

// The 1-based number of the first line of `text` containing `needle`, as ":N:" (the form of a
// location "file:line:col"); a test failure if there is none.
std::string findLine(const std::string& text, const std::string& needle) {
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
        if (line.find(needle) != std::string::npos) return ":" + std::to_string(number) + ":";
    ADD_FAILURE() << "fixture has no line containing '" << needle << "'";
    return "<no line>";
}

// `text` with its only occurrence of `from` replaced by `to`; a test failure if `from` is absent.
std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
        ADD_FAILURE() << "fixture must contain '" << from << "' exactly once";
        return text;
    }
    return text.replace(at, from.size(), to);
}

::testing::AssertionResult contains(const std::string& message, const std::string& part) {
    if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "'" << part << "' is not in the message:\n  " << message;
}

using atb::testing::TempFolder;

// The message of the InputError that loading `path` throws; a test failure if it loads or throws
// anything else.
std::string getLoadError(const std::string& path, const std::vector<std::string>& overrides = {}) {
    try {
        loadExperimentFile(path, overrides);
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected atb::InputError, got another exception: " << e.what();
        return "";
    }
    ADD_FAILURE() << path << " loaded without an error";
    return "";
}

// One edit of kBaseExperiment and what its error message must name.
struct BadEdit {
    const char* name;    // test name suffix
    const char* from;    // text of kBaseExperiment to replace
    const char* to;      // its replacement
    const char* line;    // text on the line the error must point at (in the edited file)
    const char* field;   // field path exactly as the loader spells it
    const char* value;   // the offending value as the message quotes it
    const char* reason;  // a phrase of the reason, e.g. the did-you-mean
};

void PrintTo(const BadEdit& edit, std::ostream* out) { *out << edit.name; }

const BadEdit kBadEdits[] = {
    {"UnloadingFactorAboveOne", "r_factor: 0.1", "r_factor: 1.5", "r_factor: 1.5",
     "environment.belts[0].unloading.r_factor", "'1.5'", "out of range"},
    {"UnloadingFactorFunctionAboveOne", "[[0, 0.5], [1, 0.5]]", "[[0, 0.5], [1, 1.5]]",
     "unloading: {", "environment.belts[0].unloading.permanent_set", "'webbing_set'",
     "a factor's values must lie within [0, 1]"},
    {"PermanentSetWithoutRFactor", "{r_factor: 0.1, permanent_set", "{permanent_set",
     "unloading: {", "environment.belts[0].unloading.permanent_set", "'webbing_set'",
     "permanent_set (G) needs r_factor (R): without R unloading is elastic"},
    {"UnknownUnloadingKey", "permanent_set: webbing_set", "permanent_sett: webbing_set",
     "unloading: {", "environment.belts[0].unloading.permanent_sett", "'permanent_sett'",
     "(did you mean 'permanent_set'?)"},
    {"UnknownSpikeFunction", "permanent_set: webbing_set}", "spike: webing}", "unloading: {",
     "environment.belts[0].unloading.spike", "'webing'", "unknown function"},
    {"OnEllipsoidOnTheVehicle", "{segment: vehicle, point: [0.3 m, 0, 0]}",
     "{segment: vehicle, point: [0.3 m, 0, 0], on_ellipsoid: true}", "segment: vehicle",
     "environment.belts[0].points[0].segment", "'vehicle'",
     "on_ellipsoid needs a body segment (the vehicle has no ellipsoid)"},
    {"OnEllipsoidAtItsCentre", "point: [0, 0.05 m, 0]", "point: [0, 0, 0]", "point: [0, 0, 0]",
     "environment.belts[0].points[1].point", "'[0, 0, 0]'",
     "on_ellipsoid: the point is taken from the ellipsoid's centre and must not be zero"},
    {"BeltFrictionNegative", "point: [0, 0.05 m, 0], on_ellipsoid: true}",
     "point: [0, 0.05 m, 0], on_ellipsoid: true, friction: -0.2}", "friction: -0.2",
     "environment.belts[0].points[1].friction", "'-0.2'", "must not be negative"},
    {"LateralFrictionWithoutFrictionAlong", "point: [0, 0.05 m, 0], on_ellipsoid: true}",
     "point: [0, 0.05 m, 0], on_ellipsoid: true, lateral_friction: 0.5}", "lateral_friction: 0.5",
     "environment.belts[0].points[1].lateral_friction", "'0.5'",
     "needs on_ellipsoid: true and a friction along the belt"},
    {"LeavesPathOffTheEllipsoid", "{segment: vehicle, point: [0.3 m, 0, 0]}",
     "{segment: vehicle, point: [0.3 m, 0, 0], leaves_path: true}", "segment: vehicle",
     "environment.belts[0].points[0].leaves_path", "'true'", "needs on_ellipsoid: true (the belt"},
    {"LeavesPathAtAnEnd", "point: [0, 0.05 m, 0], on_ellipsoid: true}",
     "point: [0, 0.05 m, 0], on_ellipsoid: true, leaves_path: true}", "leaves_path: true",
     "environment.belts[0].points[1].leaves_path", "'true'", "cannot leave its path"},
    {"QuadraticTableOfEvenLength", "webbing: {table: [[0, 0], [1, 20000]]",
     "webbing: {quadratic_table: [[0, 0], [1, 20000]]", "webbing: {quadratic_table",
     "environment.functions.webbing.quadratic_table", "'[[0, 0], [1, 20000]]'",
     "an odd number of points"},
    {"BeltFrictionOnAnAnchor", "{segment: vehicle, point: [0.3 m, 0, 0]}",
     "{segment: vehicle, point: [0.3 m, 0, 0], friction: 0.3}", "segment: vehicle",
     "environment.belts[0].points[0].friction", "'0.3'", "cannot slip"},
    {"BeltMaxIterationsZero", "      unloading: {r_factor: 0.1",
     "      max_iterations: 0\n      unloading: {r_factor: 0.1", "max_iterations: 0",
     "environment.belts[0].max_iterations", "'0'", "must be >= 1"},
    {"BeltToleranceNotPositive", "      unloading: {r_factor: 0.1",
     "      tolerance: 0 mm\n      unloading: {r_factor: 0.1", "tolerance: 0 mm",
     "environment.belts[0].tolerance", "'0 mm'", "must be > 0"},
    {"UnknownKeySuggestsKnownOne", "  duration: 0.5 s", "  duraton: 0.5 s", "duraton:",
     "simulation.duraton", "'duraton'", "unknown key 'duraton' (did you mean 'duration'?)"},
    {"ListWhereNumberExpected", "accuracy: 1.0e-6", "accuracy: [1, 2]",
     "accuracy:", "simulation.accuracy", "'[1, 2]'", "expected a number"},
    {"TextWhereNumberExpected", "accuracy: 1.0e-6", "accuracy: high",
     "accuracy:", "simulation.accuracy", "'high'", "expected a number"},
    {"FmuAbove100Percent", "fmu: 100", "fmu: 150", "fmu: 150", "muscle_parameters.all.fmu", "'150'",
     "out of range: must be within [0, 100]"},
    {"FixedStepWithImplicitDamping", "accuracy: 1.0e-6",
     "accuracy: 1.0e-6\n  integrator: implicit_damping\n  fixed_step: 0.0625 ms",
     "fixed_step:", "simulation.fixed_step", "'0.0625 ms'", "needs one of Simbody's integrators"},
    {"AccuracyAboveLimit", "accuracy: 1.0e-6", "accuracy: 5", "accuracy:", "simulation.accuracy",
     "'5'", "out of range"},
    {"NegativeAddedMass", "mass: 2 kg", "mass: -2 kg", "mass: -2 kg",
     "loading.added_masses[0].mass", "'-2 kg'", "must be > 0"},
    {"UnknownBodySegment", "segments: [RUA, RLA]", "segments: [RUA, RLAX]", "[RUA, RLAX]",
     "body.segments[1]", "'RLAX'", "unknown segment (did you mean 'RLA'?)"},
    {"UnknownPostureSegment", "RLA: {pitch: 90 deg}", "RLAX: {pitch: 90 deg}",
     "RLAX:", "posture.segments.RLAX", "'RLAX'", "unknown segment 'RLAX' (did you mean 'RLA'?)"},
    {"UnknownAddedMassSegment", "segment: RLA,", "segment: RLAX,", "segment: RLAX",
     "loading.added_masses[0].segment", "'RLAX'", "unknown segment (did you mean 'RLA'?)"},
    {"AngleWithoutUnit", "pitch: 90 deg", "pitch: 90", "pitch: 90", "posture.segments.RLA.pitch",
     "'90'", "expected an angle with its unit, e.g. '90 deg' or '1.57 rad'"},
    {"AngularVelocityWithoutUnit", "RLA: {pitch: 90 deg}",
     "RLA: {pitch: 90 deg, angular_velocity: [0, 10, 0]}", "angular_velocity",
     "posture.segments.RLA.angular_velocity[1]", "'10'",
     "expected an angular velocity with its unit, e.g. '100 deg/s'"},
    {"BaseVelocityOfAWeldedBase", "posture:\n", "posture:\n  base_velocity: [1 m/s, 0, 0]\n",
     "base_velocity", "posture.base_velocity", "'[1 m/s",
     "base_velocity needs body.base_joint: free"},
    {"UnknownUnit", "duration: 0.5 s", "duration: 5 furlongs", "furlongs", "simulation.duration",
     "'5 furlongs'", "unknown time unit 'furlongs'"},
    {"AccelerometerOnFrozenSegment", "simulation:\n",
     "outputs:\n  accelerometers: [{name: chest, segment: UT, point: [0, 0, 0]}]\nsimulation:\n",
     "accelerometers: [{name: chest", "outputs.accelerometers[0].segment", "'UT'",
     "segment is not simulated"},
    {"UnknownAccelerometerAxes", "simulation:\n",
     "outputs:\n  accelerometers: [{name: wrist, segment: RLA, point: [0, 0, 0], axes: "
     "RLAX}]\nsimulation:\n",
     "accelerometers: [{name: wrist", "outputs.accelerometers[0].axes", "'RLAX'",
     "unknown segment (did you mean 'RLA'?)"},
    {"UnknownPointReference", "simulation:\n",
     "outputs:\n  points: [{name: wrist, segment: RLA, point: [0, 0, 0], relative_to: "
     "UTX}]\nsimulation:\n",
     "points: [{name: wrist", "outputs.points[0].relative_to", "'UTX'",
     "unknown segment (did you mean 'UT'?)"},
    {"AngularOfFrozenSegment", "simulation:\n",
     "outputs:\n  angular: [{segment: UT}]\nsimulation:\n", "angular: [{segment: UT",
     "outputs.angular[0].segment", "'UT'", "segment is not simulated"},
    {"UnknownAngularReference", "simulation:\n",
     "outputs:\n  angular: [{segment: RLA, relative_to: UTX}]\nsimulation:\n",
     "angular: [{segment: RLA", "outputs.angular[0].relative_to", "'UTX'",
     "unknown segment (did you mean 'UT'?)"},
    {"AngularListedTwice", "simulation:\n",
     "outputs:\n  angular:\n    - {segment: RLA}\n    - {segment: RLA, relative_to: "
     "vehicle}\nsimulation:\n",
     "- {segment: RLA, relative_to: vehicle}", "outputs.angular[1]", "'{segment: RLA, relative_to",
     "segment RLA relative to vehicle is listed twice"},
    {"UnknownJointLoadJoint", "simulation:\n",
     "outputs:\n  joint_loads: [{joint: REX}]\nsimulation:\n", "joint_loads: [{joint: REX",
     "outputs.joint_loads[0].joint", "'REX'", "unknown joint (did you mean 'RE'?)"},
    {"JointLoadOfFrozenJoint", "simulation:\n",
     "outputs:\n  joint_loads: [{joint: RS, axes: UT}]\nsimulation:\n", "joint_loads: [{joint: RS",
     "outputs.joint_loads[0].joint", "'RS'", "an output joint must connect two simulated segments"},
    {"UnknownMuscleMomentJoint", "simulation:\n",
     "outputs:\n  muscle_moments: [REX]\nsimulation:\n", "muscle_moments: [REX",
     "outputs.muscle_moments[0]", "'REX'", "unknown joint (did you mean 'RE'?)"},
    {"MuscleMomentOfFrozenJoint", "simulation:\n",
     "outputs:\n  muscle_moments: [RS]\nsimulation:\n", "muscle_moments: [RS",
     "outputs.muscle_moments[0]", "'RS'",
     "a muscle_moments joint must connect two simulated segments"},
    {"MuscleMomentJointTwice", "simulation:\n",
     "outputs:\n  muscle_moments: [RE, RE]\nsimulation:\n", "muscle_moments: [RE, RE",
     "outputs.muscle_moments[1]", "'RE'", "joint listed twice"},
    {"MetricWithAtAndPeak", "    at: 0.5 s\n", "    at: 0.5 s\n    peak: max\n", "- name: torque",
     "metrics[0]", "name: torque", "exactly one of 'at', 'peak' or 'when'"},
    {"UnknownMetricPeak", "    at: 0.5 s\n", "    peak: maxx\n", "peak: maxx", "metrics[0].peak",
     "'maxx'", "unknown peak (did you mean 'max'?); known: max, min"},
    {"DuplicateMuscleId", "    corrections: {brachialis_r: insertion_from_report_elbow}\n",
     "  - {file: elbow.yaml, side: right, include: [brachialis_r]}\n", "include: [brachialis_r]}",
     "musculature[1]", "'{file: elbow.yaml", "duplicate muscle id 'brachialis_r'"},
    // The id is the second element of the list: the message should point at that element.
    {"UnknownIncludedMuscleId", "include: [brachialis_r, biceps_brachii_long_head_r]",
     "include:\n      - brachialis_r\n      - biceps_brachii_lng_head_r",
     "- biceps_brachii_lng_head_r", "musculature[0].include[1]", "'biceps_brachii_lng_head_r'",
     "(did you mean 'biceps_brachii_long_head_r'?)"},
    // The correction is chosen on its own line: the message should point at that entry.
    {"UnknownCorrectionName", "{brachialis_r: insertion_from_report_elbow}",
     "{brachialis_r: insertion_from_report_elbw}", "insertion_from_report_elbw",
     "musculature[0].corrections.brachialis_r", "'insertion_from_report_elbw'",
     "(did you mean 'insertion_from_report_elbow'?)"},
    {"SegmentContactWithItself", "other_segment: UT", "other_segment: RUA", "other_segment: RUA",
     "environment.segment_contacts[0].other_segment", "'RUA'", "a segment cannot contact itself"},
    {"UnknownSegmentContactSegment", "other_segment: UT", "other_segment: UTX", "UTX",
     "environment.segment_contacts[0].other_segment", "'UTX'",
     "unknown segment (did you mean 'UT'?)"},
    {"VehicleInSegmentContact", "segment: RUA, other", "segment: vehicle, other", "vehicle",
     "environment.segment_contacts[0].segment", "'vehicle'", "unknown segment"},
    {"SegmentContactListedTwice",
     "    - {segment: RUA, other_segment: UT, force: pad, friction: slip}\n",
     "    - {segment: RUA, other_segment: UT, force: pad, friction: slip}\n"
     "    - {segment: UT, other_segment: RUA, force: pad, friction: slip}\n",
     "- {segment: UT, other_segment: RUA", "environment.segment_contacts[1].other_segment", "'RUA'",
     "the pair UT/RUA is listed twice"},
    {"SegmentContactForceOfWrongDimension", "force: pad, friction: slip}",
     "force: slip, friction: slip}", "force: slip", "environment.segment_contacts[0].force",
     "'slip'", "needs length to force"},
    {"UnknownPlaneEdgeRule", "  segment_contacts:\n",
     "  planes:\n    - {name: pan, points: [[0, 0, 0], [1 m, 0, 0], [0, 1 m, 0]], edge_rule: "
     "cut_areas}\n"
     "  segment_contacts:\n",
     "edge_rule: cut_areas", "environment.planes[0].edge_rule", "'cut_areas'",
     "unknown edge rule (did you mean 'cut_area'?); known: contact_point, cut_area"},
    {"EdgeRuleOnUnboundedPlane", "  segment_contacts:\n",
     "  planes:\n    - {name: pan, points: [[0, 0, 0], [1 m, 0, 0], [0, 1 m, 0]], bounded: false,\n"
     "       edge_rule: cut_area}\n  segment_contacts:\n",
     "edge_rule: cut_area}", "environment.planes[0].edge_rule", "'cut_area'",
     "an edge rule needs a bounded plane (bounded: true)"},
    {"DampingWithoutRateFactor", "force: pad, friction: slip}",
     "force: pad, damping: pad, friction: slip}", "damping: pad", "environment.segment_contacts[0]",
     "'{segment: RUA", "damping C(d) and rate_factor h(ddot) go together"},
    {"UnknownContactForceFunction", "force: pad, friction: slip}", "force: pads, friction: slip}",
     "force: pads", "environment.segment_contacts[0].force", "'pads'",
     "(define it under environment.functions)"},
    {"OutputIntervalAboveDuration", "output_interval: 1 ms", "output_interval: 1 s",
     "output_interval: 1 s", "simulation.output_interval", "'1 s'", "must not exceed the duration"},
};

class BadInputEdit : public ::testing::TestWithParam<BadEdit> {
protected:
    // The edited experiment's text; elbow.yaml sits next to it for the duplicate-id case.
    std::string makeText() const {
        return replaceOnce(kBaseExperiment, GetParam().from, GetParam().to);
    }
    std::string loadEditedError(const std::string& text) const {
        m_folder.write("elbow.yaml", readFile(kSource + "/muscles/elbow.yaml"));
        return getLoadError(m_folder.write("experiment.yaml", text));
    }
    std::string experimentPath() const { return m_folder.path("experiment.yaml"); }

    static std::string readFile(const std::string& path) {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

private:
    TempFolder m_folder;
};

// The message names the experiment file, the line of the bad value, the value and the reason.
TEST_P(BadInputEdit, NamesFileLineValueAndReason) {
    const std::string text = makeText();
    const std::string message = loadEditedError(text);
    EXPECT_TRUE(contains(message, experimentPath() + findLine(text, GetParam().line)));
    EXPECT_TRUE(contains(message, GetParam().value));
    EXPECT_TRUE(contains(message, GetParam().reason));
}

// The message names the field path exactly as the loader spells it.
TEST_P(BadInputEdit, NamesFieldPathExactly) {
    const std::string message = loadEditedError(makeText());
    EXPECT_TRUE(contains(message, std::string("field '") + GetParam().field + "'"));
}

INSTANTIATE_TEST_SUITE_P(BadInput, BadInputEdit, ::testing::ValuesIn(kBadEdits),
                         [](const ::testing::TestParamInfo<BadEdit>& info) {
                             return std::string(info.param.name);
                         });

// The unedited fixture loads, so every error above comes from its one edit.
TEST(BadInputFixture, BaseExperimentLoads) {
    const TempFolder folder;
    EXPECT_NO_THROW(loadExperimentFile(folder.write("experiment.yaml", kBaseExperiment)));
}

// The small body and muscle files load, so the errors inside them come from their one edit.
TEST(BadInputFixture, SmallExperimentLoads) {
    const TempFolder folder;
    folder.write("body.yaml", kSmallBody);
    folder.write("muscles.yaml", kSmallMuscles);
    EXPECT_NO_THROW(loadExperimentFile(folder.write("experiment.yaml", kSmallExperiment)));
}

// A YAML syntax error names the file and the line where the syntax breaks.
TEST(BadInputSyntax, NamesFileAndLine) {
    const TempFolder folder;
    const std::string text = replaceOnce(kBaseExperiment, "duration: 0.5 s", "duration: 0.5 s: 3");
    const std::string path = folder.write("experiment.yaml", text);
    const std::string message = getLoadError(path);
    EXPECT_TRUE(contains(message, path + findLine(text, "duration: 0.5 s: 3")));
    EXPECT_TRUE(contains(message, "YAML syntax error"));
}

// A key given twice in one map is an error, rather than one of the two values being used.
TEST(BadInputSyntax, DuplicateKeyIsAnError) {
    const TempFolder folder;
    const std::string text =
        replaceOnce(kBaseExperiment, "  duration: 0.5 s\n", "  duration: 0.5 s\n  duration: 2 s\n");
    const std::string path = folder.write("experiment.yaml", text);
    const std::string message = getLoadError(path);
    EXPECT_TRUE(contains(message, path + findLine(text, "duration: 2 s")));
    EXPECT_TRUE(contains(message, "simulation.duration"));
}

// A missing experiment file is named, with the reason.
TEST(BadInputFile, MissingExperimentFile) {
    const TempFolder folder;
    const std::string path = folder.path("no_such_experiment.yaml");
    const std::string message = getLoadError(path);
    EXPECT_TRUE(contains(message, path));
    EXPECT_TRUE(contains(message, "cannot open file"));
}

// A missing body file names the missing file and the reason.
TEST(BadInputFile, MissingBodyFileNamesTheMissingFile) {
    const TempFolder folder;
    const std::string text =
        replaceOnce(kBaseExperiment, "gebod_50th_male.yaml", "gebod_99th.yaml");
    const std::string message = getLoadError(folder.write("experiment.yaml", text));
    EXPECT_TRUE(contains(message, kSource + "/bodies/gebod_99th.yaml"));
    EXPECT_TRUE(contains(message, "cannot open file"));
}

// A missing body file also names the experiment file, line and field that refer to it.
TEST(BadInputFile, MissingBodyFileNamesTheReference) {
    const TempFolder folder;
    const std::string text =
        replaceOnce(kBaseExperiment, "gebod_50th_male.yaml", "gebod_99th.yaml");
    const std::string path = folder.write("experiment.yaml", text);
    const std::string message = getLoadError(path);
    EXPECT_TRUE(contains(message, path + findLine(text, "gebod_99th.yaml")));
    EXPECT_TRUE(contains(message, "field 'body.file'"));
}

// A posture file: the experiment's keys next to `file` replace the file's, segment by segment;
// a missing file names the reference, a bad value in the file names the posture file's line.
constexpr double kDegree = 3.14159265358979323846 / 180;

TEST(PostureFile, ExperimentKeysReplaceTheFilesSegmentBySegment) {
    const TempFolder folder;
    folder.write("posture.yaml",
                 "base_position: [0, 0, 0.5 m]\nsegments:\n  RUA: {roll: 10 deg}\n"
                 "  RLA: {pitch: 45 deg}\n");
    const std::string text =
        replaceOnce(kBaseExperiment, "posture:\n", "posture:\n  file: posture.yaml\n");
    const Experiment e = loadExperimentFile(folder.write("experiment.yaml", text), {});
    EXPECT_EQ(e.posture.p_G_base_m, (Vector3{0, 0, 0.5}));
    EXPECT_NEAR(e.posture.segments.at("RUA").ypr_rad[2], 10 * kDegree, 1e-15);
    EXPECT_NEAR(e.posture.segments.at("RLA").ypr_rad[1], 90 * kDegree, 1e-15);  // replaced
}

TEST(PostureFile, MissingPostureFileNamesTheReference) {
    const TempFolder folder;
    const std::string text =
        replaceOnce(kBaseExperiment, "posture:\n", "posture:\n  file: no_such_posture.yaml\n");
    const std::string path = folder.write("experiment.yaml", text);
    const std::string message = getLoadError(path);
    EXPECT_TRUE(contains(message, path + findLine(text, "no_such_posture.yaml")));
    EXPECT_TRUE(contains(message, "field 'posture.file'"));
}

TEST(PostureFile, BadValueNamesThePostureFile) {
    const TempFolder folder;
    const std::string posture = folder.write("posture.yaml", "segments:\n  RLA: {pitch: 45}\n");
    const std::string text =
        replaceOnce(kBaseExperiment, "posture:\n", "posture:\n  file: posture.yaml\n");
    const std::string message = getLoadError(folder.write("experiment.yaml", text));
    EXPECT_TRUE(contains(message, posture + ":2:")) << message;
    EXPECT_TRUE(contains(message, "expected an angle with its unit, e.g. '90 deg' or '1.57 rad'"))
        << message;
}

// A missing muscle file also names the experiment file, line and field that refer to it.
TEST(BadInputFile, MissingMuscleFileNamesTheReference) {
    const TempFolder folder;
    const std::string text =
        replaceOnce(kBaseExperiment, "muscles/elbow.yaml", "muscles/elbw.yaml");
    const std::string path = folder.write("experiment.yaml", text);
    const std::string message = getLoadError(path);
    EXPECT_TRUE(contains(message, kSource + "/muscles/elbw.yaml"));
    EXPECT_TRUE(contains(message, path + findLine(text, "elbw.yaml")));
    EXPECT_TRUE(contains(message, "field 'musculature[0].file'"));
}

// A bad value inside a referenced body file names that file, its line, field, value and reason.
TEST(BadInputFile, BadValueInBodyFile) {
    const TempFolder folder;
    const std::string body = replaceOnce(kSmallBody, "weight: 3.4", "weight: -3.4");
    const std::string bodyPath = folder.write("body.yaml", body);
    folder.write("muscles.yaml", kSmallMuscles);
    const std::string message = getLoadError(folder.write("experiment.yaml", kSmallExperiment));
    EXPECT_TRUE(contains(message, bodyPath + findLine(body, "weight: -3.4")));
    EXPECT_TRUE(contains(message, "field 'segments[1].weight' = '-3.4'"));
    EXPECT_TRUE(contains(message, "out of range"));
}

// A body's checks across segments and joints point at the key that breaks them.
TEST(BadInputFile, BodyTopologyNamesTheKey) {
    struct Case {
        const char* from;
        const char* to;
        const char* line;
        const char* field;
        const char* reason;
    };
    for (const Case& c :
         {Case{"  - name: B\n", "  - name: A\n", "  - name: A", "field 'segments[1].name' = 'A'",
               "duplicate segment name"},
          Case{"distal: B", "distal: A", "distal: A", "field 'joints[0].distal' = 'A'",
               "a joint must connect two segments"}}) {
        const TempFolder folder;
        folder.write("muscles.yaml", kSmallMuscles);
        const std::string body = replaceOnce(kSmallBody, c.from, c.to);
        const std::string path = folder.write("body.yaml", body);
        const std::string message = getLoadError(folder.write("experiment.yaml", kSmallExperiment));
        EXPECT_TRUE(contains(message, path + findLine(body, c.line))) << message;
        EXPECT_TRUE(contains(message, c.field)) << message;
        EXPECT_TRUE(contains(message, c.reason)) << message;
    }
}

// A segment gives its weight or its mass (resolved files), not both; a mass needs its unit.
TEST(BadInputFile, SegmentWithWeightAndMass) {
    const TempFolder folder;
    folder.write("muscles.yaml", kSmallMuscles);
    const std::string both =
        replaceOnce(kSmallBody, "weight: 3.4", "weight: 3.4\n    mass: 1.5 kg");
    const std::string bothPath = folder.write("body.yaml", both);
    std::string message = getLoadError(folder.write("experiment.yaml", kSmallExperiment));
    EXPECT_TRUE(contains(message, bothPath + ":")) << message;
    EXPECT_TRUE(contains(message, "field 'segments[1]'")) << message;
    EXPECT_TRUE(contains(message, "give exactly one of weight or mass")) << message;
    folder.write("body.yaml", replaceOnce(kSmallBody, "weight: 3.4", "mass: 1.5 furlongs"));
    message = getLoadError(folder.path("experiment.yaml"));
    EXPECT_TRUE(contains(message, "field 'segments[1].mass' = '1.5 furlongs'")) << message;
    EXPECT_TRUE(contains(message, "unknown mass unit 'furlongs'")) << message;
}

// A joint lock (B.5 fields 4-6) with a negative or zero value, or an unknown key, names the
// body file, its line, the field and the value.
TEST(BadInputFile, BadJointLockInBodyFile) {
    const TempFolder folder;
    folder.write("muscles.yaml", kSmallMuscles);
    const std::string damping = "damping: {viscous: 0, coulomb: 0, coulomb_full_velocity: 1}";
    const struct {
        const char* lock;
        const char* field;
        const char* reason;
    } cases[] = {
        {"lock: {torque_limit: -50, unlock_torque: 2, unlock_speed: 0.1}",
         "field 'joints[0].lock.torque_limit' = '-50'", "must be > 0"},
        {"lock: {torque_limit: 50, unlock_torque: 0, unlock_speed: 0.1}",
         "field 'joints[0].lock.unlock_torque' = '0'", "a joint that never locks has no lock"},
        {"lock: {torque_limit: 50, unlock_torque: 2, unlock_speed: -0.1}",
         "field 'joints[0].lock.unlock_speed' = '-0.1'", "must be > 0"},
        {"lock: {torque_limit: 50, unlock_torque: 2, unlock_sped: 0.1}",
         "field 'joints[0].lock.unlock_sped'", "(did you mean 'unlock_speed'?)"},
    };
    for (const auto& c : cases) {
        const std::string body = replaceOnce(kSmallBody, damping, damping + "\n    " + c.lock);
        const std::string bodyPath = folder.write("body.yaml", body);
        const std::string message = getLoadError(folder.write("experiment.yaml", kSmallExperiment));
        EXPECT_TRUE(contains(message, bodyPath + findLine(body, "lock:"))) << c.lock;
        EXPECT_TRUE(contains(message, c.field)) << c.lock;
        EXPECT_TRUE(contains(message, c.reason)) << c.lock;
    }
}

// An unknown segment inside a referenced muscle file names that file, its line and field.
TEST(BadInputFile, UnknownSegmentInMuscleFile) {
    const TempFolder folder;
    folder.write("body.yaml", kSmallBody);
    const std::string muscles = replaceOnce(kSmallMuscles, "{segment: B,", "{segment: BB,");
    const std::string musclesPath = folder.write("muscles.yaml", muscles);
    const std::string message = getLoadError(folder.write("experiment.yaml", kSmallExperiment));
    EXPECT_TRUE(contains(message, musclesPath + findLine(muscles, "segment: BB")));
    EXPECT_TRUE(contains(message, "field 'muscles[0].insertion.segment' = 'BB'"));
    EXPECT_TRUE(contains(message, "unknown segment"));
}

// A --set value of the wrong kind names the assignment, the field, the value and the reason.
TEST(BadInputOverride, BadValueNamesTheAssignment) {
    const TempFolder folder;
    const std::string path = folder.write("experiment.yaml", kBaseExperiment);
    const std::string message = getLoadError(path, {"simulation.duration=abc"});
    EXPECT_TRUE(contains(message, path));
    EXPECT_TRUE(contains(message, "--set simulation.duration=abc"));
    EXPECT_TRUE(contains(message, "field 'simulation.duration' = 'abc'"));
    EXPECT_TRUE(contains(message, "expected a time"));
}

// A --set of an unknown key names the assignment and suggests the known key.
TEST(BadInputOverride, UnknownKeyNamesTheAssignment) {
    const TempFolder folder;
    const std::string path = folder.write("experiment.yaml", kBaseExperiment);
    const std::string message = getLoadError(path, {"simulation.duraton=1 s"});
    EXPECT_TRUE(contains(message, "--set simulation.duraton=1 s"));
    EXPECT_TRUE(contains(message, "field 'simulation.duraton'"));
    EXPECT_TRUE(contains(message, "(did you mean 'duration'?)"));
}

// A --set out of range names the assignment rather than the file's line for that field.
TEST(BadInputOverride, OutOfRangeNamesTheAssignment) {
    const TempFolder folder;
    const std::string path = folder.write("experiment.yaml", kBaseExperiment);
    const std::string message = getLoadError(path, {"muscle_parameters.all.fmu=150"});
    EXPECT_TRUE(contains(message, path + " (--set muscle_parameters.all.fmu=150)"));
    EXPECT_TRUE(contains(message, "field 'muscle_parameters.all.fmu' = '150'"));
    EXPECT_TRUE(contains(message, "out of range"));
}

// A --set without '=' names the assignment and the expected form.
TEST(BadInputOverride, MissingEqualsNamesTheAssignment) {
    const TempFolder folder;
    const std::string path = folder.write("experiment.yaml", kBaseExperiment);
    const std::string message = getLoadError(path, {"simulation.duration"});
    EXPECT_TRUE(contains(message, "--set simulation.duration"));
    EXPECT_TRUE(contains(message, "expected PATH=VALUE"));
}

// A --set indexing past the end of a list names the assignment and the missing element.
TEST(BadInputOverride, IndexOutOfRangeNamesTheAssignment) {
    const TempFolder folder;
    const std::string path = folder.write("experiment.yaml", kBaseExperiment);
    const std::string message = getLoadError(path, {"musculature[3].side=left"});
    EXPECT_TRUE(contains(message, "--set musculature[3].side=left"));
    EXPECT_TRUE(contains(message, "no element [3]"));
    EXPECT_TRUE(contains(message, path));
}

// A --set value that is not valid YAML names the assignment.
TEST(BadInputOverride, InvalidYamlValueNamesTheAssignment) {
    const TempFolder folder;
    const std::string path = folder.write("experiment.yaml", kBaseExperiment);
    const std::string message = getLoadError(path, {"simulation.duration=[1"});
    EXPECT_TRUE(contains(message, "--set simulation.duration=[1"));
    EXPECT_TRUE(contains(message, "not valid YAML"));
}

// A message quotes a block-style value on one line, so that each error is one line.
TEST(BadInputMessage, BlockValueIsQuotedOnOneLine) {
    const TempFolder folder;
    const std::string text =
        replaceOnce(kBaseExperiment, "    at: 0.5 s\n", "    at: 0.5 s\n    peak: max\n");
    const std::string message = getLoadError(folder.write("experiment.yaml", text));
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

}  // namespace
}  // namespace atb::io
