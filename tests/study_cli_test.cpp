// app/sweep_command.cpp, sensitivity_command.cpp: the study commands' help, usage errors and exit
// codes, run as real processes (0 all cases completed, 1 some case failed, 2 bad input or usage).

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "study/atomic_file.h"
#include "support/temp_folder.h"

namespace {

using atb::testing::TempFolder;

const std::string kEccentric =
    std::string(ATB_SOURCE_DIR) + "/experiments/elbow_eccentric_60lb.yaml";

struct Outcome {
    int exit_code = -1;
    std::string output;  // stdout and stderr
};

Outcome runAtb(const TempFolder& folder, const std::string& arguments) {
    const std::string log = folder.path("log.txt");
    const int status = std::system(
        (std::string(ATB_EXECUTABLE) + " " + arguments + " > " + log + " 2>&1").c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
            atb::study::readTextFile(log).value_or("")};
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Verify both commands print their usage for --help and exit 0.
TEST(StudyCli, HelpExitsZero) {
    const TempFolder folder;
    for (const char* command : {"sweep", "sensitivity"}) {
        const Outcome r = runAtb(folder, std::string(command) + " --help");
        EXPECT_EQ(r.exit_code, 0) << command;
        EXPECT_TRUE(contains(r.output, std::string("usage: atb ") + command)) << r.output;
    }
}

// Verify bad usage and bad study files exit 2 with the reason.
TEST(StudyCli, BadInputExitsTwo) {
    const TempFolder folder;
    EXPECT_EQ(runAtb(folder, "sweep").exit_code, 2);
    const std::string grid = folder.write(
        "grid.yaml", "base: " + kEccentric +
                         "\ndesign: {kind: grid, factors: [{parameter: fmu, values: [80]}]}\n");
    const Outcome jobs = runAtb(folder, "sweep " + grid + " -j 0");
    EXPECT_EQ(jobs.exit_code, 2);
    EXPECT_TRUE(contains(jobs.output, "-j expects a whole number")) << jobs.output;
    const Outcome kind = runAtb(folder, "sensitivity " + grid);
    EXPECT_EQ(kind.exit_code, 2);
    EXPECT_TRUE(contains(kind.output, "not a sensitivity study")) << kind.output;
    const std::string typo = folder.write("typo.yaml", "base: " + kEccentric + "\ndesing: {}\n");
    const Outcome key = runAtb(folder, "sweep " + typo);
    EXPECT_EQ(key.exit_code, 2);
    EXPECT_TRUE(contains(key.output, "typo.yaml:2:")) << key.output;
    EXPECT_TRUE(contains(key.output, "did you mean 'design'")) << key.output;
}

// Verify a sweep with an invalid case writes its summary and exits 1, and one without exits 0.
TEST(StudyCli, FailedCaseExitsOne) {
    const TempFolder folder;
    const std::string grid = folder.write("grid.yaml", "base: " + kEccentric + R"(
set: {simulation.duration: 0.02 s}
design: {kind: grid, factors: [{parameter: fmu, values: [80, 120]}]}
)");
    const Outcome failed = runAtb(folder, "sweep " + grid + " --quiet -o " + folder.path("out"));
    EXPECT_EQ(failed.exit_code, 1) << failed.output;
    EXPECT_TRUE(contains(failed.output, "1 completed, 0 failed, 1 invalid")) << failed.output;
    EXPECT_TRUE(atb::study::readTextFile(folder.path("out/grid/summary.csv")));
    const std::string valid = folder.write("valid.yaml", "base: " + kEccentric + R"(
set: {simulation.duration: 0.02 s}
design: {kind: grid, factors: [{parameter: fmu, values: [80, 90]}]}
)");
    EXPECT_EQ(runAtb(folder, "sweep " + valid + " --quiet -o " + folder.path("out")).exit_code, 0);
    const std::string one = folder.write("one.yaml", "base: " + kEccentric + R"(
set: {simulation.duration: 0.02 s}
design: {kind: grid, factors: [{parameter: fmu, values: [80]}]}
)");
    const Outcome single = runAtb(folder, "sweep " + one + " --quiet -o " + folder.path("out"));
    EXPECT_TRUE(contains(single.output, "one: 1 case: 1 completed")) << single.output;
    EXPECT_TRUE(contains(single.output, "  1 case run (0 from an earlier run)")) << single.output;
}

}  // namespace
