// The muscle force element on analytic rigs: a muscle from a Ground point to a slider or a
// pendulum, with hand-computed forces, invariants and the state form against the closed form.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "muscle/closed_form.h"
#include "muscle/fatigue.h"
#include "muscle/muscle.h"

namespace atb::muscle {
namespace {

using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;

// A body (1 kg unless asked) on a slider along Ground x, a muscle from the Ground origin to the
// body's origin (so its length is the slider coordinate), no gravity unless asked.
struct SliderRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    MobilizedBody::Slider slider;
    const MuscleForceImpl* muscle = nullptr;
    const ClaspKnifeReflex* reflex = nullptr;

    SliderRig(MuscleForceConfig config, bool locked, double pullForce_N = 0, double mass_kg = 1)
        : slider(matter.Ground(), SimTK::Transform(),
                 SimTK::Body::Rigid(SimTK::MassProperties(mass_kg, Vec3(0), SimTK::UnitInertia(1))),
                 SimTK::Transform()) {
        config.path = {{matter.Ground(), Vec3(0)}, {slider, Vec3(0)}};
        const AddedMuscle added =
            addMuscle(system, forces, atb::body::addBodyKinematics(forces), config);
        muscle = &added.force;
        reflex = &added.reflex;
        if (locked) SimTK::Motion::Steady(slider, 0);
        if (pullForce_N != 0)
            SimTK::Force::ConstantForce(forces, slider, Vec3(0), Vec3(pullForce_N, 0, 0));
        system.realizeTopology();
    }

    State makeState(double length_m) const {
        State s = system.getDefaultState();
        slider.setOneQ(s, 0, length_m);
        muscle->initializeState(s);
        return s;
    }
};

MuscleForceConfig makeConfig(double fscale_N, double rest_length_m, bool recruited) {
    MuscleForceConfig c;
    c.id = "test_muscle";
    c.fscale_N = fscale_N;
    c.rest_length_m = rest_length_m;
    c.start_recruited = recruited;
    c.command = RecruitmentCommand{0.5, 1.0, 0.1, 0.0};
    return c;
}

State integrate(const SimTK::MultibodySystem& system, const State& initial, double t_end,
                double accuracy = 1e-8) {
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(initial);
    ts.stepTo(t_end);
    State s = integ.getState();
    system.realize(s, SimTK::Stage::Dynamics);
    return s;
}

// Verify the force at a known strain: recruited (n = 1, g = 1), at rest, 10 % stretched.
// By hand (docs/muscle-model.md section 2): f_pe = 0.0016296 (e^0.76616 - 1) = 0.0018773; f_l(0.1)
// = 0.32 + 0.71 e^-0.1112 sin(3.722 x 0.444) = 0.95509; f_v(0) = 1.005730; f_q(1) = 0.987983; u(1)
// = 1; f = f_pe + f_q f_l f_v = 0.95089, F = 200 N x f.
TEST(MuscleForce, HandComputedForceOnLockedSlider) {
    SliderRig rig(makeConfig(200.0, 0.2, true), true);
    State s = rig.makeState(0.22);
    rig.system.realize(s, SimTK::Stage::Dynamics);
    const MuscleDynamics& d = rig.muscle->getDynamics(s);
    EXPECT_NEAR(d.strain, 0.1, 1e-12);
    const double f_pe = 0.0016296 * (std::exp(7.6616 * 0.1) - 1);
    const double f_l = 0.32 + 0.71 * std::exp(-1.112 * 0.1) * std::sin(3.722 * (0.1 + 0.344));
    const double f_q = (0.005 + 82.63) / (1 + 82.63);
    const double expected = f_pe + f_q * f_l * 1.005730;
    EXPECT_NEAR(d.f, expected, 1e-6);
    EXPECT_NEAR(d.force_N, 200.0 * expected, 2e-4);

    // The force pulls the slider body towards the Ground origin (-x).
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(rig.matter.getNumBodies(),
                                                 SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particles;
    SimTK::Vector mobility(s.getNU(), 0.0);
    rig.muscle->calcForce(s, bodyForces, particles, mobility);
    EXPECT_NEAR(bodyForces[rig.slider.getMobilizedBodyIndex()][1][0], -d.force_N, 1e-9);
    EXPECT_NEAR(bodyForces[0][1][0], d.force_N, 1e-9);
}

// Verify that a path with a via point on a third body applies forces that sum to zero and
// moments (about the Ground origin) that sum to zero: the muscle is internal to the system.
TEST(MuscleForce, ForcesAreEqualAndOpposite) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, Vec3(0), SimTK::UnitInertia(0.1)));
    MobilizedBody::Free a(matter.Ground(), SimTK::Transform(Vec3(0, 0, 0)), body,
                          SimTK::Transform());
    MobilizedBody::Free b(matter.Ground(), SimTK::Transform(Vec3(0.3, 0.1, 0)), body,
                          SimTK::Transform());
    MobilizedBody::Free c(matter.Ground(), SimTK::Transform(Vec3(0.5, -0.2, 0.1)), body,
                          SimTK::Transform());
    MuscleForceConfig config = makeConfig(500.0, 0.5, true);
    config.path = {{a, Vec3(0.02, 0, 0)}, {b, Vec3(0, 0.03, 0)}, {c, Vec3(0, 0, -0.01)}};
    const MuscleForceImpl& m =
        addMuscle(system, forces, atb::body::addBodyKinematics(forces), config).force;
    system.realizeTopology();
    State s = system.getDefaultState();
    m.initializeState(s);
    system.realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter.getNumBodies(),
                                                 SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particles;
    SimTK::Vector mobility(s.getNU(), 0.0);
    m.calcForce(s, bodyForces, particles, mobility);
    Vec3 force(0), moment(0);
    for (int i = 0; i < matter.getNumBodies(); ++i) {
        const MobilizedBody& mb = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(i));
        force += bodyForces[i][1];
        // bodyForces hold the moment about the body origin; shift it to the Ground origin.
        moment += bodyForces[i][0] + mb.getBodyOriginLocation(s) % bodyForces[i][1];
    }
    EXPECT_GT(m.getDynamics(s).force_N, 100.0);
    EXPECT_LT(force.norm(), 1e-10);
    EXPECT_LT(moment.norm(), 1e-10);
}

