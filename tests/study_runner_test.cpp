// lib/study/study_runner.h: a sweep's summary does not depend on the number of threads, a rerun
// runs only the cases its summary lacks, and a case with a bad value fails alone. Runs are
// shortened to 50 ms of simulated time (the study's set:).

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <filesystem>
#include <string>
#include <vector>

#include "study/atomic_file.h"
#include "study/csv_text.h"
#include "study/rank_group.h"
#include "study/study_loader.h"
#include "study/study_runner.h"
#include "support/temp_folder.h"

namespace atb::study {
namespace {

using atb::testing::TempFolder;

const std::string kEccentric =
    std::string(ATB_SOURCE_DIR) + "/experiments/elbow_eccentric_60lb.yaml";

// 3 x 2 cases of the eccentric study, 50 ms each.
std::string makeGridStudy(const std::string& fmu_values) {
    return "name: grid\nbase: " + kEccentric + R"(
set: {simulation.duration: 0.05 s}
design:
  kind: grid
  factors:
    - {parameter: fmu, values: )" +
           fmu_values + R"(}
    - {parameter: rectim, muscles: group:elbow_flexors, values: [0.02 s, 0.04 s]}
metrics: [peak_force_brachialis_N, peak_force_biceps_long_N]
)";
}

struct SweepRun {
    StudyRunReport report;
    std::vector<std::vector<std::string>> rows;  // summary.csv, header first
    std::string text;
};

SweepRun runSweep(const Study& study, const std::string& output_dir, int threads) {
    static const RankGroup ranks;  // this process alone: the tests are not started by mpirun
    RunOptions options;
    options.output_dir = output_dir;
    options.threads = threads;
    options.show_progress = false;
    SweepRun run{runStudy(study, options, ranks), {}, {}};
    run.text = readTextFile(run.report.folder + "/summary.csv").value_or("");
    run.rows = parseCsv(run.text);
    return run;
}

std::size_t findColumn(const std::vector<std::string>& header, const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
}

// Verify -j 1 and -j 2 give the same summary, byte for byte: metrics written with 17 digits, so
// equal text is equal bits.
TEST(StudyRunner, SummaryIsIdenticalForOneAndTwoThreads) {
    const TempFolder folder;
    const Study study = loadStudyFile(folder.write("grid.yaml", makeGridStudy("[60, 80, 100]")));
    const SweepRun one = runSweep(study, folder.path("j1"), 1);
    const SweepRun two = runSweep(study, folder.path("j2"), 2);
    ASSERT_EQ(one.rows.size(), 7u);
    EXPECT_EQ(one.report.completed, 6);
    EXPECT_EQ(two.report.threads, 2);
    EXPECT_EQ(one.text, two.text);
    const std::size_t peak = findColumn(one.rows[0], "peak_force_brachialis_N");
    ASSERT_LT(peak, one.rows[0].size());
    EXPECT_GT(std::stod(one.rows[6][peak]), std::stod(one.rows[1][peak]));  // FMU 100 > 60 %
}

// Verify a rerun reuses the finished rows and runs only the cases whose rows were removed,
// giving the same summary as the first run.
TEST(StudyRunner, RerunResumesFromTheSummary) {
    const TempFolder folder;
    const Study study = loadStudyFile(folder.write("grid.yaml", makeGridStudy("[60, 80, 100]")));
    const SweepRun first = runSweep(study, folder.path("out"), 2);
    ASSERT_EQ(first.rows.size(), 7u);
    std::string truncated = formatCsvLine(first.rows[0]);
    for (std::size_t i = 1; i < first.rows.size(); ++i)
        if (i != 2 && i != 5) truncated += formatCsvLine(first.rows[i]);
    writeFileAtomically(first.report.folder + "/summary.csv", truncated);

    const SweepRun second = runSweep(study, folder.path("out"), 2);
    EXPECT_EQ(second.report.resumed, 4);
    EXPECT_EQ(second.report.run, 2);
    EXPECT_EQ(second.text, first.text);
    const SweepRun third = runSweep(study, folder.path("out"), 2);
    EXPECT_EQ(third.report.run, 0);
}

// Verify a case whose value makes the experiment invalid is recorded as invalid with the
// loader's message (field and value), and the other cases complete.
TEST(StudyRunner, InvalidCaseFailsAloneWithItsError) {
    const TempFolder folder;
    const Study study = loadStudyFile(folder.write("grid.yaml", makeGridStudy("[150, 80]")));
    const SweepRun run = runSweep(study, folder.path("out"), 2);
    ASSERT_EQ(run.rows.size(), 5u);
    EXPECT_EQ(run.report.invalid, 2);
    EXPECT_EQ(run.report.completed, 2);
    const std::vector<std::string>& header = run.rows[0];
    const std::size_t status = findColumn(header, "status"), error = findColumn(header, "error");
    for (int i : {1, 2}) {
        EXPECT_EQ(run.rows[i][status], "invalid");
        EXPECT_NE(run.rows[i][error].find("muscle_parameters.all.fmu=150"), std::string::npos)
            << run.rows[i][error];
        EXPECT_NE(run.rows[i][error].find("out of range"), std::string::npos) << run.rows[i][error];
        EXPECT_EQ(run.rows[i][findColumn(header, "peak_force_brachialis_N")], "");
    }
    for (int i : {3, 4}) EXPECT_EQ(run.rows[i][status], "completed");
}

// Verify outputs.per_case writes each case's run folder, named after the case.
TEST(StudyRunner, PerCaseOutputsAreRunFolders) {
    const TempFolder folder;
    const Study study = loadStudyFile(
        folder.write("grid.yaml", makeGridStudy("[80]") + "outputs: {per_case: true}\n"));
    const SweepRun run = runSweep(study, folder.path("out"), 2);
    for (const char* id : {"c001", "c002"}) {
        const std::string cases = run.report.folder + "/cases/" + id;
        EXPECT_TRUE(std::filesystem::exists(cases + "/timeseries.csv")) << cases;
        EXPECT_TRUE(std::filesystem::exists(cases + "/summary.json")) << cases;
        EXPECT_TRUE(std::filesystem::exists(cases + "/experiment.resolved.yaml")) << cases;
    }
}

}  // namespace
}  // namespace atb::study
