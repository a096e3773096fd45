// The implicit-damping integrator (sim/implicit_damping_integrator.h) on rigs with hand values:
// a stiff damped slider that RK-Merson must creep through, its convergence order, its energy, a
// closed loop, an event time and outputs that do not depend on the internal steps.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "sim/implicit_damping_integrator.h"
#include "support/free_slider.h"
#include "sim/force_jacobian.h"

namespace atb::sim {
namespace {

using SimTK::Vec3;

// F = -k x - c v along the slider's x axis, reporting its damping c and stiffness k as a point
// block, both times `reported` (1: the exact Jacobian).
class SpringDamper : public SimTK::Force::Custom::Implementation, public ForceJacobianSource {
public:
    SpringDamper(SimTK::MobilizedBody body, double k, double c, double reported = 1)
        : m_body(body), m_k(k), m_c(c), m_reported(reported) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
        const double x = m_body.getOneQ(s, 0), v = m_body.getOneU(s, 0);
        m_body.applyForceToBodyPoint(s, Vec3(0), Vec3(-m_k * x - m_c * v, 0, 0), bodyForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        const double x = m_body.getOneQ(s, 0);
        return 0.5 * m_k * x * x;
    }
    bool dependsOnlyOnPositions() const override { return false; }
    void addForceJacobian(const SimTK::State& s, ForceJacobian& jacobian) const override {
        SimTK::Mat33 C(0), S(0);
        C(0, 0) = m_reported * m_c;
        S(0, 0) = m_reported * m_k;
        jacobian.addPointBlock(m_body, m_body.getMatterSubsystem().getGround(),
                               m_body.getBodyOriginLocation(s), C, S);
    }

private:
    SimTK::MobilizedBody m_body;
    double m_k, m_c, m_reported;
};

// A 1 kg slider from x0 = 1 at rest.
struct SliderRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider slider;
    const SpringDamper* element = nullptr;

    SliderRig(double k, double c, double reported = 1)
        : slider(matter.Ground(), SimTK::Transform(),
                 SimTK::Body::Rigid(SimTK::MassProperties(1.0, Vec3(0), SimTK::UnitInertia(1))),
                 SimTK::Transform()) {
        auto* e = new SpringDamper(slider, k, c, reported);
        SimTK::Force::Custom(forces, e);
        element = e;
    }
    SimTK::State makeState() {
        SimTK::State s = system.realizeTopology();
        slider.setOneQ(s, 0, 1.0);
        return s;
    }
    double getX(const SimTK::State& s) const { return slider.getOneQ(s, 0); }
};

// The overdamped x(t) = (r2 e^{r1 t} - r1 e^{r2 t}) / (r2 - r1) from x = 1 at rest, m = 1.
double calcOverdampedX(double k, double c, double t) {
    const double root = std::sqrt(c * c / 4 - k);
    const double r1 = -c / 2 + root, r2 = -c / 2 - root;
    return (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1);
}

// The underdamped x(t) = e^{-zeta w t} (cos w_d t + zeta w / w_d sin w_d t) from x = 1 at rest.
double calcUnderdampedX(double k, double c, double t) {
    const double decay = c / 2, wd = std::sqrt(k - decay * decay);
    return std::exp(-decay * t) * (std::cos(wd * t) + decay / wd * std::sin(wd * t));
}

constexpr double kStiffK = 1e4;  // N/m
constexpr double kStiffC = 1e4;  // N s/m: the fast mode's time constant m/c is 0.1 ms

TEST(ImplicitDampingIntegrator, TakesAStiffDamperInStepsFarAboveTwoMOverC) {
    SliderRig rig(kStiffK, kStiffC);
    ImplicitDampingIntegrator integ(rig.system, {rig.element}, 1e-4, 0);
    integ.initialize(rig.makeState());
    integ.stepTo(1.0);
    EXPECT_NEAR(rig.getX(integ.getState()), calcOverdampedX(kStiffK, kStiffC, 1.0), 1e-4);
    const double meanStep = 1.0 / static_cast<double>(integ.getNumStepsTaken());
    EXPECT_GT(meanStep, 10 * 2 / kStiffC);  // h c / m >> 2

    SimTK::State s = rig.makeState();
    SimTK::RungeKuttaMersonIntegrator rk(rig.system);
    rk.setAccuracy(1e-4);
    SimTK::TimeStepper stepper(rig.system, rk);
    stepper.initialize(s);
    stepper.stepTo(1.0);
    // RK-Merson creeps: its steps stay below its stability limit (about 3.5 m / c).
    EXPECT_GT(rk.getNumStepsTaken(), static_cast<int>(1.0 / (4 / kStiffC)));
    EXPECT_GT(rk.getNumStepsTaken(), 5 * integ.getNumStepsTaken());
}

// With an accuracy no step can miss, the step is the maximum step: a ladder h, h/2, h/4.
TEST(ImplicitDampingIntegrator, ConvergesAtLeastAtFirstOrderOnAStepLadder) {
    std::vector<double> errors;
    for (double h : {0.01, 0.005, 0.0025}) {
        SliderRig rig(kStiffK, kStiffC);
        ImplicitDampingIntegrator integ(rig.system, {rig.element}, 1e6, h);
        integ.initialize(rig.makeState());
        integ.stepTo(0.5);
        EXPECT_NEAR(integ.getNumStepsTaken(), std::lround(0.5 / h), 1);
        errors.push_back(
            std::abs(rig.getX(integ.getState()) - calcOverdampedX(kStiffK, kStiffC, 0.5)));
    }
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) EXPECT_GT(errors[i] / errors[i + 1], 1.9);
}

