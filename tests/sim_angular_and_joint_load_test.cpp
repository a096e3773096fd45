// outputs.angular (ATB H.4, H.5) and outputs.joint_loads (ATB H.9) on two-segment rigs with hand
// values: segments spinning steadily about a shared principal axis, a tumbling pair whose relative
// angular acceleration must be the rate of its relative angular velocity, pendulums hanging, held
// horizontal, released, and sprung (on a joint mobilizer and on a joint closed by constraints),
// and a joint met from its distal side.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/input_error.h"
#include "sim/model_system.h"
#include "sim/output_sampler.h"
#include "sim/simulation.h"
#include "support/built_body_rig.h"
#include "support/simulation_result_helpers.h"

namespace atb::sim {
namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;
constexpr double kMassB_kg = 2.0;
constexpr double kIyyB_kgm2 = 0.02;
constexpr double kArmB_m = 0.3;  // from the joint to B's centre of mass, along B's x

double deg(double d) { return d * kPi / 180; }

// A (base) and B joined by pin J about the joint y axis (joint axes parallel to both segment
// frames), J at (0.2, 0, 0.1) in A and (-kArmB_m, 0, 0) in B; no springs, no gravity.
Experiment makePair() {
    Experiment e;
    e.name = "pair";
    e.source_file = "pair.yaml";
    e.body.segments = {test::makeSegment("A", 5.0, {0.04, 0.05, 0.06}),
                       test::makeSegment("B", kMassB_kg, {0.01, kIyyB_kgm2, 0.03})};
    Joint j = test::makeJoint("J", "A", "B", JointType::Pin, {0.2, 0, 0.1}, {-kArmB_m, 0, 0});
    j.number = 1;
    e.body.joints = {j};
    e.selection.segments = {"A", "B"};
    e.selection.base = "A";
    e.loading.gravity_G_m_per_s2 = {0, 0, 0};
    e.simulation.duration_s = 0.05;
    e.simulation.output_interval_s = 0.001;
    e.simulation.accuracy = 1e-9;
    return e;
}

// The pair with A welded to the vehicle, B pitched by `pitch_deg` (-90: hanging), under gravity.
Experiment makePendulum(double pitch_deg) {
    Experiment e = makePair();
    e.loading.gravity_G_m_per_s2 = {0, 0, kG};  // Ground z down
    e.posture.segments["B"].ypr_rad = {0, deg(pitch_deg), 0};
    e.joint_loads = {{"J", kVehicleReference}, {"J", "B"}, {"J", "A"}};
    return e;
}

using testing::getValue;
using testing::runToTheEnd;

SimTK::Vec3 getVec3(const SimulationResult& r, std::size_t row, const std::string& prefix) {
    return {getValue(r, row, prefix + "x"), getValue(r, row, prefix + "y"),
            getValue(r, row, prefix + "z")};
}

void expectNear(const SimTK::Vec3& actual, const SimTK::Vec3& expected, double tolerance,
                const std::string& what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], tolerance) << what << "[" << i << "]";
}