// A 1 kg bob on a 0.3 m massless-rod pendulum (pin at the Ground origin) under gravity, with a
// muscle from a Ground point to the bob as the only non-conservative element: along the run,
// KE + PE - W stays constant, where W is the muscle's work state.
TEST(MuscleForce, PowerBalanceOnPendulum) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::Gravity(forces, matter, Vec3(0, -9.81, 0));
    const SimTK::Body::Rigid bob(SimTK::MassProperties(1.0, Vec3(0), SimTK::UnitInertia(1e-3)));
    MobilizedBody::Pin pendulum(matter.Ground(), SimTK::Transform(), bob,
                                SimTK::Transform(Vec3(0, 0.3, 0)));
    MuscleForceConfig config = makeConfig(30.0, 0.25, false);
    config.path = {{matter.Ground(), Vec3(0.2, 0.1, 0)}, {pendulum, Vec3(0)}};
    const MuscleForceImpl& m =
        addMuscle(system, forces, atb::body::addBodyKinematics(forces), config).force;
    system.realizeTopology();
    State s0 = system.getDefaultState();
    pendulum.setOneQ(s0, 0, 0.6);
    m.initializeState(s0);
    system.realize(s0, SimTK::Stage::Dynamics);
    const double e0 = system.calcEnergy(s0);

    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-10);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s0);
    double maxWork = 0;
    for (int k = 1; k <= 50; ++k) {
        ts.stepTo(0.02 * k);
        const State& s = integ.getState();
        system.realize(s, SimTK::Stage::Dynamics);
        maxWork = std::max(maxWork, std::abs(m.getWork(s)));
        EXPECT_NEAR(system.calcEnergy(s) - m.getWork(s), e0, 1e-6 * std::abs(e0))
            << "t = " << s.getTime();
    }
    EXPECT_GT(maxWork, 0.1);  // the muscle did real work, so the check has teeth
}

// Verify that a moving recruitment the event finds past its command holds there: the event is
// localized up to a window (accuracy x 10 ms) after the crossing, 50 us (5e-4 of the ramp at
// RECTIM 0.1 s) at accuracy 5e-3, and turning it back made it chatter about its command. A
// command that jumps below a rising recruitment (inhibition) still turns it back, at its ramp.
TEST(MuscleForce, RecruitmentPastItsCommandAtTheEventHoldsOnIt) {
    MuscleForceConfig config = makeConfig(100.0, 0.2, false);
    config.inhibited_from_s = 0.5;
    SliderRig rig(config, true);
    State s = rig.makeState(0.2);
    ASSERT_EQ(s.getNZ(), 6);  // the muscle's states only, recruitment first
    ASSERT_EQ(rig.muscle->getRecruitmentDirection(s), 1);
    s.updTime() = 0.10005;
    s.updZ()[0] = 1 + 5e-4;
    ASSERT_EQ(rig.muscle->getRawRecruitment(s), 1 + 5e-4);
    rig.muscle->updateRecruitmentDirection(s);
    EXPECT_EQ(rig.muscle->getRecruitmentDirection(s), 0);
    EXPECT_EQ(rig.muscle->getRawRecruitment(s), 1.0);

    State inhibited = rig.makeState(0.2);
    inhibited.updTime() = 0.5;
    inhibited.updZ()[0] = 0.5;
    rig.muscle->updateRecruitmentDirection(inhibited);
    EXPECT_EQ(rig.muscle->getRecruitmentDirection(inhibited), -1);
    EXPECT_EQ(rig.muscle->getRawRecruitment(inhibited), 0.5);
}