// The errors at t_end on the ladder h, h/2, h/4, the step fixed by the maximum step (an accuracy
// no step can miss).
std::vector<double> calcLadderErrors(ImplicitScheme scheme, double k, double c, double reported,
                                     double h, double t_end,
                                     double (*exact)(double, double, double)) {
    std::vector<double> errors;
    for (double step : {h, h / 2, h / 4}) {
        SliderRig rig(k, c, reported);
        ImplicitDampingIntegrator integ(rig.system, {rig.element}, 1e6, step, scheme);
        integ.initialize(rig.makeState());
        integ.stepTo(t_end);
        EXPECT_NEAR(integ.getNumStepsTaken(), std::lround(t_end / step), 1);
        errors.push_back(std::abs(rig.getX(integ.getState()) - exact(k, c, t_end)));
    }
    return errors;
}

// ARK4(3)6L[2]SA on a stiff slider (k = 5e5 N/m, c = 1e4 N s/m: the slow mode -50 1/s, the
// fast one -9950 1/s, h c / m from 100 down to 25) to 0.1 s: observed order 4 (16x per
// halving). L is exact here, so the scheme is its ESDIRK on the slow mode with the fast one
// damped out.
TEST(ImplicitDampingIntegrator, AdditiveSchemeConvergesAtFourthOrderOnAStiffSlider) {
    const std::vector<double> errors =
        calcLadderErrors(ImplicitScheme::Ark436L2SA, 5e5, kStiffC, 1, 0.01, 0.1, calcOverdampedX);
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
        EXPECT_GT(errors[i] / errors[i + 1], 11) << "rung " << i << ": " << errors[i];
        EXPECT_LT(errors[i] / errors[i + 1], 22) << "rung " << i << ": " << errors[i];
    }
}

// Both schemes keep their order with a Jacobian 0.4 times the true one (a W-method's property;
// for the additive scheme the split is an identity for any L): ROS34PW2 order 3 (8x per
// halving), ARK4(3)6L[2]SA order 4 (16x), on a lightly damped oscillator (w = 20 rad/s).
TEST(ImplicitDampingIntegrator, BothSchemesKeepTheirOrderWithAWrongJacobian) {
    const std::vector<double> ros =
        calcLadderErrors(ImplicitScheme::Ros34pw2, 400, 4, 0.4, 0.01, 0.5, calcUnderdampedX);
    const std::vector<double> ark =
        calcLadderErrors(ImplicitScheme::Ark436L2SA, 400, 4, 0.4, 0.01, 0.5, calcUnderdampedX);
    for (std::size_t i = 0; i + 1 < ros.size(); ++i) {
        EXPECT_GT(ros[i] / ros[i + 1], 6) << "ROS34PW2, rung " << i << ": " << ros[i];
        EXPECT_LT(ros[i] / ros[i + 1], 11) << "ROS34PW2, rung " << i << ": " << ros[i];
        EXPECT_GT(ark[i] / ark[i + 1], 11) << "ARK, rung " << i << ": " << ark[i];
        EXPECT_LT(ark[i] / ark[i + 1], 22) << "ARK, rung " << i << ": " << ark[i];
    }
}

