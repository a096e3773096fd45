// The simultaneous slip solve of a belt's points (env/harness_slip_solve.h) against geometries
// whose equilibrium is computed by hand: material sliding along the belt through one point up to
// its friction limit, a point that sticks, one exactly at its limit, a point sliding across the
// belt over a sphere, and a belt of frictionless points that behaves as one span.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "env/harness_slip_solve.h"

namespace atb::env {
namespace {

using SimTK::Vec3;

constexpr double kStiffness_N = 1000;

// T = k e for e > 0 on every span.
double calcLinearTension(std::size_t, double strain) {
    return kStiffness_N * std::max(0.0, strain);
}

// Enough iterations to converge: ATB's damping halves the error per iteration or better.
const HarnessSlipParams kConverge{200, 1e-13};

// A belt from anchors at (-1, 0, 0) and (1, 0, 0) m over a point at (0, 0, h) whose outward
// normal is +z, h = 0.5 m: both spans are L = sqrt(1.25) m long. With the point's frame
// (e1 = -y across, e2 = +x along, e3 = +z) the pull is f . e2 = (T1 - T0)/L and
// f . e3 = -(T0 + T1) h/L, so friction mu holds |T1 - T0| <= mu h (T1 + T0), i.e. a tension ratio
// up to r = (1 + mu h)/(1 - mu h).
constexpr double kH = 0.5;
std::vector<HarnessSlipPoint> makeRidge(double mu_along) {
    std::vector<HarnessSlipPoint> points(3);
    points[0].p_G = Vec3(-1, 0, 0);
    points[1].p_G = Vec3(0, 0, kH);
    points[1].mu_along = mu_along;
    points[1].n_G = Vec3(0, 0, 1);
    points[2].p_G = Vec3(1, 0, 0);
    return points;
}

double calcRidgeTension(double reference_m) {
    return calcLinearTension(0, std::sqrt(1 + kH * kH) / reference_m - 1);
}

// Verify the slide along the belt: mu = 0.4 gives r = 1.2/0.8 = 1.5. From BB = 1.1, 1.0 m
// (T = 16.4, 118.0 N, ratio 7.2) material passes into the second span until T1 = 1.5 T0 with
// x0 + x1 = 2.1 m: L/x1 - 1 = 1.5 (L/x0 - 1) gives 0.5 x0^2 - (1.05 + 2.5 L) x0 + 3.15 L = 0,
// x0 = 1.062808 m, x1 = 1.037192 m, T = 51.96 and 77.94 N.
TEST(HarnessSlip, MaterialSlidesAlongTheBeltUpToTheFrictionLimit) {
    const double L = std::sqrt(1 + kH * kH), b = 1.05 + 2.5 * L;
    const double x0 = b - std::sqrt(b * b - 2 * 3.15 * L);
    const HarnessSlip slip =
        calcHarnessSlip(kConverge, makeRidge(0.4), calcLinearTension, {1.1, 1.0});
    EXPECT_NEAR(x0, 1.0628081503, 1e-9);
    EXPECT_NEAR(slip.reference_m[0], x0, 1e-9);
    EXPECT_NEAR(slip.reference_m[1], 2.1 - x0, 1e-9);
    EXPECT_NEAR(calcRidgeTension(slip.reference_m[1]) / calcRidgeTension(slip.reference_m[0]), 1.5,
                1e-8);
    EXPECT_NEAR(slip.reference_m[0] + slip.reference_m[1], 2.1, 1e-14);
    EXPECT_GT(slip.iterations, 1);
    EXPECT_LT(slip.iterations, 60);          // converged, about one binary digit per iteration
    EXPECT_EQ(slip.p_G[1], Vec3(0, 0, kH));  // no sliding surface: the point stays
}

// Verify the point sticks within its limit: BB = 1.05, 1.04 m give T = 64.8, 75.0 N, a ratio
// 1.16 below 1.5, so nothing moves and no system is solved.
TEST(HarnessSlip, FrictionHoldsTheBeltWithinItsLimit) {
    const HarnessSlip slip =
        calcHarnessSlip(kConverge, makeRidge(0.4), calcLinearTension, {1.05, 1.04});
    EXPECT_EQ(slip.reference_m, (std::vector<double>{1.05, 1.04}));
    EXPECT_EQ(slip.iterations, 0);
}

// Verify a point exactly at its limit, mu = (T1 - T0)/(h (T1 + T0)) for BB = 1.05, 1.04 m, stays
// (within rounding), and with 10 % less friction slides to the new limit's ratio
// (1 + mu h)/(1 - mu h).
TEST(HarnessSlip, APointAtItsLimitStaysAndSlidesWithLessFriction) {
    const double T0 = calcRidgeTension(1.05), T1 = calcRidgeTension(1.04);
    const double mu = (T1 - T0) / (kH * (T1 + T0));
    const HarnessSlip held =
        calcHarnessSlip(kConverge, makeRidge(mu), calcLinearTension, {1.05, 1.04});
    EXPECT_NEAR(held.reference_m[0], 1.05, 1e-12);
    EXPECT_NEAR(held.reference_m[1], 1.04, 1e-12);
    const double mu2 = 0.9 * mu;
    const HarnessSlip slid =
        calcHarnessSlip(kConverge, makeRidge(mu2), calcLinearTension, {1.05, 1.04});
    EXPECT_GT(slid.reference_m[1], 1.04 + 1e-4);
    EXPECT_NEAR(calcRidgeTension(slid.reference_m[1]) / calcRidgeTension(slid.reference_m[0]),
                (1 + mu2 * kH) / (1 - mu2 * kH), 1e-9);
}

// A point on the unit sphere at the origin at angle phi from the top in the y-z plane,
// (0, sin phi, cos phi), between anchors at (-3, 0, 0.5) and (3, 0, 0.5) m. By symmetry the pull
// is f = (2T/D)(0, -sin phi, 0.5 - cos phi); across the belt (e1 = (0, -cos phi, sin phi), towards
// the top) it is (2T/D) 0.5 sin phi, into the sphere (e3 = the point's direction)
// (2T/D)(0.5 cos phi - 1). Friction mu across holds the point while sin phi <= mu (2 - cos phi):
// from phi = 60 deg it slides towards the top to sin phi + mu cos phi = 2 mu,
// phi = asin(2 mu / sqrt(1 + mu^2)) - atan(mu) (18.38 deg for mu = 0.3), to the top without
// friction.
std::vector<HarnessSlipPoint> makeSphereBelt(double mu_across, double phi) {
    std::vector<HarnessSlipPoint> points(3);
    points[0].p_G = Vec3(-3, 0, 0.5);
    points[1].p_G = Vec3(0, std::sin(phi), std::cos(phi));
    points[1].mu_across = mu_across;
    points[1].surface = SlipSurface{SimTK::Rotation(), Vec3(0), Vec3(1)};
    points[2].p_G = Vec3(3, 0, 0.5);
    return points;
}

TEST(HarnessSlip, APointSlidesAcrossTheBeltToItsFrictionLimitOnItsSurface) {
    const double phi0 = SimTK::Pi / 3;
    for (double mu : {0.3, 0.0}) {
        const HarnessSlip slip =
            calcHarnessSlip(kConverge, makeSphereBelt(mu, phi0), calcLinearTension, {2.9, 2.9});
        const double phi = std::asin(2 * mu / std::sqrt(1 + mu * mu)) - std::atan(mu);
        EXPECT_NEAR((slip.p_G[1] - Vec3(0, std::sin(phi), std::cos(phi))).norm(), 0, 1e-9)
            << "mu " << mu;
        EXPECT_EQ(slip.reference_m, (std::vector<double>{2.9, 2.9}));
    }
    EXPECT_NEAR(std::asin(0.6 / std::sqrt(1.09)) - std::atan(0.3), 18.379 * SimTK::Pi / 180, 1e-5);
    // Within its limit (phi = 10 deg: 0.174 <= 0.3 (2 - 0.985)) the point stays.
    const HarnessSlip held = calcHarnessSlip(kConverge, makeSphereBelt(0.3, SimTK::Pi / 18),
                                             calcLinearTension, {2.9, 2.9});
    EXPECT_EQ(held.iterations, 0);
}

// Verify one iteration moves the point by at most a tenth of its shorter span (the step limit):
// from 60 deg the Newton step across is longer than that.
TEST(HarnessSlip, OneIterationMovesAPointAtMostATenthOfItsShorterSpan) {
    const std::vector<HarnessSlipPoint> points = makeSphereBelt(0, SimTK::Pi / 3);
    const HarnessSlip slip = calcHarnessSlip({1, 1e-13}, points, calcLinearTension, {2.9, 2.9});
    const double span = (points[1].p_G - points[0].p_G).norm();
    const double move = (slip.p_G[1] - points[1].p_G).norm();
    EXPECT_EQ(slip.iterations, 1);
    EXPECT_LT(move, 0.1 * span + 1e-12);
    EXPECT_GT(move, 0.09 * span);
}

// Verify a belt whose three intermediate points are frictionless (mu = 0 along, normal the belt's
// own bisector) behaves as one span of the total length: solved together, every span ends at the
// strain L/B - 1 of the whole belt, with B conserved.
TEST(HarnessSlip, ABeltOfFrictionlessPointsIsOneSpan) {
    std::vector<HarnessSlipPoint> points(5);
    const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(0.3, 0.1, 0), Vec3(0.6, 0, 0.1),
                                 Vec3(0.8, 0.2, 0.1), Vec3(1.0, 0, 0)};
    double L = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        points[k].p_G = p[k];
        if (k > 0) L += (p[k] - p[k - 1]).norm();
        if (k > 0 && k + 1 < p.size()) points[k].mu_along = 0.0;
    }
    const std::vector<double> start = {0.30, 0.35, 0.20, 0.27};
    const HarnessSlip slip = calcHarnessSlip(kConverge, points, calcLinearTension, start);
    const double B = std::accumulate(start.begin(), start.end(), 0.0);
    EXPECT_NEAR(std::accumulate(slip.reference_m.begin(), slip.reference_m.end(), 0.0), B, 1e-14);
    for (std::size_t k = 0; k < start.size(); ++k)
        EXPECT_NEAR((p[k + 1] - p[k]).norm() / slip.reference_m[k] - 1, L / B - 1, 1e-9)
            << "span " << k;
}

