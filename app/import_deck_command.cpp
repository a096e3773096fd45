#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "deck/deck_converter.h"
#include "deck/deck_reader.h"
#include "deck/deck_yaml_writer.h"
#include "io/replaceable_file.h"
#include "io/folder_name.h"
#include "io/output_location.h"
#include "io/quantity.h"
#include "model/input_error.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb import-deck DECK.lin [-o DIR] [--report-at TIMES]\n"
    "\n"
    "Reads an ATB V.3 input deck in the list-directed .lin form "
    "(the ATB V.3 input deck format,\n"
    "with Freivalds's F.8 muscle cards) and writes DIR/<deck name>.yaml (default DIR: .), an\n"
    "experiment that 'atb run' accepts. Its header lists what was converted exactly, what was\n"
    "approximated and how, and what the project cannot express yet; each item carries the "
    "deck\n"
    "card and line it came from as a comment.\n"
    "\n"
    "  -o DIR             folder for the YAML file (created if missing)\n";

// "1 belt", "4 belts".
std::string count(std::size_t n, const std::string& thing) {
    return std::to_string(n) + " " + thing + (n == 1 ? "" : "s");
}

void printSummary(const deck::DeckConversion& c, const std::string& path) {
    const Experiment& e = c.experiment;
    std::printf("wrote %s: %s, %s, %s, %s, %s, %s, %s\n", path.c_str(),
                count(e.body.segments.size(), "segment").c_str(),
                count(e.body.joints.size(), "joint").c_str(),
                count(e.environment.planes.size(), "plane").c_str(),
                count(e.environment.contacts.size(), "contact").c_str(),
                count(e.environment.belts.size(), "belt").c_str(),
                count(e.musculature.muscles.size(), "muscle").c_str(),
                count(e.metrics.size(), "metric").c_str());
    const std::vector<const deck::ConversionNote*> unsupported =
        c.report.getNotes(deck::NoteKind::Unsupported);
    std::printf("  %zu notes exact, %zu approximated; ",
                c.report.getNotes(deck::NoteKind::Exact).size(),
                c.report.getNotes(deck::NoteKind::Approximated).size());
    if (unsupported.empty()) {
        std::printf(
            "nothing is left unconverted (the file's header lists how each card converted)\n");
        return;
    }
    std::printf("%zu not converted:\n", unsupported.size());
    for (const deck::ConversionNote* n : unsupported)
        std::printf("  - %s [%s]\n", n->topic.c_str(), n->describeSources().c_str());
}

}  // namespace

const char* const kReportAtHelp =
    "  --report-at TIMES  times of the H.3 displacement and H.6 angle metrics, e.g.\n"
    "                     100,200,256,300ms (a unit after the last value applies to all;\n"
    "                     default: every 100 ms of the run, of its first 10 s at most,\n"
    "                     and the report's 2 g reading times 96, 192, 256 ms within it)\n";

deck::ConversionOptions parseConversionOptions(const CliArgs& cli) {
    deck::ConversionOptions options;
    if (const std::optional<std::string> times = cli.get("--report-at"))
        options.report_times_s = io::parseQuantityList(*times, io::Dimension::Time, "--report-at");
    return options;
}

int importDeckCommand(const std::vector<std::string>& args) {
    const CliArgs cli(args, {"-o", "--report-at"}, {"--help"});
    if (cli.has("--help")) return std::fputs(kHelp, stdout), std::fputs(kReportAtHelp, stdout), 0;
    if (cli.positionals().size() != 1) throw UsageError("expected one deck file");
    const std::string deckPath = cli.positionals()[0];
    const std::string outDir = cli.get("-o").value_or(".");
    io::prepareOutputDirectory(outDir);
    const deck::Deck deck = deck::readDeckFile(deckPath);
    const deck::DeckConversion conversion =
        deck::convertDeck(deck, deck::makeExperimentName(deckPath), parseConversionOptions(cli));
    io::checkFolderName(conversion.experiment.name,
                        "the experiment name from the deck's file name");
    const std::filesystem::path out =
        std::filesystem::path(outDir) / (conversion.experiment.name + ".yaml");
    const bool replaces = std::filesystem::exists(out);
    io::writeReplaceableFile(out.string(), deck::writeDeckExperimentYaml(conversion),
                             deck::kDeckExperimentSignature);
    printSummary(conversion, out.string());
    if (replaces) std::printf("  (this replaced the earlier import %s)\n", out.string().c_str());
    return 0;
}

}  // namespace atb::app
