#include "sim/simulation.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "sim/forcing_stop_times.h"
#include "sim/output_sampler.h"
#include "sim/pose_sampler.h"
#include "sim/run_budget.h"
#include "sim/stepper.h"

namespace atb::sim {

SimulationResult runSimulation(const ModelSystem& model, const ProgressCallback& progress) {
    const auto start = std::chrono::steady_clock::now();
    const Experiment& e = model.getExperiment();
    const OutputSampler sampler(model);
    const PoseSampler poses(model);
    checkMetricQuantities(e.metrics, sampler.getColumns());
    checkOutputSize(e.simulation, sampler.getColumns().size());

    SimulationResult result;
    result.warnings = model.getWarnings();
    result.series.columns = sampler.getColumns();
    result.poses.columns = poses.getColumns();
    const std::unique_ptr<Stepper> stepper =
        makeStepper(model.getSystem(), e.simulation, model.getForceJacobianSources(),
                    calcForcingStopTimes(e.environment, e.simulation.duration_s));
    // The pose sampler needs Stage::Position, the progress and the metrics (from the rows) nothing
    // more: the States are realized as far as the sampler's columns need.
    stepper->setOutputStage(sampler.getRequiredStage());
    RunBudget budget(e.simulation.limits, e.simulation.duration_s);
    try {
        stepper->initialize(model.makeInitialState());
        result.series.rows.push_back(sampler.sample(stepper->getState()));
        result.poses.rows.push_back(poses.sample(stepper->getState()));
        const long outputs = std::lround(e.simulation.duration_s / e.simulation.output_interval_s);
        for (long k = 1; k <= outputs; ++k) {
            const double t = std::min(k * e.simulation.output_interval_s, e.simulation.duration_s);
            stepper->stepTo(t, budget);
            const SimTK::State& s = stepper->getState();
            result.series.rows.push_back(sampler.sample(s));
            result.poses.rows.push_back(poses.sample(s));
            if (progress) progress(s.getTime());
        }
        result.completed = true;
    } catch (const std::exception& ex) {
        result.error = ex.what();
    }
    result.statistics.simulated_s = result.series.rows.empty() ? 0 : result.series.rows.back()[0];
    result.statistics.steps = stepper->getNumStepsTaken();
    result.statistics.realizations = stepper->getNumRealizations();
    result.statistics.work = stepper->getWork();
    for (std::size_t i = 0; i < model.getMuscles().size(); ++i)
        result.statistics.reflex_trips.emplace_back(model.getMuscles()[i]->getConfig().id,
                                                    model.getReflexes()[i]->getNumberOfTrips());
    result.metrics = evaluateMetrics(e.metrics, result.series, e.sums);
    result.statistics.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace atb::sim
