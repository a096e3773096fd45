#pragma once
// The atb subcommands. Each returns the process exit code: 0 success, 1 simulation failed,
// 2 bad input or usage (thrown as UsageError or InputError and reported by main).

#include <optional>
#include <string>
#include <vector>

#include "cli_args.h"
#include "deck/deck_converter.h"
#include "study/study_command.h"

namespace atb::app {

int runCommand(const std::vector<std::string>& args);
int muscleEvalCommand(const std::vector<std::string>& args);
int curvesCommand(const std::vector<std::string>& args);
int benchCommand(const std::vector<std::string>& args);
int importDeckCommand(const std::vector<std::string>& args);
int sweepCommand(const std::vector<std::string>& args);
int sensitivityCommand(const std::vector<std::string>& args);
int fitCommand(const std::vector<std::string>& args);

// The arguments `atb sweep`, `atb sensitivity` and `atb fit` share (app/sweep_command.cpp); nothing when
// --help is asked for.
std::optional<study::StudyCommandOptions> parseStudyCommandOptions(
    const std::vector<std::string>& args);

// The deck conversion options that `atb run DECK.lin` and `atb import-deck` share
// (--report-at), in app/import_deck_command.cpp.
deck::ConversionOptions parseConversionOptions(const CliArgs& cli);
extern const char* const kReportAtHelp;

}  // namespace atb::app