// Verify a point on its neighbour (a span of zero length) gives finite results, without a move.
TEST(HarnessSlip, ASpanOfZeroLengthLeavesThePointFinite) {
    std::vector<HarnessSlipPoint> points = makeSphereBelt(0.3, SimTK::Pi / 3);
    points[0].p_G = points[1].p_G;
    const HarnessSlip slip = calcHarnessSlip(kConverge, points, calcLinearTension, {2.9, 2.9});
    EXPECT_TRUE(slip.p_G[1].isFinite());
    EXPECT_LE((slip.p_G[1] - points[1].p_G).norm(), 1e-12);
}

// Verify bad input is refused: an end with friction, a point sliding across without a surface,
// counts that do not fit.
TEST(HarnessSlip, RejectsEndsWithFrictionAndMissingSurfaces) {
    std::vector<HarnessSlipPoint> points = makeRidge(0.4);
    points[0].mu_along = 0.2;
    EXPECT_THROW(calcHarnessSlip(kConverge, points, calcLinearTension, {1, 1}),
                 std::invalid_argument);
    points = makeRidge(0.4);
    points[1].mu_across = 0.2;
    EXPECT_THROW(calcHarnessSlip(kConverge, points, calcLinearTension, {1, 1}),
                 std::invalid_argument);
    EXPECT_THROW(calcHarnessSlip(kConverge, makeRidge(0.4), calcLinearTension, {1}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace atb::env
