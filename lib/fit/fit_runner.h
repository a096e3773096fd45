#pragma once
// Runs a fit: the global phase from the parameters' start, then the local phase from the best
// point so far, and writes
//   DIR/<fit>/history.csv   every evaluation (fit_history.h), rewritten atomically after each
//   DIR/<fit>/best.yaml     the best point as an experiment file (best_experiment.h)
//   DIR/<fit>/summary.json  the phases, counts and the best point with its objective's terms
// A rerun with the same file reuses the history's evaluations (no point is run twice), so an
// interrupted fit continues where it stopped; the search is the same for a seed on any -j.

#include <string>
#include <vector>

#include "fit/fit_history.h"
#include "fit/search_phase.h"

namespace atb::fit {

struct FitOptions {
    std::string output_dir = "results";
    int threads = 0;     // 0: this machine's cores
    bool fresh = false;  // ignore an earlier history
    bool show_progress = true;
};

struct FitReport {
    std::string folder;
    std::vector<PhaseResult> phases;
    int evaluations = 0;  // requests, over the phases
    int run = 0;          // run by this process (the rest were in the history)
    int penalised = 0;
    int control_runs = 0;
    int threads = 0;
    double wall_s = 0;
    Evaluation best;
};

FitReport runFit(const FitProblem& problem, const FitOptions& options);

}  // namespace atb::fit
