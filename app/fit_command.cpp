#include <cstdio>
#include <optional>

#include "commands.h"
#include "fit/fit_loader.h"
#include "fit/fit_runner.h"
#include "fit/fit_summary.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb fit FIT.yaml [-o DIR] [-j N] [--set PATH=VALUE ...] [--fresh] [--quiet]\n"
    "               [--no-plots]\n"
    "\n"
    "Identifies free parameters of an experiment (any --set path, or a muscle parameter per\n"
    "muscle, group or region, with bounds and a start) against targets: weighted squared\n"
    "distances of metrics and comparisons, optionally of a time-series column to a target curve\n"
    "or corridor (CSV). NLopt's global search (crs2, isres, mlsl_lds) then its local one\n"
    "(bobyqa, sbplx), with evaluation budgets and a seed; a failed run counts as the penalty.\n"
    "Writes DIR/<fit>/history.csv (every evaluation), best.yaml (the best point as an experiment\n"
    "file) and summary.json. Running the same command again reuses the history's evaluations.\n"
    "The points of a method that do not depend on values (CRS2's and ISRES's first population,\n"
    "BOBYQA's first 2n+1) run in parallel; the result does not depend on -j. docs/fitting.md\n"
    "describes the file and the outputs. Exit code 1 if the best point is a failed run.\n"
    "\n"
    "  -o DIR             parent folder of the results (default results)\n"
    "  -j N               worker threads (default: the machine's cores)\n"
    "  --set PATH=VALUE   override a value of the base experiment for every evaluation; a path\n"
    "                     starting with parameters, targets, curve or optimizer changes the fit\n"
    "                     file itself (repeatable)\n"
    "  --fresh            ignore an earlier history.csv and run every evaluation\n"
    "  --quiet            no line per evaluation\n"
    "  --no-plots         do not plot the history into DIR/<fit>/plots/ (see atb plot --help)\n";

}  // namespace

int fitCommand(const std::vector<std::string>& args) {
    const std::optional<study::StudyCommandOptions> options = parseStudyCommandOptions(args, "fit");
    if (!options) return std::fputs(kHelp, stdout), 0;
    const fit::FitProblem problem = fit::loadFitFile(options->study_file, options->overrides);
    const fit::FitOptions fitOptions{options->run.output_dir, options->run.threads,
                                     options->run.fresh, options->run.show_progress};
    const fit::FitReport report = fit::runFit(problem, fitOptions);
    std::fputs(fit::formatFitReport(problem, report).c_str(), stdout);
    if (options->after_report) options->after_report(report.folder);
    return report.best.objective.penalised ? 1 : 0;
}

}  // namespace atb::app
