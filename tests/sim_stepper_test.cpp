// The Simbody steppers' step-size settings: a fixed step and a step floor are taken whatever the
// error estimate says (ATB V.3 accepts its steps at HMIN in the same way).

#include <gtest/gtest.h>

#include <cmath>

#include "support/free_slider.h"
#include "sim/run_budget.h"
#include "sim/stepper.h"

namespace atb::sim {
namespace {

using SimTK::Vec3;

constexpr double kOmega = 100;       // rad/s: a 1 kg slider on a 1e4 N/m spring
constexpr double kDuration = 0.1;    // s
constexpr double kStep = 2e-3;       // s: h omega = 0.2, far too coarse for the accuracy below
constexpr double kAccuracy = 1e-12;  // the adaptive steps would be a small fraction of kStep

struct SpringSliderRig : testing::FreeSlider {
    SpringSliderRig() : FreeSlider(1.0) {
        SimTK::Force::MobilityLinearSpring(forces, slider, SimTK::MobilizerQIndex(0),
                                           kOmega * kOmega, 0);
    }
    // From x = 1 at rest to kDuration; the stepper is left there.
    std::unique_ptr<Stepper> run(const SimulationSettings& settings) {
        SimTK::State s = system.realizeTopology();
        slider.setOneQ(s, 0, 1.0);
        std::unique_ptr<Stepper> stepper = makeStepper(system, settings, {});
        stepper->initialize(s);
        RunBudget budget(settings.limits, settings.duration_s);
        stepper->stepTo(kDuration, budget);
        return stepper;
    }
    double calcEnergy(const SimTK::State& s) const {
        const double x = slider.getOneQ(s, 0), v = slider.getOneU(s, 0);
        return 0.5 * v * v + 0.5 * kOmega * kOmega * x * x;
    }
};

SimulationSettings makeSettings(IntegratorKind integrator) {
    SimulationSettings settings;
    settings.duration_s = kDuration;
    settings.integrator = integrator;
    settings.accuracy = kAccuracy;
    return settings;
}

const long kStepsAtKStep = std::lround(kDuration / kStep);

TEST(SimbodyStepper, AdaptiveStepsAtThisAccuracyAreFarShorterThanTheFixedStep) {
    SpringSliderRig rig;
    EXPECT_GT(rig.run(makeSettings(IntegratorKind::RungeKuttaMerson))->getNumStepsTaken(),
              4 * kStepsAtKStep);
}

TEST(SimbodyStepper, AFixedStepIsTakenWhateverTheErrorEstimate) {
    for (IntegratorKind kind : {IntegratorKind::RungeKuttaMerson, IntegratorKind::RungeKutta2,
                                IntegratorKind::RungeKutta3, IntegratorKind::ExplicitEuler}) {
        SpringSliderRig rig;
        SimulationSettings settings = makeSettings(kind);
        settings.fixed_step_s = kStep;
        EXPECT_EQ(rig.run(settings)->getNumStepsTaken(), kStepsAtKStep);
    }
}

TEST(SimbodyStepper, AStepFloorStopsTheStepsShrinkingBelowIt) {
    SpringSliderRig rig;
    SimulationSettings settings = makeSettings(IntegratorKind::RungeKuttaMerson);
    settings.step_floor_s = kStep;
    // Every step fails the error test; none goes below the floor and none is repeated for ever.
    EXPECT_LE(rig.run(settings)->getNumStepsTaken(), kStepsAtKStep);
}

TEST(SimbodyStepper, ExplicitEulerAtAFixedStepGrowsTheOscillatorsEnergyByOnePlusHOmegaSquared) {
    // y' = A y with A = [0 1; -w^2 0]: one Euler step multiplies x^2 w^2 + v^2 by 1 + (h w)^2.
    SpringSliderRig rig;
    SimulationSettings settings = makeSettings(IntegratorKind::ExplicitEuler);
    settings.fixed_step_s = kStep;
    const double growth = std::pow(1 + kStep * kStep * kOmega * kOmega, kStepsAtKStep);
    const double e0 = 0.5 * kOmega * kOmega;
    EXPECT_NEAR(rig.calcEnergy(rig.run(settings)->getState()) / e0, growth, 1e-9 * growth);
}

}  // namespace
}  // namespace atb::sim
