#include "sim/stepper.h"

#include "sim/implicit_damping_integrator.h"

namespace atb::sim {

namespace {

// Simbody's integrators under its TimeStepper (which handles the events).
class SimbodyStepper : public Stepper {
public:
    SimbodyStepper(const SimTK::MultibodySystem& system, const SimulationSettings& settings)
        : m_integrator(makeIntegrator(system, settings)), m_stepper(system, *m_integrator) {}

    void initialize(const SimTK::State& s) override {
        m_stepper.initialize(s);
        m_initialized = true;
    }
    void stepTo(double time_s) override { m_stepper.stepTo(time_s); }
    const SimTK::State& getState() const override { return m_integrator->getState(); }
    // An uninitialised Simbody integrator aborts on these queries.
    long getNumStepsTaken() const override {
        return m_initialized ? m_integrator->getNumStepsTaken() : 0;
    }
    long getNumRealizations() const override {
        return m_initialized ? m_integrator->getNumRealizations() : 0;
    }

private:
    static std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::MultibodySystem& system,
                                                             const SimulationSettings& settings) {
        std::unique_ptr<SimTK::Integrator> integ;
        switch (settings.integrator) {
            case IntegratorKind::RungeKutta3: integ.reset(new SimTK::RungeKutta3Integrator(system)); break;
            case IntegratorKind::RungeKuttaFeldberg: integ.reset(new SimTK::RungeKuttaFeldbergIntegrator(system)); break;
            case IntegratorKind::CPodes: integ.reset(new SimTK::CPodesIntegrator(system)); break;
            default: integ.reset(new SimTK::RungeKuttaMersonIntegrator(system)); break;
        }
        integ->setAccuracy(settings.accuracy);
        if (settings.max_step_s > 0) integ->setMaximumStepSize(settings.max_step_s);
        return integ;
    }

    std::unique_ptr<SimTK::Integrator> m_integrator;
    SimTK::TimeStepper m_stepper;
    bool m_initialized = false;
};

class ImplicitDampingStepper : public Stepper {
public:
    ImplicitDampingStepper(const SimTK::MultibodySystem& system, const SimulationSettings& settings,
                           std::vector<const ForceJacobianSource*> sources)
        : m_integrator(system, std::move(sources), settings.accuracy, settings.max_step_s) {}
    void initialize(const SimTK::State& s) override { m_integrator.initialize(s); }
    void stepTo(double time_s) override { m_integrator.stepTo(time_s); }
    const SimTK::State& getState() const override { return m_integrator.getState(); }
    long getNumStepsTaken() const override { return m_integrator.getNumStepsTaken(); }
    long getNumRealizations() const override { return m_integrator.getNumRealizations(); }

private:
    ImplicitDampingIntegrator m_integrator;
};

}  // namespace

std::unique_ptr<Stepper> makeStepper(const SimTK::MultibodySystem& system,
                                     const SimulationSettings& settings,
                                     std::vector<const ForceJacobianSource*> sources) {
    if (settings.integrator == IntegratorKind::ImplicitDamping)
        return std::make_unique<ImplicitDampingStepper>(system, settings, std::move(sources));
    return std::make_unique<SimbodyStepper>(system, settings);
}

}  // namespace atb::sim
