// The ARK4(3)6L[2]SA step of the implicit-damping integrator (sim/implicit_damping_integrator.h,
// tableau in sim/additive_runge_kutta_tableau.h).
//
// With the split f(y) = [f(y) - L (y - y0)] + L (y - y0), L the frozen Jacobian A that
// solveStage inverts (I - gamma h L) with (the constraints included: the KKT solve is exactly
// (I - gamma h L)^-1 for L = the M-orthogonal projection of A onto G u = 0), and the stage
// increments D_i = Y_i - y0, F_i = f(Y_i), stage i reads
//   D_i = h sum_j<i [aE_ij (F_j - L D_j) + aI_ij L D_j] + gamma h L D_i,
// so (I - gamma h L) D_i = r_i = h sum_j<i [aE_ij F_j + (aI_ij - aE_ij) L D_j], one solve with W,
// and L D_i = (D_i - r_i) / (gamma h) needs no product by L. Both parts share b and b_hat, so
// y1 = y0 + h sum_i b_i F_i and the error estimate is h sum_i (b_i - b_hat_i) F_i (filtered through
// (I - gamma h L)^-1 as ROS34PW2's). The first stage is y0 itself (F_1 the step start's
// derivative, L D_1 = 0): five stage realizations, and the end state's.

#include "sim/additive_runge_kutta_tableau.h"
#include "sim/implicit_damping_integrator.h"
#include "sim/stage_vector_ops.h"

namespace atb::sim {

bool ImplicitDampingIntegrator::attemptAdditiveStep(double t1, KeptState& kept, double& errorNorm,
                                                    bool anyError) {
    constexpr int kStages = AdditiveRungeKuttaTableau::kStages;
    const AdditiveRungeKuttaTableau& ark = getArk436L2SA();
    const SimTK::State& s0 = m_state;
    const double t0 = s0.getTime();
    const double h = t1 - t0;
    if (h != m_factoredStep) factorize(h);
    const SimTK::Vector& y0 = s0.getY();
    SimTK::Vector F[kStages], LD[kStages];  // f(Y_i) and L D_i
    F[0] = s0.getYDot();
    LD[0] = SimTK::Vector(y0.size(), 0.0);
    copyStart(s0, m_events, kept);
    SimTK::State& out = kept.state;
    for (int i = 1; i < kStages; ++i) {
        SimTK::Vector r(y0.size(), 0.0);
        for (int j = 0; j < i; ++j) {
            addScaled(r, h * ark.explicitA[i][j], F[j]);
            addScaled(r, h * (ark.implicitA[i][j] - ark.explicitA[i][j]), LD[j]);
        }
        SimTK::Vector D = solveStage(r);
        LD[i] = D;
        addScaled(LD[i], -1, r);
        scale(LD[i], 1 / (ark.gamma * h));
        addScaled(D, 1, y0);
        realizeStage(out, ark.c[i] == 1 ? t1 : t0 + ark.c[i] * h, D);
        F[i] = out.getYDot();
    }
    SimTK::Vector y1 = y0, error(y0.size(), 0.0);
    for (int i = 0; i < kStages; ++i) {
        addScaled(y1, h * ark.b[i], F[i]);
        addScaled(error, h * (ark.b[i] - ark.bEmbedded[i]), F[i]);
    }
    return finishAttempt(t1, y1, error, kept, errorNorm, anyError);
}

}  // namespace atb::sim
