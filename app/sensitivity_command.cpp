#include <cstdio>
#include <optional>

#include "commands.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb sensitivity STUDY.yaml [-o DIR] [-j N] [--set PATH=VALUE ...] [--fresh] [--quiet]\n"
    "                       [--no-plots]\n"
    "\n"
    "Runs an origin/insertion sensitivity study (report VII.B; a study file with a 'sensitivity:'\n"
    "section, e.g. experiments/sensitivity_eccentric_60lb.yaml): each case moves the muscles'\n"
    "origins and/or insertions along the line from the joint centre by a fraction of their\n"
    "distance from it. Writes, besides summary.csv, curves/<case>.csv (force and angle against\n"
    "time), force_vs_angle_<muscle>.csv (every case on a common angle grid) and deviation.csv,\n"
    "and prints the average and maximum percentage deviation of each muscle's force from the\n"
    "control over the angle range all cases cover, next to the report's values. Resumes, threads\n"
    "and MPI as atb sweep (see 'atb sweep --help' for the options), and plots into\n"
    "DIR/<study>/plots/ unless --no-plots.\n";

}  // namespace

int sensitivityCommand(const std::vector<std::string>& args) {
    const std::optional<study::StudyCommandOptions> options =
        parseStudyCommandOptions(args, "sensitivity");
    if (!options) return std::fputs(kHelp, stdout), 0;
    return study::runStudyCommand(*options, study::StudyCommandKind::Sensitivity);
}

}  // namespace atb::app
