#include "study/sensitivity_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/csv_writer.h"
#include "study/atomic_file.h"
#include "study/csv_text.h"
#include "study/study_runner.h"

namespace atb::study {

namespace {

constexpr int kGridPoints = 200;

// muscle -> case -> its first sweep, for the cases whose run completed.
using CurveSet = std::map<std::string, std::map<std::string, ForceAngleCurve>>;

CurveSet readCurves(const Study& study, const std::string& folder, SensitivityResult& result) {
    const Sensitivity& s = *study.sensitivity;
    auto summary = readCsvColumns(folder + "/summary.csv");
    std::map<std::string, std::string> status;
    for (std::size_t i = 0; i < summary["case"].size() && i < summary["status"].size(); ++i)
        status[summary["case"][i]] = summary["status"][i];
    CurveSet curves;
    for (const SensitivityCase& c : s.cases) {
        if (status[c.id] != "completed") {
            result.notes.push_back(c.id + " left out: status " +
                                   (status[c.id].empty() ? "unknown" : status[c.id]));
            continue;
        }
        auto columns = readCsvColumns(getCurvePath(folder, c.id));
        const std::vector<double> angle = parseNumbers(columns[s.angle_column]);
        for (const std::string& m : s.muscles)
            curves[m][c.id] =
                extractFirstSweep(angle, parseNumbers(columns["muscle." + m + ".force"]));
    }
    return curves;
}

SweepRange findRange(const Study& study, const CurveSet& curves, SensitivityResult& result) {
    std::vector<const ForceAngleCurve*> all;
    for (const auto& [muscle, byCase] : curves)
        for (const auto& [id, curve] : byCase) all.push_back(&curve);
    const std::optional<SweepRange> range = findCommonRange(all);
    if (!range || !curves.begin()->second.count(study.sensitivity->control))
        throw std::runtime_error(study.name + ": no common angle range: the control " +
                                 study.sensitivity->control + " or another case has no usable " +
                                 "force-angle curve (see summary.csv)");
    for (const SensitivityCase& c : study.sensitivity->cases)
        if (c.id != study.sensitivity->control && curves.begin()->second.count(c.id))
            result.compared_cases.push_back(c.id);
    return *range;
}

// The covered range, narrowed to the study's angle_range if it has one.
SweepRange restrictRange(const Study& study, SweepRange range) {
    const auto& limits = study.sensitivity->angle_range;
    if (!limits) return range;
    const double a = range.direction * limits->first, b = range.direction * limits->second;
    range.from_s = std::max(range.from_s, std::min(a, b));
    range.to_s = std::min(range.to_s, std::max(a, b));
    if (!(range.from_s < range.to_s))
        throw std::runtime_error(study.name +
                                 ": angle_range does not overlap the angles all cases cover");
    return range;
}

void writeMuscleCurves(const std::string& folder, const std::string& muscle,
                       const std::map<std::string, ForceAngleCurve>& byCase, const Study& study,
                       const std::vector<double>& grid, int direction) {
    std::vector<std::string> columns{study.sensitivity->angle_column};
    for (const SensitivityCase& c : study.sensitivity->cases)
        if (byCase.count(c.id)) columns.push_back(c.id + "_force_N");
    std::vector<std::vector<double>> rows;
    for (double s : grid) {
        std::vector<double>& row = rows.emplace_back(1, direction * s);
        for (const SensitivityCase& c : study.sensitivity->cases)
            if (byCase.count(c.id)) row.push_back(interpolateForce(byCase.at(c.id), s));
    }
    std::ostringstream csv;
    io::writeCsv(csv, columns, rows);
    writeFileAtomically(folder + "/force_vs_angle_" + muscle + ".csv", csv.str());
}

// The mean of the averages and the largest maximum of some rows.
Deviation combine(const std::vector<Deviation>& items) {
    Deviation d;
    for (const Deviation& item : items) {
        d.average_percent += item.average_percent / items.size();
        d.max_percent = std::max(d.max_percent, item.max_percent);
    }
    return d;
}

void addSummaryRows(SensitivityResult& result) {
    std::vector<Deviation> all;
    const std::vector<MuscleDeviation> perMuscle = result.rows;
    for (const std::string& id : result.compared_cases) {
        std::vector<Deviation> ofCase;
        for (const MuscleDeviation& row : perMuscle)
            if (row.case_id == id) ofCase.push_back(row.deviation);
        result.rows.push_back({"all", id, combine(ofCase)});
        all.insert(all.end(), ofCase.begin(), ofCase.end());
    }
    result.rows.push_back({"all", "all", combine(all)});
}

void writeDeviationTable(const std::string& folder, const SensitivityResult& result) {
    std::string text = formatCsvLine({"muscle", "case", "average_percent", "max_percent"});
    for (const MuscleDeviation& row : result.rows)
        text += formatCsvLine({row.muscle, row.case_id,
                               formatExactNumber(row.deviation.average_percent),
                               formatExactNumber(row.deviation.max_percent)});
    writeFileAtomically(folder + "/deviation.csv", text);
}

}  // namespace

SensitivityResult analyseSensitivity(const Study& study, const std::string& folder) {
    SensitivityResult result;
    const CurveSet curves = readCurves(study, folder, result);
    if (curves.empty()) throw std::runtime_error(study.name + ": no case completed");
    result.covered = findRange(study, curves, result);
    result.range = restrictRange(study, result.covered);
    const std::vector<double> grid = makeGrid(result.range, kGridPoints);
    const std::string& control = study.sensitivity->control;
    for (const auto& [muscle, byCase] : curves) {
        writeMuscleCurves(folder, muscle, byCase, study, grid, result.range.direction);
        for (const std::string& id : result.compared_cases)
            result.rows.push_back(
                {muscle, id, calcDeviation(byCase.at(id), byCase.at(control), grid)});
    }
    addSummaryRows(result);
    writeDeviationTable(folder, result);
    return result;
}

std::string formatSensitivityTable(const Study& study, const SensitivityResult& result) {
    const Sensitivity& s = *study.sensitivity;
    const auto ends = [](const SweepRange& r) {
        return std::pair{r.direction * r.from_s, r.direction * r.to_s};
    };
    const auto [a, b] = ends(result.range);
    const auto [coveredA, coveredB] = ends(result.covered);
    std::ostringstream out;
    char line[256];
    std::snprintf(line, sizeof line, "%s: force deviation from %s over %s %.1f to %.1f",
                  study.name.c_str(), s.control.c_str(), s.angle_column.c_str(), a, b);
    out << line;
    if (s.angle_range) {
        std::snprintf(line, sizeof line, " (angle_range; all cases cover %.1f to %.1f)", coveredA,
                      coveredB);
        out << line;
    }
    out << "\n";
    std::snprintf(line, sizeof line, "  %-32s %-8s %10s %10s\n", "muscle", "case", "average %",
                  "max %");
    out << line;
    for (const MuscleDeviation& row : result.rows) {
        std::snprintf(line, sizeof line, "  %-32s %-8s %10.2f %10.2f\n", row.muscle.c_str(),
                      row.case_id.c_str(), row.deviation.average_percent,
                      row.deviation.max_percent);
        out << line;
    }
    if (s.reference_average_percent || s.reference_max_percent) {
        const auto format = [](const std::optional<double>& v) {
            return v ? formatExactNumber(*v) : "-";
        };
        std::snprintf(line, sizeof line, "  %-32s %-8s %10s %10s", "report", "",
                      format(s.reference_average_percent).c_str(),
                      format(s.reference_max_percent).c_str());
        out << line << (s.reference_note.empty() ? "" : "  ") << s.reference_note << "\n";
    }
    for (const std::string& note : result.notes) out << "  note: " << note << "\n";
    return out.str();
}

}  // namespace atb::study