// Verify two bodies joined at their common centre of mass, each spinning about its own principal
// y axis (the pin axis, A yawed 30 deg, B pitched 40 deg on the pin), keep their rates: B turns at
// 5 - 2 = 3 rad/s about A's y relative to A, at 5 rad/s about Rz(30 deg) y = (-sin 30, cos 30, 0)
// relative to the vehicle, and neither accelerates. Their orientations (ATB yaw, pitch, roll,
// H.6): B in A is the pitch 40 deg + 3 t rad, B in the vehicle Rz(30 deg) Ry(40 deg + 5 t rad),
// A in B the pitch -(40 deg + 3 t rad). A point 0.1 m out along B's x circles the pin: seen in A
// at 3 rad/s (speed 0.3 m/s, centripetal 0.9 m/s^2, in A's x-z plane), in the vehicle at 5 rad/s
// (0.5 m/s, 2.5 m/s^2).
TEST(AngularOutputs, SteadySpinsAboutThePinAxis) {
    Experiment e = makePair();
    e.body.joints[0].p_P_J_m = {0, 0, 0};
    e.body.joints[0].p_D_J_m = {0, 0, 0};
    e.selection.base_joint = BaseJoint::Free;
    e.posture.segments["A"] = {{deg(30), 0, 0}, {0, 2, 0}};
    e.posture.segments["B"] = {{deg(30), deg(40), 0}, {0, 5, 0}};
    e.angular_outputs = {{"B", "A"}, {"B", kVehicleReference}, {"A", "B"}};
    e.point_outputs = {{"tip_in_A", "B", {0.1, 0, 0}, "A"}, {"tip", "B", {0.1, 0, 0}}};
    const SimulationResult r = runToTheEnd(e);
    for (std::size_t i = 0; i < r.series.rows.size(); ++i) {
        expectNear(getVec3(r, i, "angular.B.A.w"), {0, 3, 0}, 1e-9, "w_AB");
        expectNear(getVec3(r, i, "angular.B.vehicle.w"),
                   {-5 * std::sin(deg(30)), 5 * std::cos(deg(30)), 0}, 1e-9, "w_GB");
        expectNear(getVec3(r, i, "angular.A.B.w"), {0, -3, 0}, 1e-9, "w_BA");
        expectNear(getVec3(r, i, "angular.B.A.al"), {0, 0, 0}, 1e-9, "alpha_AB");
        expectNear(getVec3(r, i, "angular.B.vehicle.al"), {0, 0, 0}, 1e-9, "alpha_GB");
        const double t = getValue(r, i, "time");
        const auto getYpr = [&](const std::string& prefix) {
            return SimTK::Vec3(getValue(r, i, prefix + "yaw_deg"),
                               getValue(r, i, prefix + "pitch_deg"),
                               getValue(r, i, prefix + "roll_deg"));
        };
        const double toDeg = 180 / kPi;
        expectNear(getYpr("angular.B.A."), {0, 40 + 3 * t * toDeg, 0}, 1e-7, "ypr_AB");
        expectNear(getYpr("angular.B.vehicle."), {30, 40 + 5 * t * toDeg, 0}, 1e-7, "ypr_GB");
        expectNear(getYpr("angular.A.B."), {0, -(40 + 3 * t * toDeg), 0}, 1e-7, "ypr_BA");
        const SimTK::Vec3 p_A = getVec3(r, i, "point.tip_in_A.");
        EXPECT_NEAR(p_A.norm(), 0.1, 1e-9);
        EXPECT_NEAR(p_A[1], 0, 1e-9);
        EXPECT_NEAR(getVec3(r, i, "point.tip_in_A.v").norm(), 0.3, 1e-7);
        EXPECT_NEAR(getVec3(r, i, "point.tip_in_A.a").norm(), 0.9, 1e-6);
        EXPECT_NEAR(getVec3(r, i, "point.tip.v").norm(), 0.5, 1e-7);
        EXPECT_NEAR(getVec3(r, i, "point.tip.a").norm(), 2.5, 1e-6);
    }
}

// Verify, for a free pair tumbling about all axes, that the relative angular acceleration is the
// rate of the relative angular velocity columns (central differences, O(h^2) = 1e-6 of the
// rates here), and that this differs from the bare difference of the absolute accelerations by
// the transport term w_GA x w_GB, which is large in this rig (so the test can tell the two apart).
TEST(AngularOutputs, RelativeAccelerationIsTheRateOfTheRelativeVelocity) {
    Experiment e = makePair();
    e.selection.base_joint = BaseJoint::Free;
    e.posture.segments["A"] = {{deg(10), deg(20), deg(30)}, {1, 2, 3}};
    e.posture.segments["B"] = {{deg(10), deg(20), deg(30)}, {1, 6, 3}};
    e.angular_outputs = {{"B", "A"}, {"A", kVehicleReference}, {"B", kVehicleReference}};
    const SimulationResult r = runToTheEnd(e);
    const double h = e.simulation.output_interval_s;
    double largestTransport = 0;
    for (std::size_t i = 1; i + 1 < r.series.rows.size(); ++i) {
        const SimTK::Vec3 rate =
            (getVec3(r, i + 1, "angular.B.A.w") - getVec3(r, i - 1, "angular.B.A.w")) / (2 * h);
        expectNear(getVec3(r, i, "angular.B.A.al"), rate, 2e-3,
                   "alpha_AB at row " + std::to_string(i));
        const SimTK::Vec3 transport =
            getVec3(r, i, "angular.A.vehicle.w") % getVec3(r, i, "angular.B.vehicle.w");
        largestTransport = std::max(largestTransport, transport.norm());
    }
    EXPECT_GT(largestTransport, 5.0);
}

