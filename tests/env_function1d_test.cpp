// ATB-style functions (lib/env/function1d.h) against hand values.

#include <gtest/gtest.h>

#include <cmath>

#include "env/function1d.h"

namespace atb::env {
namespace {

constexpr double kTolerance = 1e-12;
const double kPi = std::acos(-1.0);

Function1D makeTable() {  // the ejection deck's seat cushion shape: (0,0), (1,60), (2,200)
    Function1D f;
    f.kind = Function1D::Kind::Table;
    f.points = {{0, 0}, {1, 60}, {2, 200}};
    return f;
}

Function1D makePolynomial() {  // F = 1 + 2x + 3x^2 on [0, 2]
    Function1D f;
    f.kind = Function1D::Kind::Polynomial;
    f.coefficients = {1, 2, 3};
    f.x_min = 0;
    f.x_max = 2;
    return f;
}

// Verify linear interpolation inside a table and the held end values outside it.
TEST(Function1D, TableInterpolatesAndHoldsItsEnds) {
    const Function1D f = makeTable();
    EXPECT_NEAR(evaluateFunction(f, 0.5), 30.0, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, 1.5), 130.0, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, 2.0), 200.0, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, 5.0), 200.0, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, -1.0), 0.0, kTolerance);
    EXPECT_NEAR(evaluateSlope(f, 1.5), 140.0, kTolerance);
    EXPECT_EQ(evaluateSlope(f, 3.0), 0.0);
}

// Verify the table's integral: 0..1 is 30, 1..2 is 130, held at 200 beyond (+200 per unit).
TEST(Function1D, TableIntegralIncludesTheHeldPart) {
    const Function1D f = makeTable();
    EXPECT_NEAR(integrateFunction(f, 0, 1), 30.0, kTolerance);
    EXPECT_NEAR(integrateFunction(f, 0, 2), 160.0, kTolerance);
    EXPECT_NEAR(integrateFunction(f, 0, 3), 360.0, kTolerance);
    EXPECT_NEAR(integrateFunction(f, 0, 0.5), 7.5, kTolerance);  // 0.5 x 0.5 x 30
    EXPECT_NEAR(integrateFunction(f, 2, 0), -160.0, kTolerance);
}

// Verify a quadratic table through x^2 at 0, 1, 2 and then (2, 4), (3, 9), (5, 9): on the first
// triple it is x^2 (value, slope 2x, integral x^3 / 3); on the second the quadratic through
// (2, 4), (3, 9), (5, 9), e.g. 8.5 at 2.5 by hand, held at 9 beyond 5.
TEST(Function1D, QuadraticTableInterpolatesEachTriple) {
    Function1D f;
    f.kind = Function1D::Kind::QuadraticTable;
    f.points = {{0, 0}, {1, 1}, {2, 4}, {3, 9}, {5, 9}};
    EXPECT_TRUE(isTable(f));
    EXPECT_NEAR(evaluateFunction(f, 0.5), 0.25, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, 1.5), 2.25, kTolerance);
    EXPECT_NEAR(evaluateSlope(f, 1.5), 3.0, kTolerance);
    EXPECT_NEAR(integrateFunction(f, 0, 1.5), 1.125, kTolerance);
    // (2, 4), (3, 9), (5, 9): q(x) = 4 + 5 (x - 2) - 5/3 (x - 2)(x - 3), so q(2.5) = 6.5 + 5/12.
    EXPECT_NEAR(evaluateFunction(f, 2.5), 6.5 + 5.0 / 12, kTolerance);
    EXPECT_NEAR(evaluateSlope(f, 2.0), 5 + 5.0 / 3, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, 4.0), 4 + 10 - 10.0 / 3, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, 7.0), 9.0, kTolerance);
    EXPECT_EQ(evaluateSlope(f, 7.0), 0.0);
    // Over the second triple, u = x - 2 on [0, 3]: int 4 = 12, int 5 u = 22.5, int u (u - 1) = 4.5.
    EXPECT_NEAR(integrateFunction(f, 2, 5), 12 + 22.5 - 5.0 / 3 * 4.5, kTolerance);
    EXPECT_NEAR(integrateFunction(f, 0, 6), 8.0 / 3 + 12 + 22.5 - 7.5 + 9, kTolerance);
}

// Verify the polynomial inside its range, held beyond it, and its integral x + x^2 + x^3.
TEST(Function1D, PolynomialIsHeldBeyondItsRange) {
    const Function1D f = makePolynomial();
    EXPECT_NEAR(evaluateFunction(f, 1.0), 6.0, kTolerance);
    EXPECT_NEAR(evaluateFunction(f, 3.0), 17.0, kTolerance);  // F(2) = 1 + 4 + 12
    EXPECT_NEAR(evaluateSlope(f, 1.0), 8.0, kTolerance);
    EXPECT_NEAR(integrateFunction(f, 0, 1), 3.0, kTolerance);
    EXPECT_NEAR(integrateFunction(f, 0, 3), 14.0 + 17.0, kTolerance);  // 2 + 4 + 8, then 17 x 1
}

// Verify a constant and the analytic half-sine pulse: peak sin(pi t / T) on [0, T], 0 outside,
// with the integral 2 peak T / pi over the whole pulse.
TEST(Function1D, ConstantAndHalfSine) {
    Function1D c;
    c.constant = 2.5;
    EXPECT_EQ(evaluateFunction(c, 100.0), 2.5);
    EXPECT_NEAR(integrateFunction(c, 1, 3), 5.0, kTolerance);

    Function1D h;
    h.kind = Function1D::Kind::HalfSine;
    h.constant = 19.6;  // 2 g in m/s^2
    h.x_max = 0.1;
    EXPECT_NEAR(evaluateFunction(h, 0.05), 19.6, kTolerance);
    EXPECT_NEAR(evaluateFunction(h, 0.025), 19.6 * std::sin(kPi / 4), kTolerance);
    EXPECT_EQ(evaluateFunction(h, 0.2), 0.0);
    EXPECT_EQ(evaluateFunction(h, -0.01), 0.0);
    EXPECT_NEAR(evaluateSlope(h, 0.0), 19.6 * kPi / 0.1, 1e-9);
    EXPECT_NEAR(integrateFunction(h, 0, 0.3), 2 * 19.6 * 0.1 / kPi, kTolerance);
}

}  // namespace
}  // namespace atb::env
