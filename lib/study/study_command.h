#pragma once
// What `atb sweep` and `atb sensitivity` do once their arguments are parsed: load the study,
// run it over the ranks and threads, and on rank 0 print the run report and, for a sensitivity
// study, the deviation table.

#include <functional>
#include <string>
#include <vector>

#include "study/study_runner.h"

namespace atb::study {

enum class StudyCommandKind { Sweep, Sensitivity };

struct StudyCommandOptions {
    std::string study_file;
    std::vector<std::string> overrides;  // --set, on the base experiment
    RunOptions run;
    // Called on rank 0 with the study's folder once its results and report are written (the
    // CLI plots them there); may be empty.
    std::function<void(const std::string& folder)> after_report;
};

// Returns the exit code, the same on every rank: 0 every case completed, 1 some case failed or
// was invalid (or the comparison could not be made). Throws InputError for a bad study file
// (exit code 2); with several ranks an error after the start ends them all.
int runStudyCommand(const StudyCommandOptions& options, StudyCommandKind kind);

}  // namespace atb::study
