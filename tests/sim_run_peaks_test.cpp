// The answers of summary.json and the run printout (sim/run_peaks.h, sim/peaks_report.h,
// sim/metric_unit.h): each peak with its time and unit, and a peak at the first or last sample
// flagged, since there it is an edge of the run's window rather than a peak of the response.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "atb_test_paths.h"
#include "io/experiment_loader.h"
#include "sim/metric_unit.h"
#include "sim/peaks_report.h"
#include "sim/run_outputs.h"
#include "sim/run_report.h"
#include "support/simulation_result_helpers.h"
#include "support/temp_folder.h"

namespace atb::sim {
namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Verify the place rule on hand-made series: the largest value at the last sample is "still
// rising", at the first "falling after", in between nothing, equal values "constant"; for a
// smallest value the same with "still falling".
TEST(PeakPlace, FirstLastInsideOrConstant) {
    EXPECT_EQ(findPeak({0, 1, 2, 3}).place, PeakPlace::LastSample);
    EXPECT_EQ(findPeak({0, 1, 2, 3}).index, 3u);
    EXPECT_EQ(findPeak({3, 2, 1}).place, PeakPlace::FirstSample);
    EXPECT_EQ(findPeak({0, 5, 1}).place, PeakPlace::Inside);
    EXPECT_EQ(findPeak({0, 5, 1}).index, 1u);
    EXPECT_EQ(findPeak({0, 5, 5}).place, PeakPlace::Inside);  // reached before the end, then held
    EXPECT_EQ(findPeak({0, 0, 0}).place, PeakPlace::Constant);
    EXPECT_EQ(findPeak({0, 1, 2, 3}, PeakSense::Smallest).place, PeakPlace::FirstSample);
    EXPECT_EQ(findPeak({3, 2, 1}, PeakSense::Smallest).place, PeakPlace::LastSample);
    EXPECT_EQ(describePeakPlace(PeakPlace::LastSample), "at the end of the run, still rising");
    EXPECT_EQ(describePeakPlace(PeakPlace::LastSample, PeakSense::Smallest),
              "at the end of the run, still falling");
    EXPECT_EQ(describePeakPlace(PeakPlace::Inside), "");
}

// Four samples 0.1 s apart: a belt rising to the end, a contact peaking at 0.1 s and one never
// touched, an accelerometer, a muscle, and the head moving 3 m along x and 4 m along z (5 m)
// at 0.2 s, then back to 3 m along x only.
TimeSeries makeSeries() {
    TimeSeries s;
    s.columns = {"time",
                 "belt.lap.max_force",
                 "contact.pan.LT.force",
                 "contact.pan.RUL.force",
                 "segment_contact.H.UT.force",
                 "accel.head.resultant_g",
                 "muscle.m_r.force",
                 "muscle.m_r.length",
                 "segment.H.x",
                 "segment.H.y",
                 "segment.H.z"};
    s.rows = {{0.0, 0, 10, 0, 0, 1, 50, 0.3, 1, 2, 3},
              {0.1, 100, 40, 0, 7, 9, 80, 0.3, 2, 2, 5},
              {0.2, 200, 20, 0, 2, 3, 60, 0.3, 4, 2, 7},
              {0.3, 300, 30, 0, 1, 2, 55, 0.3, 4, 2, 3}};
    return s;
}

TEST(RunPeaks, EachKindWithItsTimeUnitAndPlace) {
    const RunPeaks p = findRunPeaks(makeSeries());
    ASSERT_EQ(p.belts.size(), 1u);
    EXPECT_EQ(p.belts[0].name, "lap");
    EXPECT_EQ(p.belts[0].value, 300);
    EXPECT_EQ(p.belts[0].time_s, 0.3);
    EXPECT_EQ(p.belts[0].unit, "N");
    EXPECT_EQ(p.belts[0].place, PeakPlace::LastSample);
    ASSERT_EQ(p.plane_contacts.size(), 2u);
    EXPECT_EQ(p.plane_contacts[0].name, "pan.LT");
    EXPECT_EQ(p.plane_contacts[0].value, 40);
    EXPECT_EQ(p.plane_contacts[0].time_s, 0.1);
    EXPECT_EQ(p.plane_contacts[0].place, PeakPlace::Inside);
    EXPECT_EQ(p.plane_contacts[1].place, PeakPlace::Constant);
    ASSERT_EQ(p.segment_contacts.size(), 1u);
    EXPECT_EQ(p.segment_contacts[0].name, "H.UT");
    ASSERT_EQ(p.accelerometers.size(), 1u);
    EXPECT_EQ(p.accelerometers[0].unit, "g");
    EXPECT_EQ(p.accelerometers[0].value, 9);
    ASSERT_EQ(p.muscles.size(), 1u);  // its force, not its length
    EXPECT_EQ(p.muscles[0].name, "m_r");
    EXPECT_EQ(p.muscles[0].value, 80);
    ASSERT_TRUE(p.head.has_value());
    EXPECT_DOUBLE_EQ(p.head->peak_m, 5);
    EXPECT_DOUBLE_EQ(p.head->peak_time_s, 0.2);
    EXPECT_DOUBLE_EQ(p.head->final_m, 3);
    EXPECT_DOUBLE_EQ(p.head->final_xyz_m[0], 3);
    EXPECT_DOUBLE_EQ(p.head->final_xyz_m[2], 0);
}

TEST(RunPeaks, JsonCarriesUnitsTimesAndTheFlag) {
    const std::string json = makePeaksJson(findRunPeaks(makeSeries())).dump(0);
    EXPECT_TRUE(contains(
        json,
        R"("name": "lap", "quantity": "belt.lap.max_force", "value": 300, "unit": "N", "time_s": 0.3, "peak_at": "last_sample", "note": "at the end of the run, still rising")"))
        << json;
    EXPECT_TRUE(contains(
        json,
        R"("name": "pan.LT", "quantity": "contact.pan.LT.force", "value": 40, "unit": "N", "time_s": 0.1, "peak_at": "inside"})"))
        << json;
    EXPECT_TRUE(contains(json, R"("head_displacement": {"segment": "H")")) << json;
    EXPECT_TRUE(contains(json, R"("unit": "m", "peak": 5, "peak_time_s": 0.2)")) << json;
}

TEST(RunPeaks, PrintoutFlagsOnlyTheEdgePeaks) {
    const std::string out = formatPeaks(findRunPeaks(makeSeries()));
    const auto line = [&out](const std::string& start) {
        const std::size_t at = out.find(start);
        return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
    };
    EXPECT_TRUE(contains(line("belt lap"), "300 N")) << out;
    EXPECT_TRUE(contains(line("belt lap"), "300 ms")) << out;
    EXPECT_TRUE(contains(line("belt lap"), "at the end of the run, still rising")) << out;
    EXPECT_TRUE(contains(line("contact pan.LT"), "40 N")) << out;
    EXPECT_FALSE(contains(line("contact pan.LT"), "still rising")) << out;
    EXPECT_TRUE(contains(out, "contacts zero throughout: pan.RUL")) << out;
    EXPECT_TRUE(contains(line("head (H) displacement"), "5000 mm")) << out;
    EXPECT_TRUE(contains(line("head (H) displacement"), "final 3000 mm (x 3000, y 0, z 0)")) << out;
}

TEST(RunPeaks, NoRowsNoPeaks) {
    TimeSeries s = makeSeries();
    s.rows.clear();
    const RunPeaks p = findRunPeaks(s);
    EXPECT_TRUE(p.belts.empty());
    EXPECT_FALSE(p.head.has_value());
    EXPECT_EQ(formatPeaks(p), "");
}

// Verify a run that does not record segment H (an imported deck's H cards record points) takes
// the head's displacement from its poses (seg.H.x|y|z) when H is simulated, and has none when H
// only stands in its posture.
TEST(RunPeaks, HeadFromThePosesWhenSimulatedButNotRecorded) {
    const TimeSeries full = makeSeries();
    TimeSeries series = full, poses;
    for (TimeSeries* t : {&series, &poses}) t->rows.assign(full.rows.size(), {});
    poses.columns = {"time", "seg.H.x", "seg.H.y", "seg.H.z"};
    series.columns.resize(8);
    for (std::size_t r = 0; r < full.rows.size(); ++r) {
        series.rows[r].assign(full.rows[r].begin(), full.rows[r].begin() + 8);
        poses.rows[r] = {full.rows[r][0], full.rows[r][8], full.rows[r][9], full.rows[r][10]};
    }
    EXPECT_FALSE(findRunPeaks(series).head.has_value());
    EXPECT_FALSE(findRunPeaks(series, poses, {"RUA", "RLA"}).head.has_value());
    const RunPeaks p = findRunPeaks(series, poses, {"LT", "H"});
    ASSERT_TRUE(p.head.has_value());
    EXPECT_DOUBLE_EQ(p.head->peak_m, 5);
    EXPECT_DOUBLE_EQ(p.head->peak_time_s, 0.2);
    EXPECT_DOUBLE_EQ(p.head->final_m, 3);
    const std::string json = makePeaksJson(p).dump(0);
    EXPECT_TRUE(contains(json, R"("quantity": "poses.csv seg.H.x, .y, .z from the first sample")"))
        << json;
}

MetricSpec makeSpec(const std::string& quantity, double scale = 1) {
    MetricSpec m;
    m.name = "m";
    m.quantity = quantity;
    m.scale = scale;
    return m;
}

// Verify the metric's unit follows its quantity's column and its scale.
TEST(MetricUnit, FromTheColumnAndTheScale) {
    EXPECT_EQ(findMetricUnit(makeSpec("segment.H.y", -1000), {}), "mm");
    EXPECT_EQ(findMetricUnit(makeSpec("segment.UT.roll_deg", -1), {}), "deg");
    EXPECT_EQ(findMetricUnit(makeSpec("time"), {}), "s");
    EXPECT_EQ(findMetricUnit(makeSpec("time", 1000), {}), "ms");
    EXPECT_EQ(findMetricUnit(makeSpec("muscle.a_r.force"), {}), "N");
    EXPECT_EQ(findMetricUnit(makeSpec("muscle.a_r.f"), {}), "1");
    EXPECT_EQ(findMetricUnit(makeSpec("joint.RE.muscle_torque"), {}), "N m");
    EXPECT_EQ(findMetricUnit(makeSpec("muscle.a_r.force", 2), {}),
              "0.5 N");  // 2 F: a unit of 0.5 N
    EXPECT_EQ(
        findMetricUnit(makeSpec("both"), {{"both", {"muscle.a_r.force", "muscle.b_r.force"}}}),
        "N");
}

// A forearm falling from horizontal on a strap from the vehicle (slack 0, so its force starts at
// 0): after 8 ms the strap is still stretching, after 30 ms it has bounced (its largest force
// near 11 ms). The first is flagged in the metric, summary.json and the printout; the second
// not.
const std::string kStrapRig = R"(name: strap_rig
body:
  file: )" + std::string(ATB_SOURCE_DIR) +
                              R"(/bodies/gebod_50th_male.yaml
  segments: [RUA, RLA]
  base: RUA
  base_joint: weld
