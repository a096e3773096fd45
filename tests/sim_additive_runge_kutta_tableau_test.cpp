// ARK4(3)6L[2]SA (sim/additive_runge_kutta_tableau.h): the transcribed rationals checked against
// the order conditions they were built to satisfy (Kennedy and Carpenter 2003, section 2; Hairer,
// Norsett and Wanner, Solving ODEs I, II.2 for the trees up to order 4), for each part, for the
// products of the two parts (the coupling conditions of an additive method with shared b and c),
// the embedded weights at order 3 only, and the ESDIRK's L-stability.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>

#include "sim/additive_runge_kutta_tableau.h"

namespace atb::sim {
namespace {

constexpr int kS = AdditiveRungeKuttaTableau::kStages;
// The rationals approximate the method's exact coefficients to about 1e-13.
constexpr double kTolerance = 1e-11;

using Stages = std::array<double, kS>;
using Matrix = double[kS][kS];

Stages multiply(const Matrix& A, const Stages& x) {
    Stages y{};
    for (int i = 0; i < kS; ++i)
        for (int j = 0; j < kS; ++j) y[i] += A[i][j] * x[j];
    return y;
}

Stages power(const double* c, int k) {
    Stages y{};
    for (int i = 0; i < kS; ++i) {
        y[i] = 1;
        for (int n = 0; n < k; ++n) y[i] *= c[i];
    }
    return y;
}

Stages times(const Stages& x, const Stages& y) {
    Stages z{};
    for (int i = 0; i < kS; ++i) z[i] = x[i] * y[i];
    return z;
}

double dot(const double* b, const Stages& x) {
    double sum = 0;
    for (int i = 0; i < kS; ++i) sum += b[i] * x[i];
    return sum;
}

// The bushy trees, which depend on b and c only, up to `order`.
void expectBushyTrees(const double* b, const double* c, int order) {
    for (int k = 0; k < order; ++k) EXPECT_NEAR(dot(b, power(c, k)), 1.0 / (k + 1), kTolerance);
}

TEST(AdditiveRungeKuttaTableau, RowsSumToTheStageTimesAndTheShapesAreAnEsdirkPair) {
    const AdditiveRungeKuttaTableau& t = getArk436L2SA();
    EXPECT_EQ(t.c[0], 0);
    EXPECT_EQ(t.c[kS - 1], 1);
    for (int i = 0; i < kS; ++i) {
        double explicitSum = 0, implicitSum = 0;
        for (int j = 0; j < kS; ++j) {
            explicitSum += t.explicitA[i][j];
            implicitSum += t.implicitA[i][j];
            if (j >= i) EXPECT_EQ(t.explicitA[i][j], 0) << i << ", " << j;
            if (j > i) EXPECT_EQ(t.implicitA[i][j], 0) << i << ", " << j;
        }
        EXPECT_NEAR(explicitSum, t.c[i], kTolerance) << "row " << i;
        EXPECT_NEAR(implicitSum, t.c[i], kTolerance) << "row " << i;
        EXPECT_EQ(t.implicitA[i][i], i == 0 ? 0 : t.gamma) << "row " << i;
        EXPECT_EQ(t.implicitA[kS - 1][i], t.b[i]) << "stiffly accurate, column " << i;
    }
}

TEST(AdditiveRungeKuttaTableau, BothPartsAndTheirCouplingsAreOfOrderFour) {
    const AdditiveRungeKuttaTableau& t = getArk436L2SA();
    const Matrix* parts[2] = {&t.explicitA, &t.implicitA};
    const Stages c = power(t.c, 1), c2 = power(t.c, 2);
    expectBushyTrees(t.b, t.c, 4);
    for (const Matrix* X : parts) {
        EXPECT_NEAR(dot(t.b, multiply(*X, c)), 1.0 / 6, kTolerance);
        EXPECT_NEAR(dot(t.b, times(c, multiply(*X, c))), 1.0 / 8, kTolerance);
        EXPECT_NEAR(dot(t.b, multiply(*X, c2)), 1.0 / 12, kTolerance);
        for (const Matrix* Y : parts)  // X Y for both orders of the two parts: the couplings
            EXPECT_NEAR(dot(t.b, multiply(*X, multiply(*Y, c))), 1.0 / 24, kTolerance);
    }
}

TEST(AdditiveRungeKuttaTableau, TheEmbeddedWeightsAreOfOrderThreeAndNotFour) {
    const AdditiveRungeKuttaTableau& t = getArk436L2SA();
    expectBushyTrees(t.bEmbedded, t.c, 3);
    const Stages c = power(t.c, 1);
    EXPECT_NEAR(dot(t.bEmbedded, multiply(t.explicitA, c)), 1.0 / 6, kTolerance);
    EXPECT_NEAR(dot(t.bEmbedded, multiply(t.implicitA, c)), 1.0 / 6, kTolerance);
    // An order-4 embedding would make the error estimate vanish at order 4.
    EXPECT_GT(std::abs(dot(t.bEmbedded, power(t.c, 3)) - 1.0 / 4), 1e-4);
}

// R(z) = 1 + z b^T (I - z A)^-1 1 of the ESDIRK, by forward substitution.
std::complex<double> calcStabilityFunction(const AdditiveRungeKuttaTableau& t,
                                           std::complex<double> z) {
    std::complex<double> Y[kS];
    std::complex<double> sum = 1;
    for (int i = 0; i < kS; ++i) {
        std::complex<double> r = 1;
        for (int j = 0; j < i; ++j) r += z * t.implicitA[i][j] * Y[j];
        Y[i] = r / (1.0 - z * t.implicitA[i][i]);
        sum += z * t.b[i] * Y[i];
    }
    return sum;
}

TEST(AdditiveRungeKuttaTableau, TheImplicitPartIsLStable) {
    const AdditiveRungeKuttaTableau& t = getArk436L2SA();
    EXPECT_LT(std::abs(calcStabilityFunction(t, -1e8)), 1e-6);  // R(-inf) = 0
    for (double y : {0.1, 1.0, 3.0, 10.0, 30.0, 100.0, 1e3, 1e4})
        EXPECT_LE(std::abs(calcStabilityFunction(t, {0, y})), 1 + 1e-12) << "z = i " << y;
    for (double x : {-0.1, -1.0, -10.0, -100.0, -1e4})
        EXPECT_LT(std::abs(calcStabilityFunction(t, x)), 1) << "z = " << x;
}

}  // namespace
}  // namespace atb::sim
