#include "env/plane_contact_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "env/function1d.h"

namespace atb::env {

using SimTK::Vec3;

namespace {

// Edges whose sine of the angle between them is below this are taken as collinear.
constexpr double kMinEdgeSine = 1e-9;

Vec3 toVec3(const Vector3& v) { return Vec3(v[0], v[1], v[2]); }

// Whether the point q (in P, on the plane) lies in the parallelogram p1 + a edge1 + b edge2,
// a, b in [0, 1]: solves the 2x2 Gram system for (a, b) by Cramer's rule.
bool isInParallelogram(const PlaneGeometry& plane, const Vec3& q_P) {
    const Vec3 r = q_P - plane.p1_P;
    const double g11 = ~plane.edge1_P * plane.edge1_P;
    const double g12 = ~plane.edge1_P * plane.edge2_P;
    const double g22 = ~plane.edge2_P * plane.edge2_P;
    const double r1 = ~plane.edge1_P * r;
    const double r2 = ~plane.edge2_P * r;
    const double det = g11 * g22 - g12 * g12;
    const double a = (r1 * g22 - r2 * g12) / det;
    const double b = (r2 * g11 - r1 * g12) / det;
    return a >= 0 && a <= 1 && b >= 0 && b <= 1;
}

// The squared distance from the origin to the segment from x0 to x0 + edge.
double calcSquaredDistanceToSegment(const Vec3& x0, const Vec3& edge) {
    const double s = std::clamp(-(~edge * x0) / (~edge * edge), 0.0, 1.0);
    return (x0 + s * edge).normSqr();
}

// The squared distance from the origin to the parallelogram: to its plane when the origin's
// foot lies inside it, otherwise to the nearest of its four edges.
double calcSquaredDistanceFromOrigin(const PlaneGeometry& g) {
    const Vec3 normal = (g.edge1_P % g.edge2_P).normalize();
    const double height = ~normal * g.p1_P;
    if (isInParallelogram(g, height * normal)) return height * height;
    const Vec3 p4 = g.p1_P + g.edge1_P + g.edge2_P;
    return std::min({calcSquaredDistanceToSegment(g.p1_P, g.edge1_P),
                     calcSquaredDistanceToSegment(g.p1_P, g.edge2_P),
                     calcSquaredDistanceToSegment(p4, -g.edge1_P),
                     calcSquaredDistanceToSegment(p4, -g.edge2_P)});
}

}  // namespace

bool isCutEllipseOverParallelogram(const Vec3& semi_axes_m, const SimTK::Rotation& R_PE,
                                   const Vec3& p_P_center, const PlaneGeometry& plane) {
    const Vec3 inverseAxes(1 / semi_axes_m[0], 1 / semi_axes_m[1], 1 / semi_axes_m[2]);
    const auto toScaled = [&](const Vec3& v_P) {
        return (~R_PE * v_P).elementwiseMultiply(inverseAxes);
    };
    PlaneGeometry scaled;  // the parallelogram in z = diag(1/a) R_PE^T (x - c)
    scaled.p1_P = toScaled(plane.p1_P - p_P_center);
    scaled.edge1_P = toScaled(plane.edge1_P);
    scaled.edge2_P = toScaled(plane.edge2_P);
    return calcSquaredDistanceFromOrigin(scaled) < 1;
}

PlaneGeometry makePlaneGeometry(const Plane& plane) {
    PlaneGeometry g;
    g.p1_P = toVec3(plane.p1_m);
    g.edge1_P = toVec3(plane.p2_m) - g.p1_P;
    g.edge2_P = toVec3(plane.p3_m) - g.p1_P;
    g.bounded = plane.bounded;
    g.edge_rule = plane.edge_rule;
    const Vec3 cross = g.edge1_P % g.edge2_P;  // D.2: n = (P2 - P1) x (P3 - P1), normalised
    const double crossNorm = cross.norm();
    if (!(crossNorm > kMinEdgeSine * g.edge1_P.norm() * g.edge2_P.norm()))
        throw std::invalid_argument("plane '" + plane.name +
                                    "': points p1, p2, p3 are coincident or collinear");
    g.normal_P = cross / crossNorm;
    return g;
}

Penetration calcPenetration(const Vec3& semi_axes_m, const SimTK::Rotation& R_PE,
                            const Vec3& p_P_center, const PlaneGeometry& plane) {
    const Vec3 n_E = ~R_PE * plane.normal_P;
    const Vec3 a2n_E = semi_axes_m.elementwiseMultiply(semi_axes_m).elementwiseMultiply(n_E);
    const double s = std::sqrt(~n_E * a2n_E);                      // half-extent along n
    const double h = ~plane.normal_P * (p_P_center - plane.p1_P);  // centre height above the plane
    Penetration p;
    p.deflection_m = s - h;
    p.deepest_point_E = -a2n_E / s;  // support point: maximises -n . x over the ellipsoid
    if (plane.bounded && plane.edge_rule == PlaneEdgeRule::CutArea) {
        p.inside = isCutEllipseOverParallelogram(semi_axes_m, R_PE, p_P_center, plane);
    } else if (plane.bounded) {  // every point of the penetration line projects to the same point
        const Vec3 deepest_P = p_P_center + R_PE * p.deepest_point_E;
        const Vec3 projection_P = deepest_P + p.deflection_m * plane.normal_P;
        p.inside = isInParallelogram(plane, projection_P);
    }
    return p;
}

void validateContactLaw(const ContactLaw& contact, const std::string& name) {
    if (!(contact.friction_velocity_m_per_s > 0))
        throw std::invalid_argument(name + ": friction velocity must be > 0");
    const double fraction = contact.contact_point_fraction;
    if (!(fraction >= 0 && fraction <= 1))
        throw std::invalid_argument(name + ": contact point fraction must be in [0, 1]");
}

double calcNormalForce(const ContactLaw& contact, const UnloadingMemory& memory, double d_m,
                       double ddot_m_per_s) {
    if (d_m <= 0) return 0;
    double force = calcUnloadingForce(contact.force.function, contact.unloading, memory, d_m);
    if (contact.damping && contact.rate_factor)
        force += evaluateFunction(contact.damping->function, d_m) *
                 evaluateFunction(contact.rate_factor->function, ddot_m_per_s);
    if (contact.rate_force) force += evaluateFunction(contact.rate_force->function, ddot_m_per_s);
    return std::max(force, 0.0);
}

Vec3 calcFrictionForce(double mu, double normal_force_N, const Vec3& v_slip, double v_full) {
    const double speed = v_slip.norm();
    const double vTilde = speed >= v_full ? speed : v_full / (2 - speed / v_full);
    return -mu * std::abs(normal_force_N) * v_slip / vTilde;
}

double calcElasticEnergy(const ContactLaw& contact, double d_m) {
    return d_m > 0 ? integrateFunction(contact.force.function, 0, d_m) : 0;
}

}  // namespace atb::env
