#include "sim/additive_runge_kutta_tableau.h"

namespace atb::sim {

namespace {

// The published rationals (Kennedy and Carpenter 2003, Appendix C), row by row.
AdditiveRungeKuttaTableau makeArk436L2SA() {
    AdditiveRungeKuttaTableau t;
    t.gamma = 1.0 / 4;
    const double c[6] = {0, 1.0 / 2, 83.0 / 250, 31.0 / 50, 17.0 / 20, 1};
    const double b[6] = {82889.0 / 524892, 0,      15625.0 / 83664, 69875.0 / 102672,
                         -2260.0 / 8211,   1.0 / 4};
    const double bEmbedded[6] = {4586570599.0 / 29645900160, 0,
                                 178811875.0 / 945068544,    814220225.0 / 1159782912,
                                 -3700637.0 / 11593932,      61727.0 / 225920};
    const double explicitA[6][6] = {
        {0, 0, 0, 0, 0, 0},
        {1.0 / 2, 0, 0, 0, 0, 0},
        {13861.0 / 62500, 6889.0 / 62500, 0, 0, 0, 0},
        {-116923316275.0 / 2393684061468, -2731218467317.0 / 15368042101831,
         9408046702089.0 / 11113171139209, 0, 0, 0},
        {-451086348788.0 / 2902428689909, -2682348792572.0 / 7519795681897,
         12662868775082.0 / 11960479115383, 3355817975965.0 / 11060851509271, 0, 0},
        {647845179188.0 / 3216320057751, 73281519250.0 / 8382639484533,
         552539513391.0 / 3454668386233, 3354512671639.0 / 8306763924573, 4040.0 / 17871, 0}};
    const double implicitA[5][5] = {
        {0, 0, 0, 0, 0},
        {1.0 / 4, 1.0 / 4, 0, 0, 0},
        {8611.0 / 62500, -1743.0 / 31250, 1.0 / 4, 0, 0},
        {5012029.0 / 34652500, -654441.0 / 2922500, 174375.0 / 388108, 1.0 / 4, 0},
        {15267082809.0 / 155376265600, -71443401.0 / 120774400, 730878875.0 / 902184768,
         2285395.0 / 8070912, 1.0 / 4}};
    for (int i = 0; i < 6; ++i) {
        t.c[i] = c[i];
        t.b[i] = b[i];
        t.bEmbedded[i] = bEmbedded[i];
        t.implicitA[5][i] = b[i];  // stiffly accurate: the last row is b
        for (int j = 0; j < 6; ++j) {
            t.explicitA[i][j] = explicitA[i][j];
            if (i < 5 && j < 5) t.implicitA[i][j] = implicitA[i][j];
        }
    }
    return t;
}

}  // namespace

const AdditiveRungeKuttaTableau& getArk436L2SA() {
    static const AdditiveRungeKuttaTableau tableau = makeArk436L2SA();
    return tableau;
}

}  // namespace atb::sim
