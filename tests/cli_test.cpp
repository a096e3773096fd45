// app/: the atb command line, run as a real process: exit codes (0 success, 1 simulation failed,
// 2 bad input or usage), help texts, muscle-eval's JSON, curves' CSV files and run's result folder.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include "support/atb_process.h"
#include "support/temp_folder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kSource = ATB_SOURCE_DIR;
const std::string kIsometric = kSource + "/experiments/elbow_isometric.yaml";

// elbow_isometric.yaml's duration and output interval, and hence its rows (plus the t = 0 row).
constexpr double kIsometricDuration_s = 0.5;
constexpr double kIsometricOutputInterval_s = 0.001;

using atb::testing::CommandResult;
using atb::testing::contains;
using atb::testing::readFile;
using atb::testing::runAtb;
using atb::testing::TempFolder;

// Whether `dir` holds a partial folder of elbow_isometric (".elbow_isometric.partial.XXXXXX").
bool hasPartialFolder(const std::string& dir) {
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().filename().string().rfind(".elbow_isometric.partial", 0) == 0) return true;
    return false;
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The top-level keys and raw values of a one-line JSON object such as muscle-eval prints.
std::vector<std::pair<std::string, std::string>> parseFlatObject(const std::string& json) {
    std::vector<std::pair<std::string, std::string>> out;
    std::size_t i = json.find('{');
    if (i == std::string::npos) return out;
    ++i;
    const auto skipSpace = [&] {
        while (i < json.size() && std::isspace(static_cast<unsigned char>(json[i]))) ++i;
    };
    const auto readString = [&] {
        std::string s;
        for (++i; i < json.size() && json[i] != '"'; ++i) {
            if (json[i] == '\\') ++i;
            s += json[i];
        }
        ++i;
        return s;
    };
    while (true) {
        skipSpace();
        if (i >= json.size() || json[i] != '"') break;
        const std::string key = readString();
        skipSpace();
        if (i >= json.size() || json[i] != ':') break;
        ++i;
        skipSpace();
        const std::size_t start = i;
        int depth = 0;
        for (; i < json.size(); ++i) {
            const char c = json[i];
            if (c == '"') {
                readString();
                --i;
            } else if (c == '[' || c == '{') {
                ++depth;
            } else if (c == ']' || c == '}') {
                if (depth == 0) break;
                --depth;
            } else if (c == ',' && depth == 0) {
                break;
            }
        }
        std::string value = json.substr(start, i - start);
        while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back())))
            value.pop_back();
        out.emplace_back(key, value);
        if (i < json.size() && json[i] == ',') ++i;
    }
    return out;
}

// The value of `key` in muscle-eval's output, as a number; a test failure if absent.
double getNumber(const std::vector<std::pair<std::string, std::string>>& object,
                 const std::string& key) {
    for (const auto& [k, v] : object)
        if (k == key) return std::stod(v);
    ADD_FAILURE() << "no key '" << key << "'";
    return NAN;
}

std::string getRaw(const std::vector<std::pair<std::string, std::string>>& object,
                   const std::string& key) {
    for (const auto& [k, v] : object)
        if (k == key) return v;
    ADD_FAILURE() << "no key '" << key << "'";
    return "";
}

const std::vector<std::string> kReferenceEval = {"muscle-eval", "--ftyp1",  "50",  "--fmu",
                                                 "100",         "--rectim", "0.1", "--del",
                                                 "0",           "--time",   "0.3"};

std::vector<std::string> withArgs(std::vector<std::string> args,
                                  const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// ---- top level ------------------------------------------------------------------------------

// No arguments prints the usage on stderr and exits 2.
TEST(CliTopLevel, NoArgumentsExitsTwo) {
    const CommandResult r = runAtb({});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "usage:"));
}

