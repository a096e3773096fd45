// lib/io/quantity.h: a dimensional value given as a bare number is never taken as SI. It is
// refused, in a file and in --set, with a message naming the file, line, field, value and the unit
// expected, unless it is zero or its file declares `units:` (docs/units.md); then the declared
// unit applies, derived kinds (velocity, acceleration, rate) from their base kinds.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "atb_test_paths.h"

#include "io/experiment_loader.h"
#include "support/atb_process.h"
#include "support/input_error_message.h"
#include "support/temp_folder.h"

namespace atb {
namespace {

using atb::testing::contains;
using atb::testing::getInputErrorMessage;
using atb::testing::TempFolder;

const std::string kSource = ATB_SOURCE_DIR;
const std::string kEccentric = kSource + "/experiments/elbow_eccentric_60lb.yaml";

constexpr double kPound_kg = 0.45359237;
constexpr double kInch_m = 0.0254;

// A one-segment experiment with an added mass of `mass`, after the declaration `units_line`.
std::string writeExperiment(const TempFolder& t, const std::string& units_line,
                            const std::string& mass) {
    return t.write("bare.yaml",
                   "name: bare\n" + units_line + "body:\n  file: " + kSource +
                       "/bodies/gebod_50th_male.yaml\n  segments: [RUA]\n  base: RUA\n"
                       "loading:\n  added_masses:\n"
                       "    - {name: weight, segment: RUA, point: [0, 0, 0.1 m], mass: " +
                       mass + "}\nsimulation:\n  duration: 0.1 s\n");
}

std::string loadError(const std::string& file, const std::vector<std::string>& overrides) {
    return getInputErrorMessage([&] { io::loadExperimentFile(file, overrides); });
}

// Verify a bare mass in a file names the file, line and column, field, value and the unit expected.
TEST(UnitsRule, BareMassInAFileIsRefusedWithTheUnitExpected) {
    const TempFolder t;
    const std::string file = writeExperiment(t, "", "60");
    EXPECT_EQ(
        loadError(file, {}),
        file +
            ":8:64: field 'loading.added_masses[0].mass' = '60': expected a mass with its unit, "
            "e.g. '60 lb' or '27.2 kg' (a bare number is not taken as SI; or declare the file's "
            "units:, see docs/units.md)");
}

// Verify --set refuses bare numbers of several kinds, naming the assignment, field and unit
// expected.
TEST(UnitsRule, BareNumbersInSetAreRefusedForEveryKind) {
    const std::vector<std::pair<std::string, std::string>> cases{
        {"loading.added_masses[0].mass=60",
         "expected a mass with its unit, e.g. '60 lb' or '27.2 kg'"},
        {"loading.added_masses[0].point=[0, 0, 2]",
         "expected a length with its unit, e.g. '10 in'"},
        {"simulation.duration=2", "expected a time with its unit, e.g. '250 ms' or '0.25 s'"},
        {"loading.gravity=[0, 0, 9.81]", "expected an acceleration with its unit, e.g. '2 g'"},
        {"muscle_parameters.all.clasp_knife_rate=65",
         "expected a rate with its unit, e.g. '20 Hz'"},
        {"muscle_parameters.all.rectim=0.1", "expected a time with its unit"},
        {"posture.segments.RLA.pitch=90", "expected an angle with its unit, e.g. '90 deg'"},
        {"posture.segments.RLA.angular_velocity=[0, 0, 1]",
         "expected an angular velocity with its unit"},
    };
    for (const auto& [assignment, expected] : cases) {
        const std::string e = loadError(kEccentric, {assignment});
        EXPECT_TRUE(contains(e, "elbow_eccentric_60lb.yaml (--set " + assignment + ")")) << e;
        EXPECT_TRUE(contains(e, expected)) << e;
    }
}

// Verify a belt's or plane's points without `unit:` follow the same rule.
TEST(UnitsRule, BeltPointsWithoutAUnitNeedTheirUnits) {
    const std::string e =
        loadError(kEccentric, {"environment={functions: {w: {constant: 1000, y_unit: N}}, "
                               "belts: [{name: b, force: w, points: [{segment: vehicle, "
                               "point: [0.3, 0, 0]}, {segment: RUA, point: [0, 0, 0]}]}]}"});
    EXPECT_TRUE(
        contains(e, "field 'environment.belts[0].points[0].point[0]' = '0.3': expected a length"))
        << e;
}

// Verify a function without y_unit is dimensionless, so a pulse refuses it and says which keys
// give a function its units.
TEST(UnitsRule, PulseFunctionWithoutItsUnitIsRefused) {
    const std::string e =
        loadError(kEccentric, {"environment={functions: {p: {table: [[0, 0], [1, 2]], x_unit: s}}, "
                               "pulse: {direction: [0, 1, 0], acceleration: p}}"});
    EXPECT_TRUE(contains(e,
                         "function 'p' maps time to dimensionless, but this needs time to "
                         "acceleration (a function's x_unit and y_unit give its units"))
        << e;
}

// Verify a body or muscle file must declare every kind of unit its numbers have: a body file
// without its angle unit, or a muscle file without its time unit (RECTIM, DEL), is refused
// naming the kind, where an undeclared kind used to be taken as SI.
TEST(UnitsRule, DataFilesDeclareEveryKindTheyUse) {
    const TempFolder t;
    std::string body = testing::readFile(kSource + "/bodies/gebod_50th_male.yaml");
    const std::string units = "units: {length: in, force: lbf, time: s, angle: deg}";
    ASSERT_NE(body.find(units), std::string::npos);
    body.replace(body.find(units), units.size(), "units: {length: in, force: lbf, time: s}");
    const std::string noAngle = loadError(kEccentric, {"body.file=" + t.write("body.yaml", body)});
    EXPECT_TRUE(contains(noAngle, "field 'units'")) << noAngle;
    EXPECT_TRUE(contains(noAngle, "missing 'angle'")) << noAngle;
    const std::string noTime = loadError(
        kEccentric, {"musculature=[{inline: {region: t, units: {length: in, force: lbf}, side: "
                     "right, muscles: [{muscle: m, fscale: 10, origin: {segment: RUA, point: [0, "
                     "0, 0]}, insertion: {segment: RLA, point: [0, 0, 1]}}]}}]"});
    EXPECT_TRUE(contains(noTime, "missing 'time'")) << noTime;
}

// Verify zero needs no unit, and that the values with units convert as before.
TEST(UnitsRule, ZeroNeedsNoUnit) {
    const Experiment e =
        io::loadExperimentFile(kEccentric, {"loading.added_masses[0].point=[0, 0, 3 in]"});
    EXPECT_EQ(e.loading.added_masses[0].p_S_m, (Vector3{0, 0, 3 * kInch_m}));
    EXPECT_DOUBLE_EQ(e.loading.added_masses[0].mass_kg, 60 * kPound_kg);
}

// Verify a file's `units:` makes its bare numbers (and those of --set) mean the declared unit.
TEST(UnitsRule, DeclaredUnitsApplyToBareNumbers) {
    const TempFolder t;
    const std::string file = writeExperiment(t, "units: {mass: lb, length: in, time: s}\n", "60");
    const Experiment e =
        io::loadExperimentFile(file, {"posture.base_velocity=[10, 0, 0]", "body.base_joint=free",
                                      "loading.gravity=[0, 0, 386.1]"});
    EXPECT_DOUBLE_EQ(e.loading.added_masses[0].mass_kg, 60 * kPound_kg);
    EXPECT_DOUBLE_EQ(e.posture.v_G_base_m_per_s[0], 10 * kInch_m);  // velocity = length / time
    EXPECT_DOUBLE_EQ(e.loading.gravity_G_m_per_s2[2],
                     386.1 * kInch_m);  // acceleration = length / time^2
    EXPECT_TRUE(contains(loadError(file, {"posture.segments.RUA.pitch=90"}), "expected an angle"));
    const Experiment si = io::loadExperimentFile(writeExperiment(t, "units: SI\n", "27.2"), {});
    EXPECT_DOUBLE_EQ(si.loading.added_masses[0].mass_kg, 27.2);
}

// Verify a bad declaration is refused with what it allows.
TEST(UnitsRule, BadDeclarationsAreRefused) {
    const TempFolder t;
    EXPECT_TRUE(contains(loadError(writeExperiment(t, "units: {weight: lb}\n", "60 lb"), {}),
                         "unknown key 'weight'; allowed keys: length, mass, time, force, angle"));
    EXPECT_TRUE(contains(loadError(writeExperiment(t, "units: {mass: lbs}\n", "60 lb"), {}),
                         "field 'units.mass' = 'lbs': unknown mass unit (did you mean 'lb'?)"));
    EXPECT_TRUE(contains(loadError(writeExperiment(t, "units: imperial\n", "60 lb"), {}),
                         "expected SI or a map such as {length: in, mass: lb, time: s}"));
}

}  // namespace
}  // namespace atb
