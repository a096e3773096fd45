#include "env/belt_sliding.h"

#include <algorithm>
#include <cmath>

namespace atb::env {

using SimTK::Vec3;

std::optional<BeltPointFrame> calcBeltPointFrame(const Vec3& u_prev_G, const Vec3& u_next_G,
                                                 const Vec3& n_G) {
    Vec3 e1 = SimTK::cross(u_next_G - u_prev_G, n_G);
    const double norm = e1.norm();
    if (!(norm > 1e-12)) return std::nullopt;
    e1 /= norm;
    return BeltPointFrame{e1, SimTK::cross(n_G, e1), n_G};
}

Vec3 calcLimitedBeltPointForce(const Vec3& f_G, const BeltPointFrame& frame, double mu_across,
                               double mu_along) {
    const double f3 = SimTK::dot(f_G, frame.e3_G);
    const double limit1 = mu_across * std::abs(f3), limit2 = mu_along * std::abs(f3);
    const double f1 = std::clamp(SimTK::dot(f_G, frame.e1_G), -limit1, limit1);
    const double f2 = std::clamp(SimTK::dot(f_G, frame.e2_G), -limit2, limit2);
    return f1 * frame.e1_G + f2 * frame.e2_G + f3 * frame.e3_G;
}

Vec3 calcProjectionOnEllipsoid(const Vec3& a, const Vec3& c, const Vec3& p) {
    const Vec3 d = p - c;
    double q = 0;
    for (int i = 0; i < 3; ++i) q += (d[i] / a[i]) * (d[i] / a[i]);
    return q > 0 ? c + d / std::sqrt(q) : p;
}

Vec3 calcEllipsoidNormal(const Vec3& a, const Vec3& c, const Vec3& p) {
    Vec3 n;
    for (int i = 0; i < 3; ++i) n[i] = (p[i] - c[i]) / (a[i] * a[i]);
    return n.normalize();
}

}  // namespace atb::env
