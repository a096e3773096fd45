#include "sim/simulation.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "sim/output_sampler.h"
#include "sim/run_budget.h"

namespace atb::sim {

namespace {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::MultibodySystem& system,
                                                  const SimulationSettings& settings) {
    std::unique_ptr<SimTK::Integrator> integ;
    switch (settings.integrator) {
        case IntegratorKind::RungeKuttaMerson: integ.reset(new SimTK::RungeKuttaMersonIntegrator(system)); break;
        case IntegratorKind::RungeKutta3: integ.reset(new SimTK::RungeKutta3Integrator(system)); break;
        case IntegratorKind::RungeKuttaFeldberg: integ.reset(new SimTK::RungeKuttaFeldbergIntegrator(system)); break;
        case IntegratorKind::CPodes: integ.reset(new SimTK::CPodesIntegrator(system)); break;
    }
    integ->setAccuracy(settings.accuracy);
    if (settings.max_step_s > 0) integ->setMaximumStepSize(settings.max_step_s);
    return integ;
}

// TimeStepper::stepTo(t) in pieces: it returns after every RunBudget::kStepsPerCheck integrator
// steps and every event (setReportAllSignificantStates), without changing the integration, so
// that the budget is checked while a stalled integration creeps towards t.
void stepToWithinBudget(SimTK::TimeStepper& stepper, double t, RunBudget& budget) {
    const SimTK::Integrator& integ = stepper.getIntegrator();
    for (;;) {
        const SimTK::Integrator::SuccessfulStepStatus status = stepper.stepTo(t);
        budget.checkProgress(integ.getNumStepsTaken(), integ.getTime());
        if (status == SimTK::Integrator::EndOfSimulation) return;
        if (status == SimTK::Integrator::ReachedReportTime && integ.getTime() >= t) return;
    }
}

}  // namespace

SimulationResult runSimulation(const ModelSystem& model, const ProgressCallback& progress) {
    const auto start = std::chrono::steady_clock::now();
    const Experiment& e = model.getExperiment();
    const OutputSampler sampler(model);
    checkMetricQuantities(e.metrics, sampler.getColumns());
    checkOutputSize(e.simulation, sampler.getColumns().size());

    SimulationResult result;
    result.warnings = model.getWarnings();
    result.series.columns = sampler.getColumns();
    std::unique_ptr<SimTK::Integrator> integ = makeIntegrator(model.getSystem(), e.simulation);
    SimTK::TimeStepper stepper(model.getSystem(), *integ);
    stepper.setReportAllSignificantStates(true);
    integ->setInternalStepLimit(RunBudget::kStepsPerCheck);
    RunBudget budget(e.simulation.limits, e.simulation.duration_s);
    bool initialized = false;
    try {
        stepper.initialize(model.makeInitialState());
        initialized = true;
        model.getSystem().realize(integ->getState(), SimTK::Stage::Acceleration);
        result.series.rows.push_back(sampler.sample(integ->getState()));
        const long outputs = std::lround(e.simulation.duration_s / e.simulation.output_interval_s);
        for (long k = 1; k <= outputs; ++k) {
            const double t = std::min(k * e.simulation.output_interval_s, e.simulation.duration_s);
            stepToWithinBudget(stepper, t, budget);
            const SimTK::State& s = integ->getState();
            model.getSystem().realize(s, SimTK::Stage::Acceleration);
            result.series.rows.push_back(sampler.sample(s));
            if (progress) progress(s.getTime());
        }
        result.completed = true;
    } catch (const std::exception& ex) {
        result.error = ex.what();
    }
    result.statistics.simulated_s = result.series.rows.empty() ? 0 : result.series.rows.back()[0];
    if (initialized) {  // an uninitialised integrator aborts on these queries
        result.statistics.steps = integ->getNumStepsTaken();
        result.statistics.realizations = integ->getNumRealizations();
    }
    for (std::size_t i = 0; i < model.getMuscles().size(); ++i)
        result.statistics.reflex_trips.emplace_back(model.getMuscles()[i]->getConfig().id,
                                                    model.getReflexes()[i]->getNumberOfTrips());
    result.metrics = evaluateMetrics(e.metrics, result.series);
    result.statistics.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace atb::sim