void checkEnergyNeverGrowsWithDampingOn(ImplicitScheme scheme) {
    SliderRig rig(1e4, 1e3);  // underdamped in the spring, stiff in the damper
    ImplicitDampingIntegrator integ(rig.system, {rig.element}, 1e-4, 0, scheme);
    integ.initialize(rig.makeState());
    double previous = rig.system.calcEnergy(integ.getState());
    for (int k = 1; k <= 200; ++k) {
        integ.stepTo(k * 1e-3);
        const double energy = rig.system.calcEnergy(integ.getState());
        ASSERT_LE(energy, previous * (1 + 1e-12)) << "t = " << k * 1e-3;
        previous = energy;
    }
    EXPECT_LT(previous, 0.05 * 0.5 * 1e4);  // the slow mode e^{-10 t}: about 2 % left at 0.2 s
}

TEST(ImplicitDampingIntegrator, EnergyNeverGrowsWithDampingOn) {
    checkEnergyNeverGrowsWithDampingOn(ImplicitScheme::Ros34pw2);
}

TEST(ImplicitDampingIntegrator, EnergyNeverGrowsWithDampingOnWithTheAdditiveScheme) {
    checkEnergyNeverGrowsWithDampingOn(ImplicitScheme::Ark436L2SA);
}

// A double pendulum whose tip is held to Ground by a ball constraint (a closed loop), with a
// damped pin: its position error stays below the constraint tolerance over 2 s.
class PinDamper : public SimTK::Force::Custom::Implementation, public ForceJacobianSource {
public:
    PinDamper(SimTK::MobilizedBody body, double c) : m_body(body), m_c(c) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<Vec3>&,
                   SimTK::Vector& mobilityForces) const override {
        m_body.applyOneMobilityForce(s, 0, -m_c * m_body.getOneU(s, 0), mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void addForceJacobian(const SimTK::State& s, ForceJacobian& jacobian) const override {
        // The pin's relative angular velocity is along its z axis.
        const Vec3 z_G = m_body.getBodyRotation(s).z();
        jacobian.addAngularBlock(m_body, m_body.getParentMobilizedBody(), m_c * (z_G * ~z_G),
                                 SimTK::Mat33(0));
    }

private:
    SimTK::MobilizedBody m_body;
    double m_c;
};

void checkKeepsAClosedLoopClosed(ImplicitScheme scheme) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::UniformGravity(forces, matter, Vec3(0, -9.81, 0));
    const SimTK::Body::Rigid link(
        SimTK::MassProperties(1.0, Vec3(0, -0.5, 0), SimTK::UnitInertia(0.35, 0.1, 0.35)));
    SimTK::MobilizedBody::Pin upper(matter.Ground(), SimTK::Transform(), link, SimTK::Transform());
    SimTK::MobilizedBody::Pin lower(upper, SimTK::Transform(Vec3(0, -1, 0)), link,
                                    SimTK::Transform());
    SimTK::MobilizedBody::Pin third(lower, SimTK::Transform(Vec3(0, -1, 0)), link,
                                    SimTK::Transform());
    SimTK::Constraint::Ball(matter.Ground(), Vec3(1.5, -1.2, 0), third, Vec3(0, -1, 0));
    auto* damper = new PinDamper(lower, 2e3);  // c / I = 2e4 1/s: stiff
    SimTK::Force::Custom(forces, damper);
    SimTK::State s = system.realizeTopology();
    upper.setOneQ(s, 0, -0.3);
    lower.setOneQ(s, 0, 0.9);
    third.setOneQ(s, 0, 0.6);
    system.realizeModel(s);
    system.realize(s, SimTK::Stage::Position);
    SimTK::Assembler(system).setAccuracy(1e-12).assemble(s);
    const double accuracy = 1e-4;
    ImplicitDampingIntegrator integ(system, {damper}, accuracy, 0, scheme);
    integ.initialize(s);
    for (int k = 1; k <= 200; ++k) {
        integ.stepTo(k * 0.01);
        ASSERT_LT(integ.getState().getQErr().normInf(), accuracy) << "t = " << k * 0.01;
    }
    EXPECT_GT(integ.getNumStepsTaken(), 0);
}

TEST(ImplicitDampingIntegrator, KeepsAClosedLoopClosed) {
    checkKeepsAClosedLoopClosed(ImplicitScheme::Ros34pw2);
}

