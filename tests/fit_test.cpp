// atb fit (lib/fit): the curve distance and objective by hand, a parameter recovery from a
// synthetic target, bounds, penalised failures, resuming and independence of -j.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fit/fit_loader.h"
#include "fit/fit_runner.h"
#include "fit/objective.h"
#include "fit/target_curve.h"
#include "io/experiment_loader.h"
#include "model/input_error.h"
#include "sim/model_system.h"
#include "sim/simulation.h"
#include "study/atomic_file.h"
#include "support/temp_folder.h"

namespace atb {
namespace {

const std::string kElbow = std::string(ATB_SOURCE_DIR) + "/experiments/elbow_isometric.yaml";
// The isometric elbow, muscles at rest at t = 0, shortened to 0.2 s (about 0.02 s of wall time a
// run): with FMU 63 % and DEL 40 ms the force has reached its plateau by 0.11 s.
const std::vector<std::string> kShortElbow{"simulation.duration=0.2 s"};

fit::CurveTarget makeCorridor() {
    fit::CurveTarget c;
    c.time_s = {0.0, 1.0, 2.0};
    c.lower = {0.0, 1.0, 0.0};
    c.upper = {1.0, 1.0, 0.5};
    return c;
}

TEST(FitCurveDistance, CorridorCountsOnlyWhatLiesOutside) {
    // The run: v(t) = 2 t on 0..2, interpolated at the target times: 0, 2, 4.
    // Outside the corridor: 0 at t = 0, 2 - 1 = 1 at t = 1, 4 - 0.5 = 3.5 at t = 2.
    const double d = fit::calcCurveDistance(makeCorridor(), {0.0, 0.5, 2.0}, {0.0, 1.0, 4.0});
    EXPECT_DOUBLE_EQ(d, (0.0 + 1.0 + 3.5 * 3.5) / 3.0);
}

TEST(FitCurveDistance, IsNanWhenTheRunEndsBeforeTheTarget) {
    EXPECT_TRUE(std::isnan(fit::calcCurveDistance(makeCorridor(), {0.0, 1.5}, {0.0, 1.0})));
}

TEST(FitObjective, SumsWeightedSquaresAndPenalisesFailures) {
    fit::FitProblem p;
    p.targets = {{"a", 20, 1}, {"b", 40, 0.25}};
    p.optimizer.penalty = 1e6;
    study::CaseResult r;
    r.status = study::CaseStatus::Completed;
    r.metrics = {17, 30};
    const fit::ObjectiveValue v = fit::calcObjective(p, r);
    EXPECT_DOUBLE_EQ(v.terms[0], 9);
    EXPECT_DOUBLE_EQ(v.terms[1], 25);
    EXPECT_DOUBLE_EQ(v.value, 34);
    EXPECT_FALSE(v.penalised);
    r.metrics[1] = std::nan("");  // a metric not reached
    EXPECT_EQ(fit::calcObjective(p, r).value, 1e6);
    r.metrics[1] = 30;
    r.status = study::CaseStatus::Failed;
    EXPECT_TRUE(fit::calcObjective(p, r).penalised);
}

// The brachialis force of the short isometric elbow run with these overrides, as a target CSV.
std::string writeForceCurve(const testing::TempFolder& tmp, const std::vector<std::string>& set) {
    std::vector<std::string> overrides = kShortElbow;
    overrides.insert(overrides.end(), set.begin(), set.end());
    const sim::ModelSystem model(io::loadExperimentFile(kElbow, overrides));
    const sim::SimulationResult r = sim::runSimulation(model);
    EXPECT_TRUE(r.completed);
    const int t = r.series.findColumn("time");
    const int f = r.series.findColumn("muscle.brachialis_r.force");
    std::ostringstream csv;
    csv.precision(17);
    csv << "time,value\n";
    for (const std::vector<double>& row : r.series.rows) csv << row[t] << "," << row[f] << "\n";
    return tmp.write("target.csv", csv.str());
}

std::string makeRecoveryFit(const std::string& optimizer) {
    return "name: recover\n"
           "base: " +
           kElbow +
           "\n"
           "set: {simulation.duration: 0.2 s}\n"
           "parameters:\n"
           "  - {parameter: fmu, muscles: all, min: 30, max: 100, start: 85}\n"
           "  - {parameter: del, muscles: all, min: 0 s, max: 0.1 s, start: 0.01 s}\n"
           "curve: {quantity: muscle.brachialis_r.force, file: target.csv}\n"
           "optimizer: " +
           optimizer + "\n";
}

fit::FitOptions makeOptions(const testing::TempFolder& tmp, int threads) {
    return fit::FitOptions{tmp.path("out"), threads, false, false};
}

TEST(FitRun, RecoversFmuAndDelFromASyntheticTargetWithinBounds) {
    const testing::TempFolder tmp;
    writeForceCurve(tmp, {"muscle_parameters.all.fmu=63", "muscle_parameters.all.del=0.04 s"});
    const fit::FitProblem problem = fit::loadFitFile(tmp.write(
        "fit.yaml", makeRecoveryFit("{global: crs2, global_evaluations: 20, local: bobyqa, "
                                    "local_evaluations: 80, seed: 3, x_tolerance: 1e-7}")));
    const fit::FitReport report = fit::runFit(problem, makeOptions(tmp, 1));
    EXPECT_NEAR(report.best.x[0], 63, 0.01 * 63);
    EXPECT_NEAR(report.best.x[1], 0.04, 0.01 * 0.04);
    EXPECT_LT(report.best.objective.value, 1.0);  // N^2, against forces of hundreds of N
    EXPECT_LE(report.evaluations, 100);
    for (const fit::PhaseResult& p : report.phases) EXPECT_GT(p.requests, 0);
    const std::optional<std::string> history = study::readTextFile(report.folder + "/history.csv");
    ASSERT_TRUE(history);
    const std::optional<std::vector<fit::Evaluation>> rows = fit::parseHistory(problem, *history);
    ASSERT_TRUE(rows);
    EXPECT_EQ(static_cast<int>(rows->size()), report.evaluations);
    for (const fit::Evaluation& e : *rows)
        for (std::size_t i = 0; i < e.x.size(); ++i) {
            EXPECT_GE(e.x[i], problem.parameters[i].factor.min);
            EXPECT_LE(e.x[i], problem.parameters[i].factor.max);
        }
    // The best point as an experiment file that loads and names the fitted values.
    const std::optional<std::string> best = study::readTextFile(report.folder + "/best.yaml");
    ASSERT_TRUE(best);
    EXPECT_NE(best->find("muscle_parameters.all.fmu="), std::string::npos);
    EXPECT_NO_THROW(io::loadExperimentFile(report.folder + "/best.yaml"));
}

TEST(FitRun, SameHistoryOnTwoThreadsAndOnResumeWithoutRunningAgain) {
    const testing::TempFolder tmp;
    writeForceCurve(tmp, {"muscle_parameters.all.fmu=63", "muscle_parameters.all.del=0.04 s"});
    const std::string file = tmp.write(
        "fit.yaml", makeRecoveryFit("{global: crs2, global_evaluations: 14, local: bobyqa, "
                                    "local_evaluations: 8, seed: 5}"));
    const fit::FitProblem problem = fit::loadFitFile(file);
    const fit::FitReport one = fit::runFit(problem, makeOptions(tmp, 1));
    const std::string historyOne = *study::readTextFile(one.folder + "/history.csv");
    fit::FitOptions two = makeOptions(tmp, 2);
    two.fresh = true;
    const fit::FitReport parallel = fit::runFit(problem, two);
    EXPECT_GT(parallel.phases[0].run_ahead, 1);  // CRS2's first population ran on the threads
    EXPECT_EQ(*study::readTextFile(one.folder + "/history.csv"), historyOne);
    // On two threads, so that the run-ahead passes too must find every point known.
    const fit::FitReport resumed = fit::runFit(problem, makeOptions(tmp, 2));
    EXPECT_EQ(resumed.run, 0);
    for (const fit::PhaseResult& p : resumed.phases) EXPECT_EQ(p.run_ahead, 0);
    EXPECT_EQ(resumed.evaluations, one.evaluations);
    EXPECT_EQ(*study::readTextFile(one.folder + "/history.csv"), historyOne);
}

TEST(FitRun, InvalidEvaluationIsPenalisedAndLoggedAndTheFitGoesOn) {
    const testing::TempFolder tmp;
    // RECTIM must be > 0: the start and any point at or below zero make a bad experiment; the
    // local search's first steps (0.2 of the range, 0.08 s) reach valid values.
    const std::string file = tmp.write(
        "fit.yaml",
        "name: penalised\nbase: " + kElbow +
            "\n"
            "set: {simulation.duration: 0.1 s}\n"
            "parameters:\n"
            "  - {parameter: rectim, muscles: all, min: -0.1 s, max: 0.3 s, start: -0.05 s}\n"
            "targets: [{metric: flexor_force_N, value: 500}]\n"
            "set_unused: 1\n");
    EXPECT_THROW(fit::loadFitFile(file), InputError);  // unknown key
    const std::string good = tmp.write(
        "fit2.yaml",
        "name: penalised\nbase: " + kElbow +
            "\n"
            "set: {simulation.duration: 0.5 s}\n"
            "parameters:\n"
            "  - {parameter: rectim, muscles: all, min: -0.1 s, max: 0.3 s, start: -0.01 s}\n"
            "targets: [{metric: flexor_force_N, value: 500}]\n"
            "optimizer: {global: none, local: bobyqa, local_evaluations: 6, local_step: 0.2,"
            " penalty: 1e9}\n");
    const fit::FitProblem problem = fit::loadFitFile(good);
    const fit::FitReport report = fit::runFit(problem, makeOptions(tmp, 1));
    const std::vector<fit::Evaluation> rows =
        *fit::parseHistory(problem, *study::readTextFile(report.folder + "/history.csv"));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0].result.status, study::CaseStatus::Invalid);
    EXPECT_NE(rows[0].result.error.find("RECTIM"), std::string::npos);
    EXPECT_EQ(rows[0].objective.value, 1e9);
    EXPECT_GT(report.penalised, 0);
    EXPECT_FALSE(report.best.objective.penalised);
    EXPECT_GT(report.best.x[0], 0);
}

