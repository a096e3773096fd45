#pragma once
// The force Jacobians of the stiff force elements, D = -df/du (damping) and K = -df/dq mapped to
// u-space (stiffness), reported by the elements themselves, for the implicit-damping integrator
// (sim/implicit_damping_integrator.h, docs/integrator.md).
//
// Every element reports blocks: rows g_1..g_k (each the generalized force of a unit force,
// torque or path tension, so that g_i . u is the velocity that force does work on, and g_i . du
// the displacement for a change du of the integrated speeds; formed here from the mobilizers'
// hinge columns as station, frame or path Jacobians) and two small k x k coefficient
// blocks of its law at the current State: C = -dF/dv and S = -dF/dx (the tangents, by central
// differences of the element's own law: ATB defines most of its laws by tables with no analytic
// slope). Then F = -C v - S x with v_i = g_i . u, so D = sum G^T C G and K = sum G^T S G.
// Geometric terms (the rows' own change with q) are left out: the integrator is a W-method,
// third order for any D and K, so the Jacobian's quality only decides the stability, never the
// accuracy. The laws are dissipative and their springs stiffen with the deflection, so C and S
// are close to positive semi-definite; negative parts only weaken the implicit treatment.

#include <vector>

#include "simbody_headers.h"

namespace atb::sim {

class ForceJacobian {
public:
    // `s` realized to Stage::Velocity at least.
    ForceJacobian(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s);

    // A force F_G = -C_G (v_a - v_b) - S_G (x_a - x_b) on a's material point at the Ground point
    // p_G (v, x the velocities and displacements of a's and b's material points there), and -F_G
    // on b's.
    void addPointBlock(const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b,
                       const SimTK::Vec3& p_G, const SimTK::Mat33& C_G, const SimTK::Mat33& S_G);
    // A torque T_G = -C_G (w_a - w_b) - S_G (theta_a - theta_b) on a, and -T_G on b.
    void addAngularBlock(const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b,
                         const SimTK::Mat33& C_G, const SimTK::Mat33& S_G);
    // One straight piece of a path from a's point (r_A_G from a's origin, in Ground) to b's
    // (r_B_G from b's origin), `unit_G` from a's point towards b's.
    struct PathSegment {
        SimTK::MobilizedBodyIndex a, b;
        SimTK::Vec3 r_A_G, r_B_G, unit_G;
    };
    // A tension T(l, ldot) along a path of straight segments (pulling each segment's ends
    // together, so the path's lengthening speed is -g . u), c = dT/dldot and k = dT/dl.
    // Negative values are dropped.
    void addPathBlock(const std::vector<PathSegment>& segments, double c, double k);

    SimTK::Matrix getD() const { return toMatrix(m_D); }
    SimTK::Matrix getK() const { return toMatrix(m_K); }
    // The same, row-major nu x nu.
    const std::vector<double>& getRowMajorD() const { return m_D; }
    const std::vector<double>& getRowMajorK() const { return m_K; }

private:
    // One mobility's hinge-matrix column (Simbody's H, in Ground): the spatial velocity of its
    // body's origin relative to the parent per unit u.
    struct Mobility {
        int u;
        SimTK::Vec3 w_G, v_G;
    };
    // A mobilized body's place in the tree: its parent, origin and own mobilities.
    struct TreeBody {
        int parent;  // -1 for Ground
        SimTK::Vec3 p_GB;
        std::vector<Mobility> mobilities;
    };
    // A sparse set of rows: for each mobility k touched, (g_1[k], g_2[k], g_3[k]).
    struct SparseRows {
        std::vector<int> u;
        std::vector<SimTK::Vec3> g;
    };

    // The rows of unit forces e_i (or torques, `angular`) on a's material point at the Ground
    // point p_aG and -e_i on b's at p_bG: the station (or angular) Jacobian of a less b's, over
    // the mobilities between a, b and their common ancestor (the others cancel when p_aG = p_bG,
    // and for a force along p_bG - p_aG).
    SparseRows calcRelativeRows(int a, const SimTK::Vec3& p_aG, int b, const SimTK::Vec3& p_bG,
                                bool angular) const;
    void addBlock(const SparseRows& rows, const SimTK::Mat33& C, std::vector<double>& into);
    SimTK::Matrix toMatrix(const std::vector<double>& m) const;

    int m_n;
    std::vector<TreeBody> m_bodies;  // by MobilizedBodyIndex
    std::vector<double> m_D,
        m_K;  // row-major n x n (element access of a Simbody Matrix is checked)
};

// A force element that reports its Jacobian blocks.
class ForceJacobianSource {
public:
    virtual ~ForceJacobianSource() = default;
    virtual void addForceJacobian(const SimTK::State& s, ForceJacobian& jacobian) const = 0;
};

// -dF/dx of a law F(x) of a 3-vector at x0, by central differences with step `delta`.
template <class Law>
SimTK::Mat33 calcNegativeSlope(const Law& law, const SimTK::Vec3& x0, double delta) {
    SimTK::Mat33 C;
    for (int j = 0; j < 3; ++j) {
        SimTK::Vec3 dx(0);
        dx[j] = delta;
        C.col(j) = -(law(x0 + dx) - law(x0 - dx)) / (2 * delta);
    }
    return C;
}

// dF/dx of a scalar law at x0, by central differences.
template <class Law>
double calcSlope(const Law& law, double x0, double delta) {
    return (law(x0 + delta) - law(x0 - delta)) / (2 * delta);
}

}  // namespace atb::sim
