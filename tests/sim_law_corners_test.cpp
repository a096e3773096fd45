// The force laws' corners (sim/law_corners.h, env/function_corners.h) by hand, and the
// implicit-damping integrator on a slider that meets a stiff damper at a known time: the step
// that would cross the damper's corner ends at it, with no rejection, where without it the
// attempt across the corner is rejected.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "env/function_corners.h"
#include "sim/implicit_damping_integrator.h"
#include "sim/law_corners.h"

namespace atb::sim {
namespace {

using SimTK::Vec3;

LawArgument makeArgument(double x, const std::vector<double>& corners, bool acting = true) {
    return {CornerKind::ContactOnset, x, &corners, acting, false};
}

TEST(LawCorners, FindsTheCornerBetweenTheEndsWhereTheLinearArgumentMeetsIt) {
    const std::vector<double> zero{0.0};
    const auto crossings =
        findCornerCrossings({makeArgument(0.2, zero)}, {makeArgument(-0.3, zero)});
    ASSERT_EQ(crossings.size(), 1u);
    EXPECT_DOUBLE_EQ(crossings[0].fraction, 0.4);  // 0.2 / 0.5
    EXPECT_EQ(crossings[0].kind, CornerKind::ContactOnset);
}

TEST(LawCorners, TakesTheTableNodeNearestTheStartInEitherDirection) {
    const std::vector<double> nodes{1.0, 2.0, 3.0};
    const auto up = findCornerCrossings({makeArgument(0.5, nodes)}, {makeArgument(2.5, nodes)});
    ASSERT_EQ(up.size(), 1u);
    EXPECT_DOUBLE_EQ(up[0].fraction, 0.25);  // node 1
    const auto down = findCornerCrossings({makeArgument(2.5, nodes)}, {makeArgument(0.5, nodes)});
    ASSERT_EQ(down.size(), 1u);
    EXPECT_DOUBLE_EQ(down[0].fraction, 0.25);  // node 2
}

TEST(LawCorners, IgnoresCornersAtAnEndOutsideOrOfLawsThatDoNotAct) {
    const std::vector<double> zero{0.0};
    // Starting on the corner: the whole step lies on one side of it.
    EXPECT_TRUE(findCornerCrossings({makeArgument(0.0, zero)}, {makeArgument(-1, zero)}).empty());
    EXPECT_TRUE(findCornerCrossings({makeArgument(0.1, zero)}, {makeArgument(0.3, zero)}).empty());
    EXPECT_TRUE(
        findCornerCrossings({makeArgument(0.1, zero, false)}, {makeArgument(-0.1, zero, false)})
            .empty());
    // Acting at one end is enough (a contact's onset).
    EXPECT_EQ(
        findCornerCrossings({makeArgument(0.1, zero, false)}, {makeArgument(-0.1, zero)}).size(),
        1u);
    EXPECT_THROW(findCornerCrossings({makeArgument(0.1, zero)}, {}), std::logic_error);
    // Only the arguments whose corners end steps, when asked for those.
    EXPECT_TRUE(
        findCornerCrossings({makeArgument(0.1, zero)}, {makeArgument(-0.1, zero)}, true).empty());
    LawArgument ending = makeArgument(0.1, zero);
    ending.ends_steps = true;
    LawArgument endingAfter = ending;
    endingAfter.x = -0.1;
    EXPECT_EQ(findCornerCrossings({ending}, {endingAfter}, true).size(), 1u);
}

TEST(LawCorners, TheEarliestCrossingAndTheCountsByKind) {
    const std::vector<CornerCrossing> crossings{{0.7, CornerKind::MuscleDamping},
                                                {0.3, CornerKind::JointStop},
                                                {0.5, CornerKind::MuscleDamping}};
    const auto first = findFirstCrossing(crossings);
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(first->kind, CornerKind::JointStop);
    EXPECT_FALSE(findFirstCrossing({}).has_value());
    CornerCounts counts;
    counts.add(crossings);
    counts.add({});
    EXPECT_EQ(counts.attempts, 2);
    EXPECT_EQ(counts.with_crossing, 1);
    EXPECT_EQ(counts.by_kind[static_cast<int>(CornerKind::MuscleDamping)], 1);  // one attempt
    EXPECT_EQ(counts.by_kind[static_cast<int>(CornerKind::JointStop)], 1);
    EXPECT_EQ(counts.by_kind[static_cast<int>(CornerKind::ContactOnset)], 0);
}

TEST(FunctionCorners, TableNodesPolynomialRangeEndsNoneForAConstant) {
    Function1D table;
    table.kind = Function1D::Kind::Table;
    table.points = {{-1, 0}, {0, 0}, {5, 1}};
    EXPECT_EQ(env::calcFunctionCorners(table), (std::vector<double>{-1, 0, 5}));
    Function1D polynomial;
    polynomial.kind = Function1D::Kind::Polynomial;
    polynomial.coefficients = {0, 1000};
    polynomial.x_min = 0;
    polynomial.x_max = 0.0254;
    EXPECT_EQ(env::calcFunctionCorners(polynomial), (std::vector<double>{0, 0.0254}));
    polynomial.x_max = std::numeric_limits<double>::infinity();
    EXPECT_EQ(env::calcFunctionCorners(polynomial), (std::vector<double>{0}));
    Function1D constant;
    EXPECT_TRUE(env::calcFunctionCorners(constant).empty());
}

// A constant push F0 along a 1 kg slider from rest and a stiff damper that acts beyond the speed
// v_c, F = F0 - c (v - v_c) for v > v_c: the slider reaches v_c at t* = m v_c / F0 with its speed
// rising linearly, then the damper holds it near v_c. The damper's corner starts a stiff branch
// (c m / F0 is 1 ms against t* = 0.5 s); it is reported as one that ends steps, or not, and as
// the stop's dissipation band or another kind of corner.
class PushAgainstDamper : public SimTK::Force::Custom::Implementation,
                          public ForceJacobianSource,
                          public LawCornerSource {
public:
    static constexpr double kPush_N = 1, kSpeed_m_per_s = 0.5, kDamping_N_s_per_m = 1e3;

    PushAgainstDamper(SimTK::MobilizedBody body, bool endsSteps, CornerKind kind)
        : m_body(body), m_endsSteps(endsSteps), m_kind(kind) {}
    static double calcForce(double v) {
        return kPush_N - kDamping_N_s_per_m * std::max(v - kSpeed_m_per_s, 0.0);
    }
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
        m_body.applyForceToBodyPoint(s, Vec3(0), Vec3(calcForce(m_body.getOneU(s, 0)), 0, 0),
                                     bodyForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    // The damping as the elements report theirs: a central difference of the law.
    void addForceJacobian(const SimTK::State& s, ForceJacobian& jacobian) const override {
        SimTK::Mat33 C(0), S(0);
        C(0, 0) = -calcSlope([](double v) { return calcForce(v); }, m_body.getOneU(s, 0), 1e-4);
        jacobian.addPointBlock(m_body, m_body.getMatterSubsystem().getGround(),
                               m_body.getBodyOriginLocation(s), C, S);
    }
    void appendLawArguments(const SimTK::State& s, std::vector<LawArgument>& out) const override {
        static const std::vector<double> corner{kSpeed_m_per_s};
        out.push_back({m_kind, m_body.getOneU(s, 0), &corner, true, m_endsSteps});
    }

private:
    SimTK::MobilizedBody m_body;
    bool m_endsSteps;
    CornerKind m_kind;
};

struct DamperRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider slider;
    const PushAgainstDamper* element = nullptr;

    DamperRig(bool endsSteps, CornerKind kind)
        : slider(matter.Ground(), SimTK::Transform(),
                 SimTK::Body::Rigid(SimTK::MassProperties(1.0, Vec3(0), SimTK::UnitInertia(1))),
                 SimTK::Transform()) {
        auto* e = new PushAgainstDamper(slider, endsSteps, kind);
        SimTK::Force::Custom(forces, e);
        element = e;
    }
};

constexpr double kCornerTime_s = 0.5;  // m v_c / F0

// x(t) past t*: x* + v_c tau + (F0 / c) (tau - (1 - e^{-c tau / m}) m / c), x* = F0 t*^2 / 2m.
double calcDampedX(double t) {
    constexpr double f = PushAgainstDamper::kPush_N, c = PushAgainstDamper::kDamping_N_s_per_m;
    const double tau = t - kCornerTime_s;
    return f * kCornerTime_s * kCornerTime_s / 2 + PushAgainstDamper::kSpeed_m_per_s * tau +
           f / c * (tau - (1 - std::exp(-c * tau)) / c);
}

struct DamperRun {
    std::vector<double> stepEnds_s;
    double x_end = 0;
    long rejected = 0, rejectedAcrossCorner = 0, cornerSteps = 0, realizations = 0;
};

DamperRun runAgainstDamper(bool endsSteps, CornerKind kind = CornerKind::JointStopRate,
                           double maxStep_s = 0, double accuracy = 1e-6) {
    DamperRig rig(endsSteps, kind);
    ImplicitDampingIntegrator integ(rig.system, {rig.element}, accuracy, maxStep_s);
    integ.initialize(rig.system.realizeTopology());
    DamperRun run;
    integ.stepTo(0.6, [&](long, double t) { run.stepEnds_s.push_back(t); });
    run.x_end = rig.slider.getOneQ(integ.getState(), 0);
    const CornerCounts& rejected = integ.getRejectedCorners();
    run.rejected = rejected.attempts;
    run.rejectedAcrossCorner = rejected.by_kind[static_cast<int>(kind)];
    run.cornerSteps = integ.getNumCornerSteps();
    run.realizations = integ.getNumRealizations();
    return run;
}

// The index of the step end nearest the corner's time.
std::size_t findCornerStepEnd(const DamperRun& run) {
    const auto at =
        std::min_element(run.stepEnds_s.begin(), run.stepEnds_s.end(), [](double a, double b) {
            return std::abs(a - kCornerTime_s) < std::abs(b - kCornerTime_s);
        });
    return static_cast<std::size_t>(at - run.stepEnds_s.begin());
}

TEST(ImplicitDampingCorners, AStepPredictedToCrossAStiffBranchEndsAtItsCorner) {
    const DamperRun run = runAgainstDamper(true);
    EXPECT_GE(run.cornerSteps, 1);
    // The speed is linear in t before t*, so its trend puts the corner exactly: the step that
    // would cross it ends at t* (to round-off).
    EXPECT_NEAR(run.stepEnds_s[findCornerStepEnd(run)], kCornerTime_s, 1e-12);
    EXPECT_NEAR(run.x_end, calcDampedX(0.6), 1e-5);
}

TEST(ImplicitDampingCorners, EndingStepsAtTheCornerCostsFewerRejectionsAtTheSameAccuracy) {
    const DamperRun ending = runAgainstDamper(true);
    const DamperRun crossing = runAgainstDamper(false);
    EXPECT_EQ(crossing.cornerSteps, 0);
    EXPECT_GE(crossing.rejectedAcrossCorner, 1);  // the attempt across the corner fails
    EXPECT_LT(ending.rejected, crossing.rejected);
    EXPECT_LT(ending.realizations, crossing.realizations);
    EXPECT_NEAR(crossing.x_end, calcDampedX(0.6), 1e-5);
}

// The first step on the entered branch is 0.1 of the controller's proposal for the stop's band and
// 0.5 for the other corners (getFirstStepFraction). With the steps capped at 11 ms (so that the
// proposal at the corner is the cap, not the error-free ramp's growth) the two runs are the same
// up to the corner, their first steps past it are 1.1 and 5.5 ms, and the damper (its time
// constant m / c = 1 ms) is integrated to the analytic x either way, without a rejection.
TEST(ImplicitDampingCorners, TheFirstStepPastACornerIsHalfTheProposalExceptOnTheStopsBand) {
    EXPECT_DOUBLE_EQ(getFirstStepFraction(CornerKind::JointStopRate), 0.1);
    EXPECT_DOUBLE_EQ(getFirstStepFraction(CornerKind::ContactRateTable), 0.5);
    const DamperRun band = runAgainstDamper(true, CornerKind::JointStopRate, 1.1e-2, 1e-4);
    const DamperRun rate = runAgainstDamper(true, CornerKind::ContactRateTable, 1.1e-2, 1e-4);
    const std::size_t i = findCornerStepEnd(band);
    ASSERT_EQ(findCornerStepEnd(rate), i);
    ASSERT_LT(i + 1, band.stepEnds_s.size());
    ASSERT_LT(i + 1, rate.stepEnds_s.size());
    EXPECT_NEAR(band.stepEnds_s[i], kCornerTime_s, 1e-12);
    EXPECT_EQ(rate.stepEnds_s[i], band.stepEnds_s[i]);
    const double bandStep = band.stepEnds_s[i + 1] - band.stepEnds_s[i];
    const double rateStep = rate.stepEnds_s[i + 1] - rate.stepEnds_s[i];
    EXPECT_NEAR(bandStep, 1.1e-3, 1e-12);
    EXPECT_NEAR(rateStep / bandStep, 5, 1e-6);
    EXPECT_EQ(band.rejected, 0);
    EXPECT_EQ(rate.rejected, 0);
    EXPECT_NEAR(band.x_end, calcDampedX(0.6), 1e-5);
    EXPECT_NEAR(rate.x_end, calcDampedX(0.6), 1e-5);
}

}  // namespace
}  // namespace atb::sim