// Verify the states stay within their bounds from rest through full recruitment, to within ten
// times the integrator's accuracy (RK-Merson's local error control lets the exponential
// approach at the end of the ramp overshoot by a few 1e-6 at accuracy 1e-6).
TEST(MuscleForce, StatesStayWithinBounds) {
    SliderRig rig(makeConfig(100.0, 0.2, false), false);
    SimTK::RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-6);
    SimTK::TimeStepper ts(rig.system, integ);
    ts.initialize(rig.makeState(0.2));
    for (int k = 1; k <= 60; ++k) {
        ts.stepTo(0.005 * k);
        const State& s = integ.getState();
        constexpr double kAccuracy = 1e-5;
        EXPECT_GE(rig.muscle->getRawRecruitment(s), -kAccuracy);
        EXPECT_LE(rig.muscle->getRawRecruitment(s), 1.0 + kAccuracy);
        EXPECT_GE(rig.muscle->getActivation(s), -kAccuracy);
        EXPECT_LE(rig.muscle->getActivation(s), 1.0 + kAccuracy);
        EXPECT_GE(rig.muscle->getFatigueDose(s), 0.0);
    }
}

// Verify the state form reproduces the report's closed form where docs/muscle-model.md section 4
// says it must: during the linear recruitment ramp n(t) = t/RECTIM, and once recruitment and
// activation have settled the force equals the closed form's.
TEST(MuscleForce, StateFormMatchesClosedForm) {
    const MuscleForceConfig config = makeConfig(100.0, 0.2, false);
    SliderRig rig(config, true);
    const State ramp = integrate(rig.system, rig.makeState(0.2), 0.05);
    EXPECT_NEAR(rig.muscle->getDynamics(ramp).n, calcRecruitmentClosedForm(0.05, config.command),
                1e-9);
    const State settled = integrate(rig.system, rig.makeState(0.2), 1.0);
    const ClosedFormResult closed =
        evaluateClosedForm(MuscleVariant::Freivalds, config.command, 1.0, 0, 0);
    EXPECT_NEAR(rig.muscle->getDynamics(settled).f, closed.f, 1e-6);
}

// With a constant force from t = 0 (recruited start, locked length), the fatigue dose reaches 1
// at eq. 55's endurance time, and the force then follows eq. 56.
TEST(MuscleForce, EnduranceAndDecayFollowEquations55And56) {
    SliderRig rig(makeConfig(100.0, 0.2, true), true);
    const State s0 = rig.makeState(0.2);
    rig.system.realize(s0, SimTK::Stage::Dynamics);
    const double f0 = rig.muscle->getDynamics(s0).f;
    const double tEnd = calcEnduranceTime(f0);
    EXPECT_NEAR(tEnd, 1236.5 / std::pow(100 * f0 - 15, 0.618) - 72.5, 1e-9);
    const State atEnd = integrate(rig.system, s0, tEnd, 1e-9);
    EXPECT_NEAR(rig.muscle->getFatigueDose(atEnd), 1.0, 1e-6);
    const State later = integrate(rig.system, s0, tEnd + 90.0, 1e-9);
    const double minutes = 1.5;
    EXPECT_NEAR(rig.muscle->getDynamics(later).f,
                f0 * (98.1 - 23.9 * minutes + 1.9 * minutes * minutes) / 100, 1e-5);
}

// Verify the clasp-knife latch: a 100 kg slider pulled at 43 m/s^2 (the muscle's < 1 N hardly
// slows it) stretches a passive
// muscle (l0 = 0.1 m) so that its damping force rises at k = 0.139 a / l0 = 60 FMAX/s. The
// filtered estimate k (1 - exp(-t/tau_f)) crosses 50 /s at t* = tau_f ln(k/(k - 50)) = 8.96 ms.
// The latch must fire exactly once, near t*, and the force is 0 afterwards.
TEST(MuscleForce, ClaspKnifeLatchFiresOnceNearAnalyticTime) {
    MuscleForceConfig config = makeConfig(1.0, 0.1, false);
    config.command = RecruitmentCommand{1e-6, 0.0, 0.1, 0.0};
    const double a = 60.0 * 0.1 / 0.139;
    SliderRig rig(config, false, 100.0 * a, 100.0);
    const double tStar = 0.005 * std::log(60.0 / 10.0);
    SimTK::RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(rig.system, integ);
    ts.initialize(rig.makeState(0.1));
    ts.stepTo(tStar - 3e-4);
    EXPECT_FALSE(rig.muscle->isLatched(integ.getState()));
    ts.stepTo(tStar + 3e-4);
    EXPECT_TRUE(rig.muscle->isLatched(integ.getState()));
    EXPECT_NEAR(rig.muscle->getLatchTime(integ.getState()), tStar, 2e-4);
    ts.stepTo(0.05);
    const State& s = integ.getState();
    rig.system.realize(s, SimTK::Stage::Dynamics);
    EXPECT_EQ(rig.reflex->getNumberOfTrips(), 1);
    EXPECT_EQ(rig.muscle->getDynamics(s).force_N, 0.0);
}

}  // namespace
}  // namespace atb::muscle
