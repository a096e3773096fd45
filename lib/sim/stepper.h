#pragma once
// What the output loop of sim/simulation.cpp needs from an integrator: start from a State, advance
// to an output time exactly (events handled on the way), and the State there, realized to at
// least the output stage (setOutputStage: what the outputs read, Stage::Acceleration unless set;
// implicit_damping realizes its interpolated States only to it, the Simbody stepper all States to
// Stage::Acceleration whatever it is; Simbody's Runge-Kutta integrators leave their interpolated
// ones at Stage::Velocity), checking the run's budget on the way (at least every
// RunBudget::kStepsPerCheck steps, so that a stalled integration ends). Two implementations:
// Simbody's own integrators under a TimeStepper (rk_merson, rk3, rk_feldberg, cpodes) and the
// implicit-damping integrator (sim/implicit_damping_integrator.h).

#include <memory>
#include <vector>

#include "simbody_headers.h"

#include "model/experiment.h"
#include "sim/force_jacobian.h"
#include "sim/integrator_work.h"
#include "sim/run_budget.h"

namespace atb::sim {

class Stepper {
public:
    virtual ~Stepper() = default;
    virtual void setOutputStage(SimTK::Stage stage) = 0;
    virtual void initialize(const SimTK::State& s) = 0;
    virtual void stepTo(double time_s, RunBudget& budget) = 0;
    virtual const SimTK::State& getState() const = 0;
    virtual long getNumStepsTaken() const = 0;
    // To Stage::Acceleration. Simbody's count leaves out the interpolated output States (the
    // stepper realizes them from Stage::Velocity on), the implicit-damping integrator's holds
    // those it realizes to Stage::Acceleration.
    virtual long getNumRealizations() const = 0;
    virtual IntegratorWork getWork() const = 0;
};

// `sources` are the force elements that report a velocity Jacobian and `stop_times_s` the times
// its steps must end at (sim/forcing_stop_times.h), both used by implicit_damping.
std::unique_ptr<Stepper> makeStepper(const SimTK::MultibodySystem& system,
                                     const SimulationSettings& settings,
                                     std::vector<const ForceJacobianSource*> sources,
                                     std::vector<double> stop_times_s = {});

}  // namespace atb::sim
