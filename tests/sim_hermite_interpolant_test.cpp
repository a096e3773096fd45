// The cubic Hermite interpolant (sim/hermite_interpolant.h) by hand: exact on a cubic, and on
// e^t its error at the middle of a step is h^4 / 384 e^(t0 + h/2) to leading order (the
// remainder y''''(xi) / 4! s^2 (1 - s)^2 h^4 at s = 1/2), so it falls 16x when h halves.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/hermite_interpolant.h"

namespace atb::sim {
namespace {

double interpolateExp(double t0, double h, double t) {
    const double y0 = std::exp(t0), y1 = std::exp(t0 + h);
    const HermiteStep step{t0, t0 + h, &y0, &y0, &y1, &y1, 1};  // y' = y
    double y = 0;
    calcHermiteInterpolation(step, t, &y);
    return y;
}

TEST(HermiteInterpolant, IsExactOnACubic) {
    // y = 1 + 2 t - 3 t^2 + 0.5 t^3 and z = 4 - t, two components at once.
    const auto y = [](double t) { return 1 + 2 * t - 3 * t * t + 0.5 * t * t * t; };
    const auto dy = [](double t) { return 2 - 6 * t + 1.5 * t * t; };
    const double t0 = 0.2, t1 = 0.7;
    const double y0[2] = {y(t0), 4 - t0}, f0[2] = {dy(t0), -1};
    const double y1[2] = {y(t1), 4 - t1}, f1[2] = {dy(t1), -1};
    const HermiteStep step{t0, t1, y0, f0, y1, f1, 2};
    for (double t : {0.2, 0.3, 0.45, 0.61, 0.7}) {
        double out[2] = {};
        calcHermiteInterpolation(step, t, out);
        EXPECT_NEAR(out[0], y(t), 1e-15) << "t = " << t;
        EXPECT_NEAR(out[1], 4 - t, 1e-15) << "t = " << t;
    }
}

TEST(HermiteInterpolant, EndsAreTheStepsEnds) {
    EXPECT_EQ(interpolateExp(0.3, 0.1, 0.3), std::exp(0.3));
    EXPECT_EQ(interpolateExp(0.3, 0.1, 0.3 + 0.1), std::exp(0.3 + 0.1));
}

TEST(HermiteInterpolant, ErrorIsFourthOrderOnAnExponential) {
    const double t0 = 0.3;
    double previous = 0;
    for (double h : {0.2, 0.1, 0.05}) {
        // Relative to y at the middle: -h^4 / 384 (1 + O(h^2)), the interpolant below e^t.
        const double error =
            (interpolateExp(t0, h, t0 + h / 2) - std::exp(t0 + h / 2)) / std::exp(t0 + h / 2);
        EXPECT_NEAR(error / (-std::pow(h, 4) / 384), 1, 0.002) << h;
        if (previous != 0) EXPECT_NEAR(previous / error, 16, 0.02) << h;
        previous = error;
    }
}

}  // namespace
}  // namespace atb::sim
