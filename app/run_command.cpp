#include <cstdio>
#include <unistd.h>

#include "cli_args.h"
#include "commands.h"
#include "io/experiment_loader.h"
#include "io/experiment_writer.h"
#include "sim/run_outputs.h"
#include "sim/run_report.h"
#include "sim/simulation.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb run FILE.yaml [-o DIR] [--set PATH=VALUE ...]\n"
    "\n"
    "Runs the experiment and writes DIR/<experiment name>/ with timeseries.csv, summary.json and\n"
    "experiment.resolved.yaml (default DIR: results). The folder appears only when complete; a\n"
    "failed run still writes what it computed, with status \"failed\" in summary.json.\n"
    "\n"
    "  -o DIR             parent folder of the results\n"
    "  --set PATH=VALUE   override one value of the file, e.g. --set simulation.duration='0.2 s'\n"
    "                     or --set muscle_parameters.all.fmu=80 (repeatable)\n";

// A one-line progress display on a terminal, nothing otherwise.
sim::ProgressCallback makeProgress(double duration_s) {
    if (!isatty(fileno(stderr))) return {};
    return [duration_s](double t) {
        std::fprintf(stderr, "\r  t = %.3f / %.3f s", t, duration_s);
        if (t >= duration_s) std::fputs("\r\033[K", stderr);
    };
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
    const CliArgs cli(args, {"-o"}, {"--help"}, {"--set"});
    if (cli.has("--help")) return std::fputs(kHelp, stdout), 0;
    if (cli.positionals().size() != 1) throw UsageError("expected one experiment file");
    const Experiment experiment =
        io::loadExperimentFile(cli.positionals()[0], cli.getAll("--set"));
    const sim::ModelSystem model(experiment);
    const sim::SimulationResult result =
        sim::runSimulation(model, makeProgress(experiment.simulation.duration_s));
    const std::string folder = sim::writeRunFolder(cli.get("-o").value_or("results"), experiment,
                                                   result, io::writeResolvedExperiment(experiment));
    std::fputs(sim::formatRunReport(experiment, result, folder).c_str(), stdout);
    return result.completed ? 0 : 1;
}

}  // namespace atb::app
