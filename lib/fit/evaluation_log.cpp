#include "fit/evaluation_log.h"

namespace atb::fit {

EvaluationLog::EvaluationLog(const FitProblem& problem, Evaluator& evaluator,
                             const std::vector<Evaluation>& known, Observer observer)
    : m_problem(problem), m_evaluator(evaluator), m_observer(std::move(observer)) {
    for (const Evaluation& e : known) m_known.emplace(e.x, e);
}

void EvaluationLog::addKnown(const std::vector<double>& x, study::CaseResult&& result) {
    Evaluation e;
    e.x = x;
    e.result = std::move(result);
    e.objective = calcObjective(m_problem, e.result);
    ++m_run;
    m_known.emplace(x, std::move(e));
}

double EvaluationLog::request(const std::vector<double>& x, const std::string& phase) {
    auto it = m_known.find(x);
    const bool ran = it == m_known.end();
    if (ran) {
        Evaluation e;
        e.x = x;
        e.result = m_evaluator.evaluate(x);
        e.objective = calcObjective(m_problem, e.result);
        ++m_run;
        it = m_known.emplace(x, std::move(e)).first;
    }
    Evaluation entry = it->second;
    entry.index = static_cast<int>(m_history.size()) + 1;
    entry.phase = phase;
    m_history.push_back(std::move(entry));
    if (m_observer) m_observer(*this, m_history.back(), ran);
    return m_history.back().objective.value;
}

const Evaluation* EvaluationLog::getBest() const {
    const Evaluation* best = nullptr;
    for (const Evaluation& e : m_history)
        if (!best || e.objective.value < best->objective.value) best = &e;
    return best;
}

}  // namespace atb::fit
