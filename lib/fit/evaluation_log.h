#pragma once
// The evaluations of a fit: those known before they are asked for (from an earlier run's
// history, or run ahead in parallel), and the history of every request the optimizer makes, in
// its order, with the best so far. A request for a known point reuses it: the optimizer sees the
// same values whether a point was run now, ahead or by an earlier run, so the search and its
// history do not depend on -j or on resuming.

#include <functional>
#include <map>
#include <vector>

#include "fit/evaluator.h"
#include "fit/fit_history.h"

namespace atb::fit {

class EvaluationLog {
public:
    // Called after each request with the log, its new history entry and whether it was run now.
    using Observer = std::function<void(const EvaluationLog&, const Evaluation&, bool ran)>;

    EvaluationLog(const FitProblem& problem, Evaluator& evaluator,
                  const std::vector<Evaluation>& known, Observer observer);

    // The objective at x (parameter units), reused or run now, recorded as the next entry.
    double request(const std::vector<double>& x, const std::string& phase);

    bool isKnown(const std::vector<double>& x) const { return m_known.count(x) > 0; }
    // A result run ahead of its request.
    void addKnown(const std::vector<double>& x, study::CaseResult&& result);

    const std::vector<Evaluation>& getHistory() const { return m_history; }
    // The first entry with the smallest objective; null before any.
    const Evaluation* getBest() const;
    int getRunCount() const { return m_run; }

private:
    const FitProblem& m_problem;
    Evaluator& m_evaluator;
    Observer m_observer;
    std::map<std::vector<double>, Evaluation> m_known;
    std::vector<Evaluation> m_history;
    int m_run = 0;
};

}  // namespace atb::fit