TEST(FitLoader, RejectsAStartOutsideTheBoundsAndAnUnknownMetric) {
    const testing::TempFolder tmp;
    const std::string head = "base: " + kElbow + "\nparameters:\n";
    try {
        fit::loadFitFile(
            tmp.write("a.yaml", head + "  - {parameter: fmu, min: 30, max: 100, start: 120}\n"
                                       "targets: [{metric: flexor_force_N, value: 1}]\n"));
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("a.yaml:3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("start"), std::string::npos) << e.what();
    }
    try {
        fit::loadFitFile(
            tmp.write("b.yaml", head + "  - {parameter: fmu, min: 30, max: 100, start: 50}\n"
                                       "targets: [{metric: flexor_forse_N, value: 1}]\n"));
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("flexor_force_N"), std::string::npos) << e.what();
    }
}

// Verify a mistyped optimizer method is named with the one meant and the known ones, and a fit
// with nothing to aim at names both keys that would give it an aim.
TEST(FitLoader, NamesUnknownMethodsAndAMissingAim) {
    const testing::TempFolder tmp;
    const std::string head =
        "base: " + kElbow + "\nparameters:\n  - {parameter: fmu, min: 30, max: 100, start: 50}\n";
    const auto loadError = [&](const std::string& rest) {
        try {
            fit::loadFitFile(tmp.write("c.yaml", head + rest));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string aim = "targets: [{metric: flexor_force_N, value: 1}]\n";
    const std::string global = loadError(aim + "optimizer: {global: crs}\n");
    EXPECT_NE(global.find("c.yaml:5"), std::string::npos) << global;
    EXPECT_NE(global.find("'crs': unknown global method"), std::string::npos) << global;
    EXPECT_NE(global.find("known: crs2, isres, mlsl_lds, none"), std::string::npos) << global;
    EXPECT_NE(global.find("(did you mean 'crs2'?)"), std::string::npos) << global;
    const std::string local = loadError(aim + "optimizer: {local: sbplex}\n");
    EXPECT_NE(local.find("did you mean 'sbplx'?"), std::string::npos) << local;
    EXPECT_NE(loadError("").find("a fit needs 'targets' or a 'curve' to aim at"),
              std::string::npos);
}

}  // namespace
}  // namespace atb
