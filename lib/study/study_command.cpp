#include "study/study_command.h"

#include <cstdio>
#include <optional>

#include "io/experiment_loader.h"
#include "io/output_location.h"
#include "io/result_lock.h"
#include "model/input_error.h"
#include "study/ablation_report.h"
#include "study/csv_text.h"
#include "study/empty_metrics.h"
#include "study/sensitivity_report.h"
#include "study/study_loader.h"

namespace atb::study {

namespace {

std::string formatRunReport(const Study& study, const StudyRunReport& r) {
    char text[1024];
    std::snprintf(text, sizeof text, "%s: %d case%s: %d completed, %d failed, %d invalid\n",
                  study.name.c_str(), r.total, r.total == 1 ? "" : "s", r.completed, r.failed,
                  r.invalid);
    std::string out = text;
    if (r.run == 0) {
        out += "  every case was finished by an earlier run (--fresh runs them again)\n";
    } else {
        std::snprintf(
            text, sizeof text,
            "  %d case%s run (%d from an earlier run) in %.2f s on %d rank%s x %d thread%s"
            " = %.2f cases/s\n",
            r.run, r.run == 1 ? "" : "s", r.resumed, r.wall_s, r.ranks, r.ranks == 1 ? "" : "s",
            r.threads, r.threads == 1 ? "" : "s", r.getCasesPerSecond());
        out += text;
    }
    return out + "  summary: " + r.folder + "/summary.csv\n";
}

// The comparison table of a sensitivity or an ablation study, printed; nothing for others.
void printComparison(const Study& study, const std::string& folder) {
    if (study.sensitivity) {
        const SensitivityResult result = analyseSensitivity(study, folder);
        std::fputs(formatSensitivityTable(study, result).c_str(), stdout);
        std::printf("  curves: %s/force_vs_angle_<muscle>.csv, table: %s/deviation.csv\n",
                    folder.c_str(), folder.c_str());
    } else if (study.design->ablation) {
        std::fputs(formatAblationTable(study, analyseAblation(study, folder)).c_str(), stdout);
        std::printf("  table: %s/ablation.csv\n", folder.c_str());
    }
}

// Once per metric that completed cases left empty, why (the base experiment's metric says).
void warnEmptyMetrics(const Study& study, const std::string& folder) {
    const std::vector<MetricSpec> metrics =
        io::loadExperimentFile(study.base_file, study.common_overrides).metrics;
    std::fflush(stdout);
    for (const std::string& line :
         findEmptyMetrics(readCsvColumns(folder + "/summary.csv"), metrics))
        std::fprintf(stderr, "atb: warning: %s\n", line.c_str());
}

// Rank 0, after the run: the report, and for a sensitivity or ablation study its table. Returns
// the exit code.
int reportStudy(const Study& study, const StudyRunReport& report) {
    std::fputs(formatRunReport(study, report).c_str(), stdout);
    warnEmptyMetrics(study, report.folder);
    int code = report.failed + report.invalid > 0 ? 1 : 0;
    try {
        printComparison(study, report.folder);
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "atb: %s\n", e.what());
        code = 1;
    }
    return code;
}

int reportResults(const Study& study, const StudyRunReport& report,
                  const StudyCommandOptions& options) {
    const int code = reportStudy(study, report);
    if (options.after_report) options.after_report(report.folder);
    return code;
}

}  // namespace

int runStudyCommand(const StudyCommandOptions& options, StudyCommandKind kind) {
    const Study study = loadStudyFile(options.study_file, options.overrides);
    if (kind == StudyCommandKind::Sensitivity && !study.sensitivity)
        throw InputError(options.study_file +
                         ": not a sensitivity study (it has no 'sensitivity:' "
                         "section); run a design with atb sweep");
    io::prepareOutputDirectory(options.run.output_dir);
    // MPI starts only once the study file is known to be good: a bad file ends every rank alike.
    const RankGroup ranks;
    try {
        std::optional<io::ResultLock> lock;  // one sweep at a time writes the study's folder
        if (ranks.isRoot()) lock.emplace(options.run.output_dir, study.name);
        const StudyRunReport report = runStudy(study, options.run, ranks);
        return ranks.broadcast(ranks.isRoot() ? reportResults(study, report, options) : 0);
    } catch (const std::exception& e) {
        if (ranks.getSize() > 1) ranks.abortAll(e.what(), 1);
        std::fprintf(stderr, "atb: error: %s\n", e.what());
        return 1;
    }
}

}  // namespace atb::study