posture:
  segments:
    RLA: {pitch: 90 deg}
loading:
  gravity: [0, 0, 1 g]
environment:
  functions:
    webbing: {table: [[0, 0], [1, 20000]], y_unit: N}
  belts:
    - name: strap
      force: webbing
      points:
        - {segment: vehicle, point: [0.3 m, 0, -0.3 m]}
        - {segment: RLA, point: [0, 0, 0.2 m]}
simulation:
  output_interval: 0.5 ms
metrics:
  - {name: peak_strap_N, quantity: belt.strap.max_force, peak: max}
)";

struct StrapRun {
    Experiment experiment;
    SimulationResult result;
};

StrapRun runStrap(const std::string& duration) {
    const testing::TempFolder folder;
    StrapRun run{io::loadExperimentFile(folder.write("rig.yaml", kStrapRig),
                                        {"simulation.duration=" + duration}),
                 {}};
    run.result = testing::runToTheEnd(run.experiment);
    return run;
}

TEST(RunPeaks, StrapStillRisingAtTheEndIsFlagged) {
    const StrapRun run = runStrap("8 ms");
    ASSERT_EQ(run.result.metrics.size(), 1u);
    EXPECT_EQ(run.result.metrics[0].unit, "N");
    EXPECT_EQ(run.result.metrics[0].peak_place, PeakPlace::LastSample);
    const std::string json = makeSummary(run.experiment, run.result).dump(0);
    EXPECT_TRUE(contains(
        json, R"("peak_at": "last_sample", "peak_note": "at the end of the run, still rising")"))
        << json;
    EXPECT_TRUE(contains(json, R"("quantity": "belt.strap.max_force")")) << json;
    const std::string out = formatRunReport({run.experiment, run.result, ""}, nullptr, {}, "out");
    EXPECT_TRUE(contains(out, "peak_strap_N")) << out;
    EXPECT_TRUE(contains(out, "(at the end of the run, still rising)")) << out;
    EXPECT_TRUE(contains(out.substr(out.find("belt strap")),
                         "8 ms      at the end of the run, still rising"))
        << out;
}

TEST(RunPeaks, StrapPeakInsideTheRunIsNotFlagged) {
    const StrapRun run = runStrap("30 ms");
    const RunPeaks peaks = findRunPeaks(run.result.series);
    ASSERT_EQ(peaks.belts.size(), 1u);
    EXPECT_EQ(peaks.belts[0].place, PeakPlace::Inside);
    EXPECT_GT(peaks.belts[0].time_s, 0.005);
    EXPECT_LT(peaks.belts[0].time_s, 0.025);
    EXPECT_EQ(run.result.metrics[0].peak_place, PeakPlace::Inside);
    const std::string out = formatRunReport({run.experiment, run.result, ""}, nullptr, {}, "out");
    EXPECT_FALSE(contains(out, "still rising")) << out;
}

}  // namespace
}  // namespace atb::sim