// The pendulum's joint as a mobilizer from A welded to the vehicle (tree), or closed by
// constraints: A fixed in the vehicle and B a free base held only by the closing Ball (and
// ConstantAngle, or Weld when locked) constraints. Both must report the same loads.
class JointLoadsBothWays : public ::testing::TestWithParam<bool> {
protected:
    static Experiment makeRig(double pitch_deg) {
        Experiment e = makePendulum(pitch_deg);
        if (!GetParam()) return e;
        e.selection.base = "B";
        e.selection.base_joint = BaseJoint::Free;
        e.environment.fixed_segments = {"A"};
        return e;
    }
};

// Verify a pendulum hanging at rest under its pin: the joint holds B's weight, m g up (-z in the
// vehicle, -x towards the joint in B's axes), with no moment.
TEST_P(JointLoadsBothWays, HangingPendulumCarriesItsWeight) {
    const Experiment e = makeRig(-90);
    const ModelSystem model(e);
    EXPECT_EQ(model.getBody().findJoint(model.getExperiment().body.joints[0])->closing, GetParam());
    const SimulationResult r = runToTheEnd(e);
    const double w = kMassB_kg * kG;
    for (std::size_t i = 0; i < r.series.rows.size(); ++i) {
        expectNear(getVec3(r, i, "joint_load.J.vehicle.f"), {0, 0, -w}, 1e-9, "F_G");
        expectNear(getVec3(r, i, "joint_load.J.B.f"), {-w, 0, 0}, 1e-9, "F_B");
        expectNear(getVec3(r, i, "joint_load.J.vehicle.m"), {0, 0, 0}, 1e-9, "M_G");
    }
}

// Verify a locked joint holding B horizontal: the force is the weight, m g up, and the moment
// balances gravity's about the joint centre, r x m g = (l, 0, 0) x (0, 0, m g) = (0, -l m g, 0),
// so the joint applies (0, l m g, 0).
TEST_P(JointLoadsBothWays, LockedJointHoldsAHorizontalPendulum) {
    Experiment e = makeRig(0);
    e.selection.locked_joints = {"J"};
    const SimulationResult r = runToTheEnd(e);
    const double w = kMassB_kg * kG;
    for (std::size_t i = 0; i < r.series.rows.size(); ++i) {
        expectNear(getVec3(r, i, "joint_load.J.vehicle.f"), {0, 0, -w}, 1e-9, "F_G");
        expectNear(getVec3(r, i, "joint_load.J.vehicle.m"), {0, kArmB_m * w, 0}, 1e-9, "M_G");
    }
}

// Verify a free pin released with B horizontal at rest: B starts turning at alpha = m g l / I_p
// (I_p = I_yy + m l^2 about the pin), its centre falling at alpha l, so the pin carries
// m g - m alpha l = m g I_yy / I_p; a free pin passes no moment.
TEST_P(JointLoadsBothWays, ReleasedPendulumUnloadsThePin) {
    const SimulationResult r = runToTheEnd(makeRig(0));
    const double I_p = kIyyB_kgm2 + kMassB_kg * kArmB_m * kArmB_m;
    expectNear(getVec3(r, 0, "joint_load.J.vehicle.f"), {0, 0, -kMassB_kg * kG * kIyyB_kgm2 / I_p},
               1e-9, "F_G");
    expectNear(getVec3(r, 0, "joint_load.J.vehicle.m"), {0, 0, 0}, 1e-9, "M_G");
}

