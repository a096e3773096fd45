#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <unistd.h>

#include "cli_args.h"
#include "commands.h"
#include "compare/comparison_files.h"
#include "compare/comparison_report.h"
#include "compare/run_references.h"
#include "deck/deck_converter.h"
#include "deck/deck_reader.h"
#include "io/experiment_loader.h"
#include "sim/plan_run.h"
#include "sim/run_outputs.h"
#include "sim/run_report.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb run FILE.yaml|DECK.lin [-o DIR] [--set PATH=VALUE ...] [--report-at TIMES]\n"
    "               [--no-plots]\n"
    "\n"
    "Runs the experiment (or an ATB V.3 deck, converted as atb import-deck does; --set needs the\n"
    "imported YAML) and writes DIR/<name>/ with timeseries.csv, summary.json and\n"
    "experiment.resolved.yaml (default DIR: results). If the file declares a control case, it\n"
    "runs too (in parallel), its files go to control/ and summary.json adds the comparisons.\n"
    "The folder appears only when complete; a failed run still writes what it computed, with\n"
    "status \"failed\" in summary.json, and exits 1. summary.json and the printout give each\n"
    "metric with its unit and the report's value, and the peak belt, contact, accelerometer and\n"
    "muscle forces with their times, flagging a peak at the run's first or last sample.\n"
    "\n"
    "  -o DIR             parent folder of the results\n"
    "  --set PATH=VALUE   override one value of the file, e.g. --set simulation.duration='0.2 s'\n"
    "                     or --set muscle_parameters.all.fmu=80 (repeatable; a dimensional\n"
    "                     value names its unit unless the file declares units:)\n"
    "  --no-plots         no plots (DIR/<name>/plots/, atb plot), pictures (pictures/, atb\n"
    "                     draw) and replay page (replay.html, atb replay)\n"
    "A deck's metrics (summary.json, terminal) are the peak H.1 accelerometer resultants (g) and\n"
    "belt forces (N), and at the report times the H.3 displacements from the start (mm) and the\n"
    "H.6 yaw, pitch, roll (deg) relative to the vehicle:\n";

// A one-line progress display on a terminal, nothing otherwise.
sim::ProgressCallback makeProgress(double duration_s) {
    if (!isatty(fileno(stderr))) return {};
    return [duration_s](double t) {
        std::fprintf(stderr, "\r  t = %.3f / %.3f s", t, duration_s);
        if (t >= duration_s) std::fputs("\r\033[K", stderr);
    };
}

// An ATB deck by its extension: .lin, or .ain (refused by the deck reader with its reason).
bool isDeckFile(const std::string& path) {
    if (path.size() <= 4) return false;
    std::string ext = path.substr(path.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".lin" || ext == ".ain";
}

// A deck converted for what the model expresses; what is not converted is said on stderr.
ExperimentPlan loadDeckPlan(const std::string& path, const CliArgs& cli) {
    if (cli.has("--set"))
        throw UsageError("--set needs a YAML experiment: run atb import-deck first");
    const deck::DeckConversion c = deck::convertDeck(
        deck::readDeckFile(path), deck::makeExperimentName(path), parseConversionOptions(cli));
    for (const deck::ConversionNote* n : c.report.getNotes(deck::NoteKind::Unsupported))
        std::fprintf(stderr, "atb run: not converted: %s [%s]\n", n->topic.c_str(),
                     n->describeSources().c_str());
    return ExperimentPlan{c.experiment, std::nullopt, {}, {}};
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
    const CliArgs cli(args, {"-o", "--report-at"}, {"--help", "--no-plots"}, {"--set"});
    if (cli.has("--help")) return std::fputs(kHelp, stdout), std::fputs(kReportAtHelp, stdout), 0;
    if (cli.positionals().size() != 1) throw UsageError("expected one experiment file");
    const std::string& file = cli.positionals()[0];
    if (!isDeckFile(file) && cli.has("--report-at"))
        throw UsageError(
            "--report-at needs an ATB deck (.lin); a YAML experiment lists its own metrics");
    const ExperimentPlan plan = isDeckFile(file)
                                    ? loadDeckPlan(file, cli)
                                    : io::loadExperimentPlan(file, cli.getAll("--set"));
    io::OutputFolder folder(cli.get("-o").value_or("results"), plan.main.name);
    const sim::PlanResult result =
        sim::runPlan(plan, makeProgress(plan.main.simulation.duration_s));
    const sim::PlanOutputs outputs = sim::makePlanOutputs(plan, result);
    const std::vector<compare::ReferenceComparison> rated =
        compare::rateAgainstReferences(plan.references, result.main, file);
    const std::string path =
        sim::writeRunFolder(folder, outputs.main, outputs.getControl(), result.comparisons,
                            compare::makeReferencesSummary(rated));
    std::fputs(
        sim::formatRunReport(outputs.main, outputs.getControl(), result.comparisons, path).c_str(),
        stdout);
    if (folder.hasReplaced())
        std::printf("  (this replaced the earlier result in %s/)\n", path.c_str());
    for (const compare::ReferenceComparison& c : rated) {
        std::fputs(compare::formatComparisonTable(c).c_str(), stdout);
        std::fputs(
            writeComparisonOutputs(c, compare::getDefaultComparisonFolder(path, c.reference_file),
                                   !cli.has("--no-plots"))
                .c_str(),
            stdout);
    }
    if (!cli.has("--no-plots")) {
        writePlotsAfter(path, "run");
        std::fputs(writeRunPictures(path).c_str(), stdout);
    }
    return result.isCompleted() ? 0 : 1;
}

}  // namespace atb::app
