#include "fit/fit_history.h"

#include <limits>

#include "study/csv_text.h"

namespace atb::fit {

namespace {

double parseValue(const std::string& text) {
    if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
    return std::stod(text);
}

std::vector<std::string> formatRow(const FitProblem& problem, const Evaluation& e) {
    std::vector<std::string> row{std::to_string(e.index), e.phase};
    for (double v : e.x) row.push_back(study::formatExactNumber(v));
    row.push_back(study::getStatusName(e.result.status));
    row.push_back(e.result.error);
    row.push_back(study::formatExactNumber(e.objective.value));
    for (double t : e.objective.terms) row.push_back(study::formatExactNumber(t));
    for (double m : e.result.metrics) row.push_back(study::formatExactNumber(m));
    row.push_back(problem.definition_hash);
    return row;
}

// One row back into an evaluation; false if a field does not read.
bool parseRow(const FitProblem& problem, const std::vector<std::string>& row, Evaluation& e) {
    const std::size_t n = problem.parameters.size();
    const std::size_t terms = getTermNames(problem).size();
    std::size_t k = 0;
    try {
        e.index = std::stoi(row[k++]);
        e.phase = row[k++];
        for (std::size_t i = 0; i < n; ++i) e.x.push_back(parseValue(row[k++]));
        if (!study::findStatus(row[k++], e.result.status)) return false;
        e.result.error = row[k++];
        e.objective.value = parseValue(row[k++]);
        for (std::size_t i = 0; i < terms; ++i) e.objective.terms.push_back(parseValue(row[k++]));
        for (std::size_t i = 0; i < problem.targets.size(); ++i)
            e.result.metrics.push_back(parseValue(row[k++]));
    } catch (const std::exception&) {
        return false;
    }
    e.objective.penalised = e.result.status != study::CaseStatus::Completed ||
                            e.objective.value == problem.optimizer.penalty;
    return true;
}

}  // namespace

std::vector<std::string> getHistoryColumns(const FitProblem& problem) {
    std::vector<std::string> columns{"evaluation", "phase"};
    for (const FreeParameter& p : problem.parameters) columns.push_back(p.factor.name);
    for (const char* c : {"status", "error", "objective"}) columns.push_back(c);
    for (const std::string& t : getTermNames(problem)) columns.push_back(t);
    for (const MetricTarget& t : problem.targets) columns.push_back(t.metric);
    columns.push_back("definition_hash");
    return columns;
}

std::string formatHistory(const FitProblem& problem, const std::vector<Evaluation>& evaluations) {
    std::string out = study::formatCsvLine(getHistoryColumns(problem));
    for (const Evaluation& e : evaluations) out += study::formatCsvLine(formatRow(problem, e));
    return out;
}

std::optional<std::vector<Evaluation>> parseHistory(const FitProblem& problem,
                                                    const std::string& csv_text) {
    const std::vector<std::vector<std::string>> rows = study::parseCsv(csv_text);
    const std::vector<std::string> columns = getHistoryColumns(problem);
    if (rows.empty() || rows[0] != columns) return std::nullopt;
    std::vector<Evaluation> out;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        Evaluation e;
        if (rows[r].size() == columns.size() && rows[r].back() == problem.definition_hash &&
            parseRow(problem, rows[r], e))
            out.push_back(std::move(e));
    }
    return out;
}

}  // namespace atb::fit