// Verify the joint's own torque is part of the load: with a flexure spring of 5 N m/rad, B
// hanging is 90 deg from its neutral, and the moment about the pin axis (A's y) is the spring's
// torque on B, the joint's passive_torque column, 5 pi / 2 N m, the constraint passing none.
TEST_P(JointLoadsBothWays, MomentAboutThePinIsTheJointsPassiveTorque) {
    Experiment e = makeRig(-90);
    e.body.joints[0].flexure.k1_Nm_per_rad = 5;
    const SimulationResult r = runToTheEnd(e);
    EXPECT_NEAR(getValue(r, 0, "joint.J.passive_torque"), 5 * kPi / 2, 1e-9);
    for (std::size_t i = 0; i < r.series.rows.size(); ++i)
        EXPECT_NEAR(getValue(r, i, "joint_load.J.A.my"), getValue(r, i, "joint.J.passive_torque"),
                    1e-9);
}

INSTANTIATE_TEST_SUITE_P(JointLoads, JointLoadsBothWays, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                             return info.param ? std::string("ClosedByConstraints")
                                               : std::string("Mobilizer");
                         });

// Verify a joint met from its distal side (B welded as the base, A hanging on a reversed, locked
// mobilizer) reports the load on B, equal and opposite to what holds A: A's weight pushes down
// on B, (0, 0, m_A g), and A's centre 0.2 m behind the joint, at r = (-0.2, 0, -0.1) from it,
// needs (0, -0.2 m_A g, 0) from the joint, so B gets (0, 0.2 m_A g, 0).
TEST(JointLoads, ReversedJointReportsTheLoadOnItsDistalSegment) {
    Experiment e = makePendulum(0);
    e.selection.base = "B";
    e.selection.locked_joints = {"J"};
    const SimulationResult r = runToTheEnd(e);
    const double w_A = 5.0 * kG;
    for (std::size_t i = 0; i < r.series.rows.size(); ++i) {
        expectNear(getVec3(r, i, "joint_load.J.vehicle.f"), {0, 0, w_A}, 1e-9, "F_G");
        expectNear(getVec3(r, i, "joint_load.J.vehicle.m"), {0, 0.2 * w_A, 0}, 1e-9, "M_G");
    }
}

// Verify implicit_damping's outputs, most interpolated inside its steps, carry the accelerations
// of their own states: the pendulum released from horizontal, at pitch p (about the pin's y axis)
// on its way down, turns at alpha_y = -m g l cos p / I_p at every output. Without the columns of
// accelerations the same run realizes its outputs only to Stage::Dynamics (partial realizations)
// and its angles are the same.
long getPartialRealizations(const SimulationResult& r) {
    return r.statistics.work.implicit_damping->partial_realizations.getTotal();
}

TEST(AngularOutputs, ImplicitDampingOutputsCarryTheAccelerationsOfTheirStates) {
    Experiment e = makePendulum(0);
    e.simulation.integrator = IntegratorKind::ImplicitDamping;
    e.simulation.accuracy = 1e-4;
    e.simulation.duration_s = 0.2;
    e.angular_outputs = {{"B"}};
    const SimulationResult r = runToTheEnd(e);
    EXPECT_LT(r.statistics.steps, static_cast<long>(r.series.rows.size()) / 2);
    EXPECT_EQ(getPartialRealizations(r), 0);
    const double I_p = kIyyB_kgm2 + kMassB_kg * kArmB_m * kArmB_m;
    for (std::size_t i = 0; i < r.series.rows.size(); ++i) {
        const double p = deg(getValue(r, i, "angular.B.vehicle.pitch_deg"));
        EXPECT_NEAR(getValue(r, i, "angular.B.vehicle.aly"),
                    -kMassB_kg * kG * kArmB_m * std::cos(p) / I_p, 1e-9)
            << "t = " << getValue(r, i, "time");
    }
    EXPECT_LT(getValue(r, r.series.rows.size() - 1, "angular.B.vehicle.pitch_deg"), -20);
    e.angular_outputs.clear();
    e.joint_loads.clear();
    const SimulationResult withoutAccelerations = runToTheEnd(e);
    EXPECT_GT(getPartialRealizations(withoutAccelerations),
              static_cast<long>(r.series.rows.size()) / 2);
    ASSERT_EQ(withoutAccelerations.series.rows.size(), r.series.rows.size());
    for (std::size_t i = 0; i < r.series.rows.size(); ++i)
        EXPECT_EQ(getValue(withoutAccelerations, i, "joint.J.angle_deg"),
                  getValue(r, i, "joint.J.angle_deg"));
}

}  // namespace
}  // namespace atb::sim