// --help prints the usage on stdout and exits 0.
TEST(CliTopLevel, HelpExitsZero) {
    const CommandResult r = runAtb({"--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(contains(r.out, "usage:"));
}

// An unknown command exits 2 and names it.
TEST(CliTopLevel, UnknownCommandExitsTwo) {
    const CommandResult r = runAtb({"nonsense"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "unknown command 'nonsense'"));
}

// A misspelt command exits 2 with a did-you-mean.
TEST(CliTopLevel, MisspeltCommandSuggestsTheCommand) {
    const CommandResult r = runAtb({"curvs"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "(did you mean 'curves'?)"));
}

// Every subcommand's --help exits 0 and prints its usage.
TEST(CliTopLevel, EverySubcommandHelpExitsZero) {
    for (const char* command : {"run", "muscle-eval", "curves", "bench"}) {
        SCOPED_TRACE(command);
        const CommandResult r = runAtb({command, "--help"});
        EXPECT_EQ(r.exit_code, 0);
        EXPECT_TRUE(contains(r.out, std::string("usage: atb ") + command));
    }
}

// An unknown option of a subcommand exits 2 and names the option.
TEST(CliTopLevel, UnknownOptionExitsTwo) {
    for (const char* command : {"run", "muscle-eval", "curves", "bench"}) {
        SCOPED_TRACE(command);
        const CommandResult r = runAtb({command, "--no-such-option"});
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_TRUE(contains(r.err, "unknown option '--no-such-option'"));
    }
}

// bench refuses a bad experiment (exit 2, the file named) before it measures anything.
TEST(CliTopLevel, BenchRefusesABadExperimentBeforeMeasuring) {
    const CommandResult r =
        runAtb({"bench", "--experiment", "no_such_experiment.yaml", "--evaluations", "10"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "no_such_experiment.yaml")) << r.err;
    EXPECT_EQ(r.out, "");
}

// ---- muscle-eval ----------------------------------------------------------------------------

// muscle-eval prints exactly one line: one JSON object.
TEST(CliMuscleEval, PrintsOneJsonObject) {
    const CommandResult r = runAtb(kReferenceEval);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 1u) << r.out;
    EXPECT_EQ(lines[0].front(), '{');
    EXPECT_EQ(lines[0].back(), '}');
}

// The object's keys are exactly the documented ones, in the documented order.
TEST(CliMuscleEval, KeysInDocumentedOrder) {
    const CommandResult r = runAtb(kReferenceEval);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> keys;
    for (const auto& [key, value] : parseFlatObject(r.out)) keys.push_back(key);
    const std::vector<std::string> expected{
        "n",    "t_c", "m", "strain_rate_max", "v",       "f_q", "f_l", "f_v", "f_pe",
        "f_de", "u",   "f", "force",           "warnings"};
    EXPECT_EQ(keys, expected) << r.out;
}

// Full recruitment at 0.3 s gives the reference values of the closed form.
TEST(CliMuscleEval, ReferenceValues) {
    const CommandResult r = runAtb(kReferenceEval);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto object = parseFlatObject(r.out);
    EXPECT_EQ(getNumber(object, "n"), 1.0);
    EXPECT_NEAR(getNumber(object, "t_c"), 0.023996, 1e-6);
    EXPECT_NEAR(getNumber(object, "f_q"), 0.987875, 1e-6);
    EXPECT_NEAR(getNumber(object, "f"), 0.993799, 1e-6);
    EXPECT_EQ(getRaw(object, "warnings"), "[]");
}

// --fscale scales force (= f x fscale) and nothing else.
TEST(CliMuscleEval, FscaleScalesForce) {
    const CommandResult r = runAtb(withArgs(kReferenceEval, {"--fscale", "200"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto object = parseFlatObject(r.out);
    const double f = getNumber(object, "f");
    EXPECT_NEAR(getNumber(object, "force"), 200 * f, 1e-9 * 200);
}

// A RECTIM below the ballistic limit is raised, with a warning naming RECTIM.
TEST(CliMuscleEval, ShortRectimWarns) {
    std::vector<std::string> args = kReferenceEval;
    args[6] = "0.05";  // --rectim's value
    const CommandResult r = runAtb(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string warnings = getRaw(parseFlatObject(r.out), "warnings");
    EXPECT_TRUE(contains(warnings, "RECTIM"));
}

// The ATB 1989 variant has its own contraction time.
TEST(CliMuscleEval, Atb1989VariantContractionTime) {
    const CommandResult r = runAtb(withArgs(kReferenceEval, {"--variant", "atb1989"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NEAR(getNumber(parseFlatObject(r.out), "t_c"), 0.082952, 1e-6);
}

// FMU above 100 % is bad input: exit 2, nothing on stdout.
TEST(CliMuscleEval, FmuAbove100ExitsTwo) {
    std::vector<std::string> args = kReferenceEval;
    args[4] = "150";  // --fmu's value
    const CommandResult r = runAtb(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "150"));
    EXPECT_EQ(r.out, "");
}

// A number option given text is bad usage: exit 2, naming the option and the text.
TEST(CliMuscleEval, TextForNumberExitsTwo) {
    std::vector<std::string> args = kReferenceEval;
    args[10] = "abc";  // --time's value
    const CommandResult r = runAtb(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "--time"));
    EXPECT_TRUE(contains(r.err, "'abc'"));
}

// ---- curves ---------------------------------------------------------------------------------

// curves writes one CSV per figure: a '#' title line, a header line, then more than 10 rows.
TEST(CliCurves, WritesFigureCsvFiles) {
    const TempFolder folder;
    const CommandResult r = runAtb({"curves", "-o", folder.path("curves")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* figure :
         {"fig05_", "fig06_", "fig07_", "fig08_", "fig09_", "fig10_", "fig12_"}) {
        SCOPED_TRACE(figure);
        std::string found;
        for (const fs::directory_entry& e : fs::directory_iterator(folder.path("curves"))) {
            const std::string name = e.path().filename().string();
            if (name.rfind(figure, 0) == 0 && e.path().extension() == ".csv")
                found = e.path().string();
        }
        ASSERT_FALSE(found.empty()) << "no " << figure << "*.csv";
        const std::vector<std::string> lines = splitLines(readFile(found));
        ASSERT_GT(lines.size(), 12u) << "expected a title, a header and more than 10 rows";
        EXPECT_EQ(lines[0].rfind("# ", 0), 0u) << lines[0];
        EXPECT_NE(lines[1].find(','), std::string::npos) << lines[1];
        EXPECT_NE(lines[1].front(), '#');
    }
}

// curves without -o is bad usage.
TEST(CliCurves, MissingOutputFolderExitsTwo) { EXPECT_EQ(runAtb({"curves"}).exit_code, 2); }

// ---- run ------------------------------------------------------------------------------------

// One completed run of elbow_isometric into a temporary folder, shared by the tests below.
class CliRun : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_folder = new TempFolder;
        s_result = new CommandResult(runAtb({"run", kIsometric, "-o", s_folder->path("out")}));
    }
    static void TearDownTestSuite() {
        delete s_result;
        delete s_folder;
        s_result = nullptr;
        s_folder = nullptr;
    }
    static std::string resultPath(const std::string& file) {
        return s_folder->path("out") + "/elbow_isometric/" + file;
    }

    static TempFolder* s_folder;
    static CommandResult* s_result;
};

TempFolder* CliRun::s_folder = nullptr;
CommandResult* CliRun::s_result = nullptr;

const std::vector<std::string> kMuscleIds = {"biceps_brachii_short_head_r",
                                             "biceps_brachii_long_head_r", "brachialis_r",
                                             "brachioradialis_r"};
const std::vector<std::string> kMuscleColumns = {
    "force", "length", "strain", "strain_rate", "recruitment", "activation",
    "f_l",   "f_v",    "f_pe",   "f_de",        "latched"};

// A completed run exits 0.
TEST_F(CliRun, ExitsZero) { EXPECT_EQ(s_result->exit_code, 0) << s_result->err; }

// The result folder holds the three result files, and no partial folder is left behind.
TEST_F(CliRun, WritesResultFolderAndNoPartial) {
    for (const char* file : {"timeseries.csv", "summary.json", "experiment.resolved.yaml"})
        EXPECT_TRUE(fs::is_regular_file(resultPath(file))) << file;
    EXPECT_FALSE(hasPartialFolder(s_folder->path("out")));
}

// timeseries.csv's header starts with time and has every documented column of every muscle.
TEST_F(CliRun, TimeseriesHasDocumentedMuscleColumns) {
    const std::vector<std::string> lines = splitLines(readFile(resultPath("timeseries.csv")));
    ASSERT_FALSE(lines.empty());
    const std::string header = "," + lines[0] + ",";
    EXPECT_EQ(lines[0].rfind("time,", 0), 0u);
    EXPECT_TRUE(contains(header, ",muscle.brachialis_r.force,"));
    for (const std::string& id : kMuscleIds)
        for (const std::string& column : kMuscleColumns)
            EXPECT_TRUE(contains(header, ",muscle." + id + "." + column + ","));
}

// timeseries.csv has one row per output interval plus the initial row.
TEST_F(CliRun, TimeseriesRowCount) {
    const std::vector<std::string> lines = splitLines(readFile(resultPath("timeseries.csv")));
    const long rows = std::lround(kIsometricDuration_s / kIsometricOutputInterval_s) + 1;
    EXPECT_EQ(static_cast<long>(lines.size()) - 1, rows);
}

// summary.json reports a completed run and every metric of the experiment.
TEST_F(CliRun, SummaryHasStatusAndMetrics) {
    const std::string summary = readFile(resultPath("summary.json"));
    EXPECT_TRUE(contains(summary, "\"status\": \"completed\""));
    for (const char* metric : {"elbow_flexion_torque_Nm", "biceps_brachialis_force_N",
                               "flexor_force_N", "time_to_90pct_force_s"})
        EXPECT_TRUE(contains(summary, std::string("\"") + metric + "\""));
}

// The resolved experiment re-runs as is and reproduces timeseries.csv byte for byte.
TEST_F(CliRun, ResolvedExperimentReproducesTimeseries) {
    const TempFolder again;
    const CommandResult r =
        runAtb({"run", resultPath("experiment.resolved.yaml"), "-o", again.path("out")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string first = readFile(resultPath("timeseries.csv"));
    const std::string second = readFile(again.path("out") + "/elbow_isometric/timeseries.csv");
    ASSERT_FALSE(first.empty());
    EXPECT_TRUE(first == second) << "timeseries.csv differs in the resolved re-run";
}

// --set simulation.duration shortens the run to its new duration.
TEST(CliRunOptions, SetDurationShortensRun) {
    const TempFolder folder;
    const CommandResult r =
        runAtb({"run", kIsometric, "-o", folder.path("out"), "--set", "simulation.duration=0.1 s"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> lines =
        splitLines(readFile(folder.path("out") + "/elbow_isometric/timeseries.csv"));
    EXPECT_EQ(static_cast<long>(lines.size()) - 1,
              std::lround(0.1 / kIsometricOutputInterval_s) + 1);
}

// A bad --set value exits 2, names the assignment, and writes no result folder.
TEST(CliRunOptions, BadSetExitsTwoNamingTheAssignment) {
    const TempFolder folder;
    const CommandResult r =
        runAtb({"run", kIsometric, "-o", folder.path("out"), "--set", "simulation.duration=abc"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "--set simulation.duration=abc"));
    EXPECT_FALSE(fs::exists(folder.path("out") + "/elbow_isometric"));
}

// A missing experiment file exits 2 and names the file.
TEST(CliRunOptions, MissingFileExitsTwo) {
    const TempFolder folder;
    const std::string missing = folder.path("no_such_experiment.yaml");
    const CommandResult r = runAtb({"run", missing, "-o", folder.path("out")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, missing));
}

// run without an experiment file is bad usage.
TEST(CliRunOptions, NoExperimentExitsTwo) { EXPECT_EQ(runAtb({"run"}).exit_code, 2); }

// A run that fails exits 1 and still writes its folder: summary.json with status "failed" and
// the error, and timeseries.csv with the rows computed before the failure. A wall-clock budget of
// 1 ns is used up at the first check, before the first output time, so the only row is the
// initial one. (Gravity of 1e300 g, which once made Simbody fail, is now an input error.)
TEST(CliRunOptions, FailedIntegrationExitsOneAndWritesResults) {
    const TempFolder folder;
    const CommandResult r = runAtb(
        {"run", kIsometric, "-o", folder.path("out"), "--set", "simulation.max_wall_time=1e-9 s"});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    const std::string dir = folder.path("out") + "/elbow_isometric/";
    const std::string summary = readFile(dir + "summary.json");
    EXPECT_TRUE(contains(summary, "\"status\": \"failed\""));
    EXPECT_TRUE(contains(summary, "\"error\": \""));
    const std::vector<std::string> lines = splitLines(readFile(dir + "timeseries.csv"));
    ASSERT_EQ(lines.size(), 2u) << "expected the header and the t = 0 row";
    EXPECT_EQ(lines[0].rfind("time,", 0), 0u);
    EXPECT_EQ(lines[1].rfind("0,", 0), 0u);
    EXPECT_FALSE(hasPartialFolder(folder.path("out")));
}

}  // namespace
