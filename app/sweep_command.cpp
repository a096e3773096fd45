#include <cmath>
#include <cstdio>
#include <optional>

#include "cli_args.h"
#include "commands.h"
#include "study/study_command.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb sweep STUDY.yaml [-o DIR] [-j N] [--set PATH=VALUE ...] [--fresh] [--quiet]\n"
    "                 [--no-plots]\n"
    "\n"
    "Runs every case of a study (a grid, latin_hypercube or random design over values of its\n"
    "base experiment, an ablation of its muscle groups or muscles, or an origin/insertion\n"
    "sensitivity study) and writes DIR/<study>/summary.csv: one row per case with its varied\n"
    "values (plain numbers in SI, angles in deg, the unit in the column's name: fmu_all_percent,\n"
    "del_all_s), status (completed, failed, invalid), error and metrics. An ablation also prints\n"
    "and writes ablation.csv: each unit's effect on every metric against the full set and the\n"
    "control.\n"
    "The summary is rewritten atomically as cases finish; running the same command again runs\n"
    "only the cases it does not hold. Results do not depend on -j or the number of MPI ranks.\n"
    "With MPI (built with -DATB_WITH_MPI=ON): mpirun -n 4 atb sweep STUDY.yaml.\n"
    "Exit code 1 if any case failed or was invalid.\n"
    "\n"
    "  -o DIR             parent folder of the results (default results)\n"
    "  -j N               worker threads per process (default: the machine's cores, shared\n"
    "                     between the MPI ranks on it)\n"
    "  --set PATH=VALUE   override a value of the base experiment for every case; a path\n"
    "                     starting with design or sensitivity changes the study itself,\n"
    "                     e.g. --set 'design.factors[0].values=[100]' (repeatable)\n"
    "  --fresh            ignore an earlier summary.csv and run every case\n"
    "  --quiet            no progress display or per-case log\n"
    "  --no-plots         do not plot the results into DIR/<study>/plots/ (see atb plot --help)\n";

}  // namespace

std::optional<study::StudyCommandOptions> parseStudyCommandOptions(
    const std::vector<std::string>& args, const char* command) {
    const CliArgs cli(args, {"-o", "-j"}, {"--help", "--fresh", "--quiet", "--no-plots"},
                      {"--set"});
    if (cli.has("--help")) return std::nullopt;
    if (cli.positionals().size() != 1) throw UsageError("expected one study file");
    study::StudyCommandOptions options{cli.positionals()[0], cli.getAll("--set"), {}, {}};
    options.run.output_dir = cli.get("-o").value_or("results");
    const double threads = cli.getNumber("-j", 0);
    if (cli.has("-j") && (threads < 1 || threads != std::floor(threads) || threads > 4096))
        throw UsageError("-j expects a whole number of threads >= 1, got '" + *cli.get("-j") + "'");
    options.run.threads = static_cast<int>(threads);
    options.run.fresh = cli.has("--fresh");
    options.run.show_progress = !cli.has("--quiet");
    if (!cli.has("--no-plots"))
        options.after_report = [command](const std::string& folder) {
            writePlotsAfter(folder, command);
        };
    return options;
}

int sweepCommand(const std::vector<std::string>& args) {
    const std::optional<study::StudyCommandOptions> options =
        parseStudyCommandOptions(args, "sweep");
    if (!options) return std::fputs(kHelp, stdout), 0;
    return study::runStudyCommand(*options, study::StudyCommandKind::Sweep);
}

}  // namespace atb::app
