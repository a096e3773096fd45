#pragma once
// ARK4(3)6L[2]SA of Kennedy and Carpenter ("Additive Runge-Kutta schemes for
// convection-diffusion-reaction equations", Appl. Numer. Math. 44 (2003) 139, its Appendix C;
// also NASA/TM-2001-211038): an additive Runge-Kutta pair of order 4 with an embedded order-3
// solution, for y' = f_E(y) + f_I(y), f_E taken explicitly and f_I by an ESDIRK. Six stages; the
// first is explicit in both parts (c_1 = 0), so a step evaluates f at five new stages. The ESDIRK
// has all its diagonal entries equal to gamma = 1/4 (one matrix I - gamma h L for every stage),
// is L-stable and stiffly accurate (its last row is b); both parts share b, b_hat and c, so the
// order-4 coupling conditions reduce to those of the individual tableaux and of their products
// (tests/sim_additive_runge_kutta_tableau_test.cpp checks them all).
//
// The implicit-damping integrator (sim/implicit_damping_integrator.h) uses it with the split
// f = (f - L (y - y0)) + L (y - y0), L the frozen force Jacobian: an identity for any L, so the
// order holds whatever L is (as for a W-method), and each implicit stage is one solve with the
// same W factorization.

namespace atb::sim {

struct AdditiveRungeKuttaTableau {
    static constexpr int kStages = 6;
    double explicitA[kStages][kStages] = {};  // strictly lower triangular
    double implicitA[kStages][kStages] = {};  // lower triangular, diagonal gamma but a_11 = 0
    double b[kStages] = {};                   // the order-4 weights of both parts
    double bEmbedded[kStages] = {};           // the order-3 weights of both parts
    double c[kStages] = {};                   // the stage times / h of both parts
    double gamma = 0;
};

const AdditiveRungeKuttaTableau& getArk436L2SA();

}  // namespace atb::sim