TEST(ImplicitDampingIntegrator, KeepsAClosedLoopClosedWithTheAdditiveScheme) {
    checkKeepsAClosedLoopClosed(ImplicitScheme::Ark436L2SA);
}

// Fires once when the slider, pushed by a constant force from rest, passes x*.
class PassEvent : public SimTK::TriggeredEventHandler {
public:
    PassEvent(SimTK::MobilizedBody body, double x)
        : SimTK::TriggeredEventHandler(SimTK::Stage::Position), m_body(body), m_x(x) {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
    }
    SimTK::Real getValue(const SimTK::State& s) const override {
        return m_body.getOneQ(s, 0) - m_x;
    }
    void handleEvent(SimTK::State& s, SimTK::Real, bool& terminate) const override {
        times.push_back(s.getTime());
        terminate = false;
    }
    mutable std::vector<double> times;

private:
    SimTK::MobilizedBody m_body;
    double m_x;
};

void checkFiresAnEventAtItsTimeToTheLocalizationWindow(ImplicitScheme scheme) {
    testing::FreeSlider rig(2.0);
    SimTK::MultibodySystem& system = rig.system;
    SimTK::GeneralForceSubsystem& forces = rig.forces;
    const SimTK::MobilizedBody::Slider& slider = rig.slider;
    SimTK::Force::ConstantForce(forces, slider, Vec3(0), Vec3(8, 0, 0));  // a = 4 m/s^2
    auto* event = new PassEvent(slider, 0.5);
    system.addEventHandler(event);
    const double accuracy = 1e-4;
    ImplicitDampingIntegrator integ(system, {}, accuracy, 0, scheme);
    integ.initialize(system.realizeTopology());
    for (int k = 1; k <= 10; ++k) integ.stepTo(k * 0.1);
    ASSERT_EQ(event->times.size(), 1u);
    // x = a t^2 / 2 = 0.5 at t* = 0.5 s; the window is accuracy x 0.1 s x 0.1, and the motion is
    // a quadratic that the second-order steps integrate exactly.
    const double window = accuracy * system.getDefaultTimeScale() * 0.1;
    EXPECT_LE(event->times[0] - 0.5, window + 1e-12);
    EXPECT_GE(event->times[0] - 0.5, -1e-12);
    // The bracket's states, realized only to the trigger's Stage::Position.
    EXPECT_GT(integ.getNumPartialRealizations(), 0);
}

TEST(ImplicitDampingIntegrator, FiresAnEventAtItsTimeToTheLocalizationWindow) {
    checkFiresAnEventAtItsTimeToTheLocalizationWindow(ImplicitScheme::Ros34pw2);
}

TEST(ImplicitDampingIntegrator, FiresAnEventAtItsTimeToTheLocalizationWindowWithTheAdditiveScheme) {
    checkFiresAnEventAtItsTimeToTheLocalizationWindow(ImplicitScheme::Ark436L2SA);
}

