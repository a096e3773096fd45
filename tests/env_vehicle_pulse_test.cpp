// The vehicle pulse as an inertial load (ATB C cards; docs/simbody-notes.md section 2): a free
// body against the analytic double integral of -a(t), and the equivalence principle on a
// pendulum chain.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "env/vehicle_pulse.h"
#include "model/input_error.h"

namespace atb::env {
namespace {

using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

constexpr double kG = 9.80665;

VehiclePulse makePulse(const Vector3& direction_G, const Function1D& acceleration) {
    VehiclePulse pulse;
    pulse.direction_G = direction_G;
    pulse.acceleration = {"test_pulse", acceleration};
    return pulse;
}

// The lat2g-like table: a(0) = 0, a linear ramp to 2 g at 10 ms, then held at 2 g.
constexpr double kRampTime_s = 0.01;
constexpr double kPeak_m_per_s2 = 2 * kG;

Function1D makeRampTable() {
    Function1D f;
    f.kind = Function1D::Kind::Table;
    f.points = {{0, 0}, {kRampTime_s, kPeak_m_per_s2}};
    return f;
}

Function1D makeConstant(double value) {
    Function1D f;
    f.constant = value;
    return f;
}

// The vehicle's speed and travel along its direction for the ramp table, starting at rest:
//     t <= T:  v = A t^2 / (2T),            x = A t^3 / (6T);
//     t >  T:  v = A T/2 + A (t - T),       x = A T^2/6 + A T/2 (t - T) + A (t - T)^2/2.
double calcRampSpeed(double t) {
    const double A = kPeak_m_per_s2, T = kRampTime_s;
    return t <= T ? A * t * t / (2 * T) : A * T / 2 + A * (t - T);
}

double calcRampTravel(double t) {
    const double A = kPeak_m_per_s2, T = kRampTime_s;
    if (t <= T) return A * t * t * t / (6 * T);
    const double d = t - T;
    return A * T * T / 6 + A * T / 2 * d + A * d * d / 2;
}

TEST(VehiclePulse, AccelerationIsTableValueAlongUnitDirection) {
    const VehiclePulse pulse = makePulse({1, 2, -2}, makeRampTable());  // |d| = 3
    const Vec3 a_G = calcVehicleAcceleration(pulse, 0.005);
    const Vec3 expected_G = 0.5 * kPeak_m_per_s2 * Vec3(1, 2, -2) / 3;
    EXPECT_LT((a_G - expected_G).norm(), 1e-12);
    EXPECT_EQ(calcVehicleAcceleration(pulse, 0.0), Vec3(0));
    const Vec3 held_G = kPeak_m_per_s2 * Vec3(1, 2, -2) / 3;
    EXPECT_LT((calcVehicleAcceleration(pulse, 0.3) - held_G).norm(), 1e-12);
    EXPECT_THROW(calcVehicleAcceleration(makePulse({0, 0, 0}, makeRampTable()), 0.0), InputError);
}

// Verify a free 3 kg body (centre of mass off its origin, no gravity) released at rest moves
// relative to the vehicle as minus the vehicle's own travel along the pulse direction, in
// position and velocity, and does not start to turn (the load acts at the centre of mass).
TEST(VehiclePulse, FreeBodyMovesAsDoubleIntegralOfMinusAcceleration) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const Vec3 p_B_com(0.1, -0.05, 0.02);
    const SimTK::Inertia I_B = SimTK::Inertia(0.1, 0.2, 0.15).shiftFromMassCenter(p_B_com, 3.0);
    const SimTK::Body::Rigid rigid(SimTK::MassProperties(3.0, p_B_com, I_B));  // I about B's origin
    MobilizedBody::Free body(matter.Ground(), Transform(SimTK::Rotation(0.4, SimTK::XAxis)), rigid,
                             Transform());
    const Vector3 direction{1, 2, -2};
    const VehiclePulse pulse = makePulse(direction, makeRampTable());
    SimTK::Force::Custom(
        forces, new VehiclePulseForce(forces, atb::body::addBodyKinematics(forces), pulse));
    State s0 = system.realizeTopology();
    system.realize(s0, SimTK::Stage::Position);
    const Vec3 p_G_com0 = body.findStationLocationInGround(s0, p_B_com);
    const Vec3 u_G = Vec3(1, 2, -2) / 3;

    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-10);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s0);
    for (double t : {0.004, 0.01, 0.02, 0.05, 0.1, 0.2}) {
        ts.stepTo(t);
        const State& s = integ.getState();
        system.realize(s, SimTK::Stage::Velocity);
        const Vec3 p_G_com = body.findStationLocationInGround(s, p_B_com);
        const Vec3 v_G_com = body.findStationVelocityInGround(s, p_B_com);
        EXPECT_LT((p_G_com - p_G_com0 + calcRampTravel(t) * u_G).norm(), 1e-7) << "t = " << t;
        EXPECT_LT((v_G_com + calcRampSpeed(t) * u_G).norm(), 1e-7) << "t = " << t;
        EXPECT_LT(body.getBodyAngularVelocity(s).norm(), 1e-9) << "t = " << t;
    }
}

