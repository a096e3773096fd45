// lib/study/attachment_displacement.h and force_angle_curve.h: attachment points move along the
// line from the joint centre (hand-computed on a three-segment body, and on the elbow through
// the posture poses), and force-angle curves are compared on a common angle grid.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <cmath>
#include <string>

#include "body/frames.h"
#include "body/posture.h"
#include "io/experiment_loader.h"
#include "study/atomic_file.h"
#include "study/attachment_displacement.h"
#include "study/force_angle_curve.h"
#include "study/rank_group.h"
#include "study/sensitivity_report.h"
#include "study/study_loader.h"
#include "study/study_runner.h"
#include "support/built_body_rig.h"
#include "support/temp_folder.h"

namespace atb::study {
namespace {

constexpr double kTolerance = 1e-12;

void expectPoint(const Vector3& expected, const Vector3& actual) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], kTolerance) << "component " << i;
}

// A (base, upright) with B on joint J1 at A's (0, 0, 0.2) and C on J2 at A's (0.1, 0, 0), C
// rolled +90 deg: C's frame has its y axis along Ground z. Muscle m runs from C to B.
Experiment makeThreeSegmentExperiment() {
    Experiment e;
    for (const char* name : {"A", "B", "C"}) e.body.segments.push_back(Segment{name});
    e.body.joints = {test::makeJoint("J1", "A", "B", JointType::Ball, {0, 0, 0.2}, {0, 0, -0.3}),
                     test::makeJoint("J2", "A", "C", JointType::Ball, {0.1, 0, 0}, {0, 0, -0.1})};
    e.selection.base = "A";
    e.posture.segments["C"].ypr_rad = {0, 0, M_PI / 2};
    MuscleSpec m;
    m.id = "m";
    m.path = {{"C", {0.3, 0.2, -0.1}}, {"B", {0.05, 0, 0.1}}};
    e.musculature.muscles.push_back(m);
    return e;
}

// Verify the displaced point is J + (1 + f)(P - J), away for f > 0 and towards for f < 0.
TEST(StudySensitivity, DisplacedPointIsOnTheLineFromTheJoint) {
    expectPoint({0.11, 0, 0.2}, calcDisplacedPoint({0.1, 0, 0.2}, {0, 0, 0.2}, 0.1));
    expectPoint({0, 0.09, 0.2}, calcDisplacedPoint({0, 0.1, 0.2}, {0, 0, 0.2}, -0.1));
    expectPoint({1, 2, 3}, calcDisplacedPoint({1, 2, 3}, {-4, 5, 0.5}, 0));
}

// Verify the joint centre in a segment that is not one of the joint's: J1 is at Ground
// (0, 0, 0.2); C's origin is at (0.1, 0, 0) - Rx(90 deg) (0, 0, -0.1) = (0.1, -0.1, 0), so
// in C, J1 = Rx(-90 deg) (-0.1, 0.1, 0.2) = (-0.1, 0.2, -0.1).
TEST(StudySensitivity, JointCentreInAnotherSegmentThroughThePoses) {
    const Experiment e = makeThreeSegmentExperiment();
    const Joint& j1 = *e.body.findJoint("J1");
    expectPoint({0, 0, 0.2}, calcJointCentreIn(e, j1, "A"));
    expectPoint({0, 0, -0.3}, calcJointCentreIn(e, j1, "B"));
    expectPoint({-0.1, 0.2, -0.1}, calcJointCentreIn(e, j1, "C"));
    expectPoint({0, 0, 0.2}, calcJointCentreIn(e, j1, "ground"));
}

// Verify origin (on C) and insertion (on B) move by hand-computed amounts: origin
// J + 1.1 (0.4, 0, 0) = (0.34, 0.2, -0.1) in C; insertion J + 1.2 (0.05, 0, 0.4) = (0.06, 0, 0.18).
TEST(StudySensitivity, AttachmentsMoveByTheirFractions) {
    Experiment e = makeThreeSegmentExperiment();
    displaceAttachments(e, {"J1", {"m"}, 0.1, 0.2});
    const MuscleSpec& m = e.musculature.muscles.front();
    expectPoint({0.34, 0.2, -0.1}, m.path.front().p_S_m);
    expectPoint({0.06, 0, 0.18}, m.path.back().p_S_m);
}

