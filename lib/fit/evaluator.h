#pragma once
// One evaluation of a fit: the base experiment with the free parameters set to a point, run
// (with its control, from the control cache, when a target is a comparison) and reduced to the
// targets' metric values and the curve's column. Never throws: a bad or failing run is recorded
// in the result's status and error.

#include <string>
#include <vector>

#include "fit/control_cache.h"
#include "fit/fit_problem.h"
#include "study/case_runner.h"

namespace atb::fit {

// PATH=VALUE for every path of every parameter, the value written exactly (%.17g) with the
// parameter's unit.
std::vector<std::string> makeParameterOverrides(const FitProblem& problem,
                                                const std::vector<double>& x);

class Evaluator {
public:
    explicit Evaluator(const FitProblem& problem) : m_problem(problem) {}

    // x in the parameters' units. Safe to call from several threads at once.
    study::CaseResult evaluate(const std::vector<double>& x);
    int getControlRunCount() const { return m_controls.getRunCount(); }

private:
    void simulate(const std::vector<double>& x, study::CaseResult& out);

    const FitProblem& m_problem;
    ControlCache m_controls;
};

}  // namespace atb::fit
