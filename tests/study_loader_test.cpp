// lib/study/study_loader.h: bad study files are rejected before any case runs, with the file,
// line, field and value, and a did-you-mean where a name is close to a known one.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <string>

#include "model/input_error.h"
#include "study/study_loader.h"
#include "support/temp_folder.h"

namespace atb::study {
namespace {

using atb::testing::TempFolder;

const std::string kEccentric =
    std::string(ATB_SOURCE_DIR) + "/experiments/elbow_eccentric_60lb.yaml";

// The InputError message of loading `body` (after a base line) as a study file, or "".
std::string loadError(const std::string& body) {
    const TempFolder folder;
    const std::string file = folder.write("bad.yaml", "base: " + kEccentric + "\n" + body);
    try {
        loadStudyFile(file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

const char* kGridHead = "design:\n  kind: grid\n  factors:\n";

// Verify an unknown key names the file and line and suggests the key meant.
TEST(StudyLoader, UnknownKeyHasLineAndSuggestion) {
    const std::string e = loadError("desing: {kind: grid, factors: []}\n");
    EXPECT_TRUE(contains(e, "bad.yaml:2:")) << e;
    EXPECT_TRUE(contains(e, "(did you mean 'design'?)")) << e;
}

// Verify an unknown design kind, muscle and metric are named with suggestions.
TEST(StudyLoader, UnknownNamesSuggestTheKnownOnes) {
    EXPECT_TRUE(contains(loadError("design: {kind: latin_hypercub, factors: []}\n"),
                         "(did you mean 'latin_hypercube'?)"));
    const std::string muscle = loadError(
        std::string(kGridHead) + "    - {parameter: fmu, muscles: brachialis, values: [80]}\n");
    EXPECT_TRUE(contains(muscle, "bad.yaml:5:")) << muscle;
    EXPECT_TRUE(contains(muscle, "'brachialis'")) << muscle;
    EXPECT_TRUE(contains(muscle, "did you mean 'brachialis_r'")) << muscle;
    const std::string metric =
        loadError(std::string(kGridHead) +
                  "    - {parameter: fmu, values: [80]}\nmetrics: [peak_force_brachialis]\n");
    EXPECT_TRUE(contains(metric, "did you mean 'peak_force_brachialis_N'")) << metric;
    EXPECT_TRUE(
        contains(loadError(std::string(kGridHead) + "    - {parameter: fmuu, values: [80]}\n"),
                 "did you mean 'fmu'"));
}

// Verify a factor none of whose values load (a mistyped path) fails at load time with the
// experiment loader's message.
TEST(StudyLoader, FactorThatNeverLoadsFailsEarly) {
    const std::string e =
        loadError(std::string(kGridHead) + "    - {path: simulation.durration, values: [0.1 s]}\n");
    EXPECT_TRUE(contains(e, "bad.yaml:5:")) << e;
    EXPECT_TRUE(contains(e, "no value of this factor gives a valid experiment")) << e;
    EXPECT_TRUE(contains(e, "did you mean 'duration'")) << e;
}

// Verify a sampled range with a bare 0 at one end (zero needs no unit) and a bare number at the
// other fails at load time: every case between them would be a time without its unit.
TEST(StudyLoader, SampledRangeWithoutAUnitFailsEarly) {
    const std::string e = loadError(
        "design: {kind: latin_hypercube, samples: 2, seed: 1,\n"
        "         factors: [{parameter: del, min: 0, max: 0.1}]}\n");
    EXPECT_TRUE(contains(e, "bad.yaml:3:")) << e;
    EXPECT_TRUE(contains(e, "the values between min and max do not give a valid experiment")) << e;
    EXPECT_TRUE(contains(e, "expected a time with its unit")) << e;
    EXPECT_EQ(loadError("design: {kind: latin_hypercube, samples: 2, seed: 1,\n"
                        "         factors: [{parameter: del, min: 0 s, max: 0.1 s}]}\n"),
              "");
}

// Verify the design's structure rules: grid vs sampled keys, a seed, ranges, one variation.
TEST(StudyLoader, DesignStructureRules) {
    EXPECT_TRUE(
        contains(loadError(std::string(kGridHead) + "    - {parameter: fmu, min: 50, max: 90}\n"),
                 "a grid factor takes 'values'"));
    EXPECT_TRUE(contains(
        loadError(
            "design: {kind: random, samples: 3, factors: [{parameter: fmu, min: 1, max: 2}]}\n"),
        "missing required field 'seed'"));
    EXPECT_TRUE(contains(loadError("design: {kind: random, samples: 3, seed: 1, "
                                   "factors: [{parameter: del, min: 0.1 s, max: 0.2}]}\n"),
                         "must have the same unit as min"));
    EXPECT_TRUE(contains(loadError(""), "exactly one of 'design' or 'sensitivity'"));
}

// Verify the sensitivity section checks its joint, angle column and control.
TEST(StudyLoader, SensitivityNamesAreChecked) {
    const std::string head =
        "sensitivity:\n  angle: elbow_included_angle_deg\n  cases: [{id: a, origin: 0.1}, {id: "
        "b}]\n";
    EXPECT_TRUE(contains(loadError(head + "  joint: ELBOW\n  control: b\n"), "unknown joint"));
    EXPECT_TRUE(contains(loadError(head + "  joint: RE\n  control: c\n"), "not one of the cases"));
    const std::string angle = loadError(
        "sensitivity:\n  joint: RE\n  angle: elbow_included_angel_deg\n  control: b\n"
        "  cases: [{id: a, origin: 0.1}, {id: b}]\n");
    EXPECT_TRUE(contains(angle, "not a time-series column")) << angle;
    EXPECT_TRUE(contains(angle, "did you mean 'elbow_included_angle_deg'")) << angle;
}

}  // namespace
}  // namespace atb::study
