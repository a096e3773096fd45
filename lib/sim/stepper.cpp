#include "sim/stepper.h"

#include "sim/implicit_damping_integrator.h"

namespace atb::sim {

namespace {

// Simbody's integrators under its TimeStepper (which handles the events).
class SimbodyStepper : public Stepper {
public:
    SimbodyStepper(const SimTK::MultibodySystem& system, const SimulationSettings& settings)
        : m_system(system),
          m_integrator(makeIntegrator(system, settings)),
          m_stepper(system, *m_integrator) {
        m_stepper.setReportAllSignificantStates(true);
        m_integrator->setInternalStepLimit(RunBudget::kStepsPerCheck);
    }

    // The output States are realized to Stage::Acceleration whatever the outputs need, as before
    // the outputs said what they need (Simbody's Runge-Kutta integrators realize their
    // interpolated States to Stage::Velocity only).
    void setOutputStage(SimTK::Stage) override {}
    void initialize(const SimTK::State& s) override {
        m_stepper.initialize(s);
        m_initialized = true;
        m_system.realize(getState(), SimTK::Stage::Acceleration);
    }
    // TimeStepper::stepTo(t) in pieces: it returns after every RunBudget::kStepsPerCheck steps
    // and every event (setReportAllSignificantStates), without changing the integration, so that
    // the budget is checked while a stalled integration creeps towards t.
    void stepTo(double time_s, RunBudget& budget) override {
        for (;;) {
            const SimTK::Integrator::SuccessfulStepStatus status = m_stepper.stepTo(time_s);
            budget.checkProgress(m_integrator->getNumStepsTaken(), m_integrator->getTime());
            if (status == SimTK::Integrator::EndOfSimulation ||
                (status == SimTK::Integrator::ReachedReportTime &&
                 m_integrator->getTime() >= time_s))
                break;
        }
        m_system.realize(getState(), SimTK::Stage::Acceleration);
    }
    const SimTK::State& getState() const override { return m_integrator->getState(); }
    // An uninitialised Simbody integrator aborts on these queries.
    long getNumStepsTaken() const override {
        return m_initialized ? m_integrator->getNumStepsTaken() : 0;
    }
    long getNumRealizations() const override {
        return m_initialized ? m_integrator->getNumRealizations() : 0;
    }
    // What Simbody counts: its attempts include those failed for other reasons than the error
    // test (convergence, realization, projection).
    IntegratorWork getWork() const override {
        IntegratorWork work;
        if (!m_initialized) return work;
        work.attempts = m_integrator->getNumStepsAttempted();
        work.error_test_failures = m_integrator->getNumErrorTestFailures();
        work.projections = m_integrator->getNumProjections();
        return work;
    }

private:
    static std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::MultibodySystem& system,
                                                             const SimulationSettings& settings) {
        std::unique_ptr<SimTK::Integrator> integ;
        switch (settings.integrator) {
            case IntegratorKind::RungeKutta2:
                integ.reset(new SimTK::RungeKutta2Integrator(system));
                break;
            case IntegratorKind::RungeKutta3:
                integ.reset(new SimTK::RungeKutta3Integrator(system));
                break;
            case IntegratorKind::RungeKuttaFeldberg:
                integ.reset(new SimTK::RungeKuttaFeldbergIntegrator(system));
                break;
            case IntegratorKind::CPodes:
                integ.reset(new SimTK::CPodesIntegrator(system));
                break;
            case IntegratorKind::ExplicitEuler:
                integ.reset(new SimTK::ExplicitEulerIntegrator(system));
                break;
            default:
                integ.reset(new SimTK::RungeKuttaMersonIntegrator(system));
                break;
        }
        integ->setAccuracy(settings.accuracy);
        if (settings.max_step_s > 0) integ->setMaximumStepSize(settings.max_step_s);
        // Simbody accepts a step at its minimum size whatever its error estimate, so a floor
        // is where the steps stop being repeated, and a fixed step is never repeated; both are
        // still shortened to land on an output or event time.
        if (settings.step_floor_s > 0) integ->setMinimumStepSize(settings.step_floor_s);
        if (settings.fixed_step_s > 0) integ->setFixedStepSize(settings.fixed_step_s);
        return integ;
    }

    const SimTK::MultibodySystem& m_system;
    std::unique_ptr<SimTK::Integrator> m_integrator;
    SimTK::TimeStepper m_stepper;
    bool m_initialized = false;
};

class ImplicitDampingStepper : public Stepper {
public:
    ImplicitDampingStepper(const SimTK::MultibodySystem& system, const SimulationSettings& settings,
                           std::vector<const ForceJacobianSource*> sources,
                           std::vector<double> stop_times_s)
        : m_integrator(system, std::move(sources), settings.accuracy, settings.max_step_s,
                       settings.integrator == IntegratorKind::ImplicitDampingArk4
                           ? ImplicitScheme::Ark436L2SA
                           : ImplicitScheme::Ros34pw2) {
        m_integrator.setFinalTime(settings.duration_s);  // the steps cross the other outputs
        m_integrator.setStopTimes(std::move(stop_times_s));
    }
    void setOutputStage(SimTK::Stage stage) override { m_integrator.setOutputStage(stage); }
    void initialize(const SimTK::State& s) override { m_integrator.initialize(s); }
    void stepTo(double time_s, RunBudget& budget) override {
        m_integrator.stepTo(time_s, [&budget](long steps, double t) {
            if (steps % RunBudget::kStepsPerCheck == 0) budget.checkProgress(steps, t);
        });
        budget.checkProgress(m_integrator.getNumStepsTaken(), m_integrator.getState().getTime());
    }
    const SimTK::State& getState() const override { return m_integrator.getState(); }
    long getNumStepsTaken() const override { return m_integrator.getNumStepsTaken(); }
    long getNumRealizations() const override { return m_integrator.getNumRealizations(); }
    // Every rejection of the implicit-damping integrator is its error test's.
    IntegratorWork getWork() const override {
        const ImplicitDampingWork work = m_integrator.getWork();
        return {m_integrator.getNumStepsTaken() + work.rejected_attempts, work.rejected_attempts,
                std::nullopt, work};
    }

private:
    ImplicitDampingIntegrator m_integrator;
};

}  // namespace

std::unique_ptr<Stepper> makeStepper(const SimTK::MultibodySystem& system,
                                     const SimulationSettings& settings,
                                     std::vector<const ForceJacobianSource*> sources,
                                     std::vector<double> stop_times_s) {
    if (isImplicitDamping(settings.integrator))
        return std::make_unique<ImplicitDampingStepper>(system, settings, std::move(sources),
                                                        std::move(stop_times_s));
    return std::make_unique<SimbodyStepper>(system, settings);
}

}  // namespace atb::sim