// Verify on the eccentric elbow study that the biceps origin (on the upper trunk, UT) and
// insertion (on the forearm) end up 1.1 times as far from the elbow centre, on the same line,
// seen in Ground with the posture's poses.
TEST(StudySensitivity, ElbowAttachmentsMoveAwayFromTheElbowInGround) {
    const Experiment before = io::loadExperimentFile(std::string(ATB_SOURCE_DIR) +
                                                     "/experiments/elbow_eccentric_60lb.yaml");
    Experiment after = before;
    displaceAttachments(after, {"RE", {"biceps_brachii_long_head_r"}, 0.1, 0.1});
    const auto X_GS = body::calcSegmentPoses(before.body, before.posture, before.selection.base);
    const Joint& elbow = *before.body.findJoint("RE");
    const SimTK::Vec3 p_G_J = X_GS.at(elbow.proximal) * body::toVec3(elbow.p_P_J_m);
    const auto inGround = [&](const PathPoint& p) {
        return X_GS.at(p.segment) * body::toVec3(p.p_S_m);
    };
    const MuscleSpec& m0 = before.musculature.muscles[1];
    const MuscleSpec& m1 = after.musculature.muscles[1];
    ASSERT_EQ(m1.id, "biceps_brachii_long_head_r");
    EXPECT_EQ(m1.path.front().segment, "UT");
    for (std::size_t k : {std::size_t(0), m1.path.size() - 1}) {
        const SimTK::Vec3 d0 = inGround(m0.path[k]) - p_G_J, d1 = inGround(m1.path[k]) - p_G_J;
        EXPECT_NEAR((d1 - 1.1 * d0).norm(), 0, kTolerance) << "point " << k;
    }
    EXPECT_EQ(after.musculature.muscles[0].path.front().p_S_m,
              before.musculature.muscles[0].path.front().p_S_m);
}

// Verify the first sweep keeps only samples that carry the angle further, up to its extreme.
TEST(StudySensitivity, FirstSweepIsMonotoneUpToTheExtreme) {
    const ForceAngleCurve up =
        extractFirstSweep({90, 90, 91, 93, 92, 95, 97, 96}, {1, 2, 3, 4, 5, 6, 7, 8});
    EXPECT_EQ(up.direction, 1);
    EXPECT_EQ(up.s, (std::vector<double>{90, 91, 93, 95, 97}));
    EXPECT_EQ(up.force, (std::vector<double>{1, 3, 4, 6, 7}));
    const ForceAngleCurve down = extractFirstSweep({90, 85, 80, 82}, {1, 2, 3, 4});
    EXPECT_EQ(down.direction, -1);
    EXPECT_EQ(down.s, (std::vector<double>{-90, -85, -80}));
    EXPECT_DOUBLE_EQ(interpolateForce(down, -82.5), 2.5);
}

// Verify the common range is the overlap and the deviation of F = 100 + (a - 90) from F = 100
// over 90..100 deg averages 5 % and peaks at 10 %.
TEST(StudySensitivity, DeviationOnTheCommonGrid) {
    const ForceAngleCurve control = extractFirstSweep({90, 100, 105}, {100, 100, 100});
    const ForceAngleCurve curve = extractFirstSweep({88, 90, 100}, {98, 100, 110});
    const std::optional<SweepRange> range = findCommonRange({&control, &curve});
    ASSERT_TRUE(range);
    EXPECT_DOUBLE_EQ(range->from_s, 90);
    EXPECT_DOUBLE_EQ(range->to_s, 100);
    const Deviation d = calcDeviation(curve, control, makeGrid(*range, 101));
    EXPECT_NEAR(d.average_percent, 5, 1e-9);
    EXPECT_NEAR(d.max_percent, 10, 1e-9);
    const ForceAngleCurve opposite = extractFirstSweep({90, 80}, {1, 1});
    EXPECT_FALSE(findCommonRange({&control, &opposite}));
}

// Verify a short sensitivity run end to end: a case identical to the control deviates by exactly
// 0 %, a displaced one by more, and the curves and the table are written.
TEST(StudySensitivity, RunComparesCasesWithTheControl) {
    const atb::testing::TempFolder folder;
    const std::string file =
        folder.write("sens.yaml", "base: " + std::string(ATB_SOURCE_DIR) +
                                      "/experiments/elbow_eccentric_60lb.yaml" + R"(
set: {simulation.duration: 0.15 s}
sensitivity:
  joint: RE
  muscles: [brachioradialis_r]
  angle: elbow_included_angle_deg
  control: control
  cases: [{id: moved, insertion: 0.2}, {id: same}, {id: control}]
)");
    const Study study = loadStudyFile(file);
    const RankGroup ranks;
    RunOptions options;
    options.output_dir = folder.path("out");
    options.show_progress = false;
    const StudyRunReport report = runStudy(study, options, ranks);
    ASSERT_EQ(report.completed, 3);
    const SensitivityResult result = analyseSensitivity(study, report.folder);
    ASSERT_EQ(result.compared_cases, (std::vector<std::string>{"moved", "same"}));
    EXPECT_EQ(result.rows[0].case_id, "moved");
    EXPECT_GT(result.rows[0].deviation.max_percent, 0.1);
    EXPECT_EQ(result.rows[1].case_id, "same");
    EXPECT_EQ(result.rows[1].deviation.max_percent, 0);
    EXPECT_EQ(result.rows.back().muscle, "all");
    EXPECT_GT(result.range.to_s, result.range.from_s);
    for (const char* name :
         {"curves/moved.csv", "force_vs_angle_brachioradialis_r.csv", "deviation.csv"})
        EXPECT_TRUE(readTextFile(report.folder + "/" + name)) << name;
}

}  // namespace
}  // namespace atb::study