// A double pendulum in the x-y plane: two 0.4 m links on Simbody pins (about z), the first from
// Ground at the origin, each link's centre of mass at its middle, starting from rest at
// q = (0.3, -0.5) rad. Gravity g_G acts on it and, if asked, the vehicle pulse.
struct PendulumChain {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    MobilizedBody::Pin upper;
    MobilizedBody::Pin lower;

    PendulumChain(const Vec3& g_G, const VehiclePulse* pulse)
        : upper(matter.Ground(), Transform(), makeLink(1.5), Transform(Vec3(0, 0.2, 0))),
          lower(upper, Transform(Vec3(0, -0.2, 0)), makeLink(1.0), Transform(Vec3(0, 0.2, 0))) {
        SimTK::Force::Gravity(forces, matter, g_G);
        if (pulse)
            SimTK::Force::Custom(forces, new VehiclePulseForce(
                                             forces, atb::body::addBodyKinematics(forces), *pulse));
        system.realizeTopology();
    }

    static SimTK::Body::Rigid makeLink(double mass_kg) {
        const SimTK::Inertia I_com(mass_kg * 0.4 * 0.4 / 12 * Vec3(1, 0.05, 1));
        return SimTK::Body::Rigid(SimTK::MassProperties(mass_kg, Vec3(0), I_com));
    }

    // The joint angles at every 1 ms output over 1 s.
    std::vector<SimTK::Vec2> calcAngleHistory() const {
        State s0 = system.getDefaultState();
        upper.setOneQ(s0, 0, 0.3);
        lower.setOneQ(s0, 0, -0.5);
        SimTK::RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-9);
        SimTK::TimeStepper ts(system, integ);
        ts.initialize(s0);
        std::vector<SimTK::Vec2> history;
        for (int k = 1; k <= 1000; ++k) {
            ts.stepTo(0.001 * k);
            const State& s = integ.getState();
            history.emplace_back(upper.getOneQ(s, 0), lower.getOneQ(s, 0));
        }
        return history;
    }
};

// Verify the equivalence principle: the chain under ordinary gravity and a constant 2 g lateral
// pulse (+x) swings exactly as the same chain under the equivalent gravity field g - a, with no
// pulse (joint angles at every output to 1e-8 rad).
TEST(VehiclePulse, LateralPulseEqualsEquivalentGravity) {
    const Vec3 g_G(0, -kG, 0);
    const Vec3 a_G(2 * kG, 0, 0);
    const VehiclePulse pulse = makePulse({1, 0, 0}, makeConstant(2 * kG));
    const PendulumChain inVehicle(g_G, &pulse);
    const PendulumChain inField(g_G - a_G, nullptr);
    const std::vector<SimTK::Vec2> a = inVehicle.calcAngleHistory();
    const std::vector<SimTK::Vec2> b = inField.calcAngleHistory();
    double largestSwing = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_NEAR(a[k][0], b[k][0], 1e-8) << "output " << k;
        EXPECT_NEAR(a[k][1], b[k][1], 1e-8) << "output " << k;
        largestSwing = std::max(largestSwing, std::abs(a[k][0] - 0.3));
    }
    EXPECT_GT(largestSwing, 0.5);  // the pendulum moved a lot, so the comparison has teeth
}

}  // namespace
}  // namespace atb::env