// A push of `force` along the slider's x axis while its discrete variable is on.
class SwitchedPush : public SimTK::Force::Custom::Implementation {
public:
    SwitchedPush(const SimTK::GeneralForceSubsystem& forces, SimTK::MobilizedBody body,
                 double force)
        : m_forces(forces), m_body(body), m_force(force) {}
    void realizeTopology(SimTK::State& s) const override {
        m_on = s.allocateDiscreteVariable(m_forces.getMySubsystemIndex(), SimTK::Stage::Dynamics,
                                          new SimTK::Value<bool>(true));
    }
    void switchOff(SimTK::State& s) const {
        SimTK::Value<bool>::updDowncast(
            s.updDiscreteVariable(m_forces.getMySubsystemIndex(), m_on)) = false;
    }
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
        if (SimTK::Value<bool>::downcast(
                s.getDiscreteVariable(m_forces.getMySubsystemIndex(), m_on)))
            m_body.applyForceToBodyPoint(s, Vec3(0), Vec3(m_force, 0, 0), bodyForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    const SimTK::GeneralForceSubsystem& m_forces;
    SimTK::MobilizedBody m_body;
    double m_force;
    mutable SimTK::DiscreteVariableIndex m_on;
};

// Switches the push off when the slider passes x*, recording the state it was handed.
class ReleaseEvent : public SimTK::TriggeredEventHandler {
public:
    ReleaseEvent(SimTK::MobilizedBody body, const SwitchedPush& push, double x)
        : SimTK::TriggeredEventHandler(SimTK::Stage::Position), m_body(body), m_push(push), m_x(x) {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
    }
    SimTK::Real getValue(const SimTK::State& s) const override {
        return m_body.getOneQ(s, 0) - m_x;
    }
    void handleEvent(SimTK::State& s, SimTK::Real, bool& terminate) const override {
        t = s.getTime();
        x = m_body.getOneQ(s, 0);
        v = m_body.getOneU(s, 0);
        ++calls;
        m_push.switchOff(s);
        terminate = false;
    }
    mutable double t = 0, x = 0, v = 0;
    mutable int calls = 0;

private:
    SimTK::MobilizedBody m_body;
    const SwitchedPush& m_push;
    double m_x;
};

// The step with the event ends at the bracket's upper end and the handler's change of the law
// acts from there: on x = a t^2 / 2 (a = 4 m/s^2), which the steps and the interpolant
// reproduce, the handler gets x = 2 t_e^2 and v = 4 t_e at its time t_e (within the window after
// t* = 0.5 s), and from there the slider coasts, so at every later output x = x_e + v_e (t - t_e).
void checkHandsTheEventItsStateAndGoesOnFromIt(ImplicitScheme scheme) {
    testing::FreeSlider rig(2.0);
    SimTK::MultibodySystem& system = rig.system;
    SimTK::GeneralForceSubsystem& forces = rig.forces;
    const SimTK::MobilizedBody::Slider& slider = rig.slider;
    auto* push = new SwitchedPush(forces, slider, 8);
    SimTK::Force::Custom(forces, push);
    auto* event = new ReleaseEvent(slider, *push, 0.5);
    system.addEventHandler(event);
    const double accuracy = 1e-4;
    ImplicitDampingIntegrator integ(system, {}, accuracy, 0, scheme);
    integ.initialize(system.realizeTopology());
    const double window = accuracy * system.getDefaultTimeScale() * 0.1;
    for (int k = 1; k <= 10; ++k) {
        integ.stepTo(k * 0.1);
        const double t = k * 0.1, x = slider.getOneQ(integ.getState(), 0);
        if (t < 0.5) EXPECT_NEAR(x, 2 * t * t, 1e-9) << "t = " << t;
        if (t > 0.5 + window)
            EXPECT_NEAR(x, event->x + event->v * (t - event->t), 1e-9) << "t = " << t;
    }
    ASSERT_EQ(event->calls, 1);
    EXPECT_GE(event->t - 0.5, -1e-12);
    EXPECT_LE(event->t - 0.5, window + 1e-12);
    EXPECT_NEAR(event->x, 2 * event->t * event->t, 1e-9);
    EXPECT_NEAR(event->v, 4 * event->t, 1e-9);
}

TEST(ImplicitDampingIntegrator, HandsTheEventItsStateAndGoesOnFromIt) {
    checkHandsTheEventItsStateAndGoesOnFromIt(ImplicitScheme::Ros34pw2);
}

TEST(ImplicitDampingIntegrator, HandsTheEventItsStateAndGoesOnFromItWithTheAdditiveScheme) {
    checkHandsTheEventItsStateAndGoesOnFromIt(ImplicitScheme::Ark436L2SA);
}

// The state at each output time does not depend on the output times: every 1 ms against every
// 10 ms, the steps are the same (they cross the output times), the states at the common times
// identical, and the time is the output time exactly.
void checkOutputsAtTheirTimesWhateverTheOutputTimes(ImplicitScheme scheme) {
    SliderRig fine(1e4, 50), coarse(1e4, 50);
    ImplicitDampingIntegrator a(fine.system, {fine.element}, 1e-5, 0, scheme);
    ImplicitDampingIntegrator b(coarse.system, {coarse.element}, 1e-5, 0, scheme);
    a.initialize(fine.makeState());
    b.initialize(coarse.makeState());
    for (int k = 1; k <= 10; ++k) {
        for (int j = 1; j <= 10; ++j) {
            a.stepTo((10 * (k - 1) + j) * 1e-3);
            EXPECT_EQ(a.getState().getTime(), (10 * (k - 1) + j) * 1e-3);
        }
        b.stepTo(k * 1e-2);
        EXPECT_EQ(b.getState().getTime(), k * 1e-2);
        EXPECT_EQ(fine.getX(a.getState()), coarse.getX(b.getState())) << "t = " << k * 1e-2;
    }
    EXPECT_EQ(a.getNumStepsTaken(), b.getNumStepsTaken());
}

TEST(ImplicitDampingIntegrator, OutputsAtTheirTimesWhateverTheOutputTimes) {
    checkOutputsAtTheirTimesWhateverTheOutputTimes(ImplicitScheme::Ros34pw2);
}

TEST(ImplicitDampingIntegrator, OutputsAtTheirTimesWhateverTheOutputTimesWithTheAdditiveScheme) {
    checkOutputsAtTheirTimesWhateverTheOutputTimes(ImplicitScheme::Ark436L2SA);
}

// Steps of some 10 ms cross the 1 ms outputs (fewer steps than outputs), and every output, an
// interpolated state, is the analytic overdamped x(t) to the accuracy.
void checkInterpolatesTheOutputsThatStepsCross(ImplicitScheme scheme) {
    SliderRig rig(kStiffK, kStiffC);
    const double accuracy = 1e-4;
    ImplicitDampingIntegrator integ(rig.system, {rig.element}, accuracy, 0, scheme);
    integ.setFinalTime(0.5);
    integ.initialize(rig.makeState());
    for (int k = 1; k <= 500; ++k) {
        const double t = k * 1e-3;
        integ.stepTo(t);
        ASSERT_EQ(integ.getState().getTime(), t);
        ASSERT_NEAR(rig.getX(integ.getState()), calcOverdampedX(kStiffK, kStiffC, t), accuracy)
            << "t = " << t;
    }
    EXPECT_LT(integ.getNumStepsTaken(), 100);
    EXPECT_THROW(integ.stepTo(0.2), std::invalid_argument);  // before the last step's start
}

TEST(ImplicitDampingIntegrator, InterpolatesTheOutputsThatStepsCross) {
    checkInterpolatesTheOutputsThatStepsCross(ImplicitScheme::Ros34pw2);
}

TEST(ImplicitDampingIntegrator, InterpolatesTheOutputsThatStepsCrossWithTheAdditiveScheme) {
    checkInterpolatesTheOutputsThatStepsCross(ImplicitScheme::Ark436L2SA);
}

// Outputs that need no accelerations (setOutputStage(Stage::Dynamics)): the same steps and the
// same states and forces at every output time as with the default Stage::Acceleration; the
// interpolated ones (most: the steps cross the outputs) realized only to Stage::Dynamics, each one
// partial realization instead of a full one.
TEST(ImplicitDampingIntegrator, RealizesTheInterpolatedOutputsOnlyToTheOutputStage) {
    SliderRig full(kStiffK, kStiffC), partial(kStiffK, kStiffC);
    ImplicitDampingIntegrator a(full.system, {full.element}, 1e-4, 0);
    ImplicitDampingIntegrator b(partial.system, {partial.element}, 1e-4, 0);
    b.setOutputStage(SimTK::Stage::Dynamics);
    a.setFinalTime(0.1);
    b.setFinalTime(0.1);
    a.initialize(full.makeState());
    b.initialize(partial.makeState());
    long interpolated = 0;
    for (int k = 1; k <= 100; ++k) {
        a.stepTo(k * 1e-3);
        b.stepTo(k * 1e-3);
        const SimTK::State &sa = a.getState(), &sb = b.getState();
        ASSERT_EQ(sa.getSystemStage(), SimTK::Stage::Acceleration);
        if (sb.getSystemStage() < SimTK::Stage::Acceleration) {
            EXPECT_EQ(sb.getSystemStage(), SimTK::Stage::Dynamics);
            ++interpolated;
        }
        EXPECT_EQ(full.getX(sa), partial.getX(sb)) << "t = " << k * 1e-3;
        EXPECT_EQ(full.slider.getOneU(sa, 0), partial.slider.getOneU(sb, 0));
        EXPECT_EQ(full.system.getRigidBodyForces(sa, SimTK::Stage::Dynamics)[1][1],
                  partial.system.getRigidBodyForces(sb, SimTK::Stage::Dynamics)[1][1]);
    }
    EXPECT_GT(interpolated, 80);
    EXPECT_EQ(a.getNumStepsTaken(), b.getNumStepsTaken());
    EXPECT_EQ(a.getNumPartialRealizations(), 0);
    EXPECT_EQ(b.getNumPartialRealizations(), interpolated);
    EXPECT_EQ(a.getNumRealizations() - b.getNumRealizations(), interpolated);
}

}  // namespace
}  // namespace atb::sim
