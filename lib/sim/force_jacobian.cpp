#include "sim/force_jacobian.h"

#include <algorithm>

namespace atb::sim {

using SimTK::Mat33;
using SimTK::SpatialVec;
using SimTK::Vec3;

// The tree's hinge columns and body origins, read once: every row below is then a sum over a
// body's ancestors' mobilities (about 300 instructions a getHCol, against a pass over the whole
// tree, multiplyBySystemJacobianTranspose, per row).
ForceJacobian::ForceJacobian(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s)
    : m_n(s.getNU()),
      m_bodies(static_cast<std::size_t>(matter.getNumBodies())),
      m_D(static_cast<std::size_t>(m_n * m_n), 0.0),
      m_K(static_cast<std::size_t>(m_n * m_n), 0.0) {
    m_bodies[0].parent = -1;
    for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
        const SimTK::MobilizedBody& b = matter.getMobilizedBody(i);
        TreeBody& body = m_bodies[i];
        body.parent = b.getParentMobilizedBody().getMobilizedBodyIndex();
        body.p_GB = b.getBodyOriginLocation(s);
        const int first = b.getFirstUIndex(s);
        for (SimTK::MobilizerUIndex k(0); k < b.getNumU(s); ++k) {
            const SpatialVec H_G = b.getHCol(s, k);
            body.mobilities.push_back({first + static_cast<int>(k), H_G[0], H_G[1]});
        }
    }
}

// A station's velocity for a unit u_k of an ancestor A's mobility is v_k + w_k x (p - p_GA), an
// angular velocity w_k: the columns of the station (or frame) Jacobian.
ForceJacobian::SparseRows ForceJacobian::calcRelativeRows(int a, const Vec3& p_aG, int b,
                                                          const Vec3& p_bG, bool angular) const {
    const auto depth = [&](int i) {
        int d = 0;
        for (; i > 0; i = m_bodies[static_cast<std::size_t>(i)].parent) ++d;
        return d;
    };
    SparseRows rows;
    const auto add = [&](int i, const Vec3& p_G, double sign) {
        const TreeBody& body = m_bodies[static_cast<std::size_t>(i)];
        for (const Mobility& m : body.mobilities) {
            rows.u.push_back(m.u);
            rows.g.push_back(sign * (angular ? m.w_G : m.v_G + m.w_G % (p_G - body.p_GB)));
        }
    };
    int da = depth(a), db = depth(b);
    while (a != b) {
        if (da >= db) {
            add(a, p_aG, 1);
            a = m_bodies[static_cast<std::size_t>(a)].parent;
            --da;
        } else {
            add(b, p_bG, -1);
            b = m_bodies[static_cast<std::size_t>(b)].parent;
            --db;
        }
    }
    return rows;
}

// into += G^T C G with G's rows g_i over the mobilities the block touches: into_kl += sum_ij
// g_i[k] C_ij g_j[l] (each mobility appears once: a and b's chains below their common
// ancestor are disjoint).
void ForceJacobian::addBlock(const SparseRows& rows, const Mat33& C, std::vector<double>& into) {
    if (C == Mat33(0)) return;
    std::vector<Vec3> Cg(rows.g.size());
    for (std::size_t a = 0; a < rows.g.size(); ++a) Cg[a] = C * rows.g[a];
    for (std::size_t a = 0; a < rows.g.size(); ++a)
        for (std::size_t b = 0; b < rows.g.size(); ++b)
            into[static_cast<std::size_t>(rows.u[a] * m_n + rows.u[b])] += ~rows.g[a] * Cg[b];
}

SimTK::Matrix ForceJacobian::toMatrix(const std::vector<double>& m) const {
    SimTK::Matrix out(m_n, m_n);
    for (int k = 0; k < m_n; ++k)
        for (int l = 0; l < m_n; ++l) out(k, l) = m[static_cast<std::size_t>(k * m_n + l)];
    return out;
}

void ForceJacobian::addPointBlock(const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b,
                                  const Vec3& p_G, const Mat33& C_G, const Mat33& S_G) {
    const SparseRows rows =
        calcRelativeRows(a.getMobilizedBodyIndex(), p_G, b.getMobilizedBodyIndex(), p_G, false);
    addBlock(rows, C_G, m_D);
    addBlock(rows, S_G, m_K);
}

void ForceJacobian::addAngularBlock(const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b,
                                    const Mat33& C_G, const Mat33& S_G) {
    const SparseRows rows = calcRelativeRows(a.getMobilizedBodyIndex(), Vec3(0),
                                             b.getMobilizedBodyIndex(), Vec3(0), true);
    addBlock(rows, C_G, m_D);
    addBlock(rows, S_G, m_K);
}

// g = sum over the segments of unit_G . (the station Jacobian of a's point less b's).
void ForceJacobian::addPathBlock(const std::vector<PathSegment>& segments, double c, double k) {
    c = std::max(c, 0.0);
    k = std::max(k, 0.0);
    if (c == 0 && k == 0) return;
    std::vector<double> g(static_cast<std::size_t>(m_n), 0.0);
    for (const PathSegment& segment : segments) {
        const Vec3 p_aG = m_bodies[segment.a].p_GB + segment.r_A_G;
        const Vec3 p_bG = m_bodies[segment.b].p_GB + segment.r_B_G;
        const SparseRows rows = calcRelativeRows(segment.a, p_aG, segment.b, p_bG, false);
        for (std::size_t i = 0; i < rows.u.size(); ++i)
            g[static_cast<std::size_t>(rows.u[i])] += ~segment.unit_G * rows.g[i];
    }
    std::vector<int> nonzero;
    std::vector<double> value;
    for (int i = 0; i < m_n; ++i)
        if (g[static_cast<std::size_t>(i)] != 0) {
            nonzero.push_back(i);
            value.push_back(g[static_cast<std::size_t>(i)]);
        }
    for (std::size_t a = 0; a < nonzero.size(); ++a)
        for (std::size_t b = 0; b < nonzero.size(); ++b) {
            const std::size_t at = static_cast<std::size_t>(nonzero[a] * m_n + nonzero[b]);
            m_D[at] += c * value[a] * value[b];
            m_K[at] += k * value[a] * value[b];
        }
}

}  // namespace atb::sim
