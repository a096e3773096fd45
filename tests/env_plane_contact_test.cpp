// ATB plane-segment contact (F.1): the pure geometry and laws against hand values and a
// brute-force surface search, then the force element on small rigs (a 10 kg body on a Ground
// floor, two free bodies) for action and reaction, the exact deflection rate, the resting
// deflection mg/k, energy conservation and a contact that never pulls.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "env/function1d.h"
#include "env/plane_contact_force.h"
#include "env/plane_contact_law.h"
#include "support/contact_test_helpers.h"

namespace atb::env {
namespace {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;
using testing::makeConstant;
using testing::makeTable;
using testing::simulate;

constexpr double kTight = 1e-12;
constexpr double kGravity = 9.81;         // m/s^2
constexpr double kStiffness = 1e5;        // N/m, for the rigs' F(d) = k d
constexpr double kFullFriction = 0.0508;  // m/s, ATB's 2 in/s

// F(d) = k d up to 0.5 m, no damping, friction mu.
// The F.9 memory before any loading: F(d) is the loading curve.
UnloadingMemory makeFreshMemory(const ContactLaw& c) {
    return makeUnloadingMemory(c.force.function, c.unloading);
}

PlaneContact makeLinearContact(double k_N_per_m, double mu) {
    PlaneContact c;
    c.plane = "floor";
    c.segment = "ball";
    c.force = {"F", makeTable({{0, 0}, {0.5, 0.5 * k_N_per_m}})};
    c.friction = {"mu", makeConstant(mu)};
    return c;
}

// Viscous damping C h(ddot) = c ddot, for ddot >= 0 only (the decks' h) unless symmetric.
void addDamping(PlaneContact& c, double c_Ns_per_m, bool symmetric) {
    c.damping = NamedFunction{"C", makeConstant(c_Ns_per_m)};
    c.rate_factor = NamedFunction{
        "h", symmetric ? makeTable({{-10, -10}, {10, 10}}) : makeTable({{0, 0}, {10, 10}})};
}

// The Ground floor y = 0 with normal +y, bounded to x, z in [-1, 1].
Plane makeFloor(bool bounded) {
    Plane p;
    p.name = "floor";
    p.p1_m = {-1, 0, -1};
    p.p2_m = {-1, 0, 1};
    p.p3_m = {1, 0, -1};
    p.bounded = bounded;
    return p;
}

// Heights above the plane of points on the ellipsoid's surface, on a latitude-longitude grid.
double calcLowestSampledHeight(const Vec3& a, const Rotation& R_PE, const Vec3& p_P_center,
                               const PlaneGeometry& plane, int samples) {
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= samples; ++i) {
        const double theta = SimTK::Pi * i / samples;
        for (int j = 0; j < 2 * samples; ++j) {
            const double phi = SimTK::Pi * j / samples;
            const Vec3 x_E(a[0] * std::sin(theta) * std::cos(phi),
                           a[1] * std::sin(theta) * std::sin(phi), a[2] * std::cos(theta));
            const Vec3 x_P = p_P_center + R_PE * x_E;
            lowest = std::min(lowest, ~plane.normal_P * (x_P - plane.p1_P));
        }
    }
    return lowest;
}

TEST(PlaneContactLaw, PlaneGeometryFromPoints) {
    Plane p;
    p.name = "seat";
    p.p1_m = {1, 0, 0};
    p.p2_m = {3, 0, 0};
    p.p3_m = {1, 0.5, 0};
    const PlaneGeometry g = makePlaneGeometry(p);
    EXPECT_NEAR((g.edge1_P - Vec3(2, 0, 0)).norm(), 0, kTight);
    EXPECT_NEAR((g.edge2_P - Vec3(0, 0.5, 0)).norm(), 0, kTight);
    EXPECT_NEAR((g.normal_P - Vec3(0, 0, 1)).norm(), 0, kTight);  // x cross y
    std::swap(p.p2_m, p.p3_m);
    EXPECT_NEAR((makePlaneGeometry(p).normal_P - Vec3(0, 0, -1)).norm(), 0, kTight);
}

TEST(PlaneContactLaw, DegeneratePlaneThrowsNamingIt) {
    Plane p;
    p.name = "pedal";
    p.p1_m = {0, 0, 0};
    p.p2_m = {1, 1, 1};
    p.p3_m = {2, 2, 2};
    try {
        makePlaneGeometry(p);
        FAIL() << "collinear points accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("pedal"), std::string::npos) << e.what();
    }
    p.p3_m = p.p1_m;
    EXPECT_THROW(makePlaneGeometry(p), std::invalid_argument);
}

// Sphere r = 0.1 with its centre 0.08 above the floor: d = 0.02, deepest point 0.1 below the
// centre whatever the sphere's orientation.
TEST(PlaneContactLaw, SpherePenetration) {
    const PlaneGeometry floor = makePlaneGeometry(makeFloor(false));
    const Rotation R_PE(SimTK::BodyRotationSequence, 0.4, SimTK::XAxis, -1.1, SimTK::YAxis, 0.7,
                        SimTK::ZAxis);
    const Penetration p = calcPenetration(Vec3(0.1), R_PE, Vec3(0.3, 0.08, -0.2), floor);
    EXPECT_NEAR(p.deflection_m, 0.02, kTight);
    EXPECT_NEAR((R_PE * p.deepest_point_E - Vec3(0, -0.1, 0)).norm(), 0, kTight);
    EXPECT_TRUE(p.inside);
}

// Semi-axes (0.2, 0.1, 0.05) turned 30 deg about the floor normal's perpendicular z:
// n_E = Rz(-30 deg) y = (1/2, sqrt(3)/2, 0), s^2 = 0.04/4 + 0.01 * 3/4 = 0.0175, centre at 0.12:
// d = sqrt(0.0175) - 0.12 = 0.0122876; deepest point -(0.04/2, 0.01 sqrt(3)/2, 0)/s.
TEST(PlaneContactLaw, RotatedEllipsoidPenetration) {
    const PlaneGeometry floor = makePlaneGeometry(makeFloor(false));
    const Rotation R_PE(SimTK::Pi / 6, SimTK::ZAxis);
    const Penetration p = calcPenetration(Vec3(0.2, 0.1, 0.05), R_PE, Vec3(0, 0.12, 0), floor);
    const double s = std::sqrt(0.0175);
    EXPECT_NEAR(p.deflection_m, 0.0122875656, 1e-10);
    EXPECT_NEAR((p.deepest_point_E - Vec3(-0.02 / s, -0.005 * std::sqrt(3.0) / s, 0)).norm(), 0,
                kTight);
    // A centre 0.2 up is clear of the floor.
    EXPECT_LT(calcPenetration(Vec3(0.2, 0.1, 0.05), R_PE, Vec3(0, 0.2, 0), floor).deflection_m, 0);
}

// A tilted plane and a tumbled ellipsoid: the deepest point is on the surface, at height -d,
// and no sampled surface point is lower.
TEST(PlaneContactLaw, DeepestPointIsLowestSurfacePoint) {
    Plane tilted;
    tilted.name = "tilted";
    tilted.p1_m = {0.1, -0.2, 0.05};
    tilted.p2_m = {1.1, 0.0, 0.05};
    tilted.p3_m = {0.1, 0.1, 1.05};
    const PlaneGeometry plane = makePlaneGeometry(tilted);
    const Vec3 a(0.15, 0.09, 0.12);
    const Rotation R_PE(SimTK::BodyRotationSequence, 0.9, SimTK::ZAxis, -0.3, SimTK::YAxis, 2.1,
                        SimTK::XAxis);
    const Vec3 p_P_center =
        plane.p1_P + 0.2 * plane.edge1_P + 0.3 * plane.edge2_P + 0.07 * plane.normal_P;
    const Penetration p = calcPenetration(a, R_PE, p_P_center, plane);
    const Vec3& x = p.deepest_point_E;
    EXPECT_NEAR(std::pow(x[0] / a[0], 2) + std::pow(x[1] / a[1], 2) + std::pow(x[2] / a[2], 2), 1,
                kTight);
    const double deepestHeight = ~plane.normal_P * (p_P_center + R_PE * x - plane.p1_P);
    EXPECT_NEAR(deepestHeight, -p.deflection_m, kTight);
    const double lowest = calcLowestSampledHeight(a, R_PE, p_P_center, plane, 400);
    EXPECT_GE(lowest, deepestHeight - kTight);
    EXPECT_LT(lowest - deepestHeight, 1e-4);  // the grid comes close
    EXPECT_TRUE(p.inside);
}

TEST(PlaneContactLaw, BoundedPlaneNeedsContactPointInside) {
    const PlaneGeometry bounded = makePlaneGeometry(makeFloor(true));
    const PlaneGeometry unbounded = makePlaneGeometry(makeFloor(false));
    const Rotation I;
    EXPECT_TRUE(calcPenetration(Vec3(0.1), I, Vec3(0.95, 0.09, 0.5), bounded).inside);
    EXPECT_FALSE(calcPenetration(Vec3(0.1), I, Vec3(1.05, 0.09, 0.5), bounded).inside);
    EXPECT_FALSE(calcPenetration(Vec3(0.1), I, Vec3(0.5, 0.09, -1.01), bounded).inside);
    EXPECT_TRUE(calcPenetration(Vec3(0.1), I, Vec3(1.05, 0.09, 0.5), unbounded).inside);
    // A skewed parallelogram: edges z and (1, 0, 1). (0.5, 0.2) is inside its bounding box but
    // at a = -0.3, b = 0.5; (0.5, 1.0) is at a = b = 0.5.
    Plane skewed = makeFloor(true);
    skewed.p1_m = {0, 0, 0};
    skewed.p2_m = {0, 0, 1};
    skewed.p3_m = {1, 0, 1};
    const PlaneGeometry g = makePlaneGeometry(skewed);
    EXPECT_FALSE(calcPenetration(Vec3(0.1), I, Vec3(0.5, 0.09, 0.2), g).inside);
    EXPECT_TRUE(calcPenetration(Vec3(0.1), I, Vec3(0.5, 0.09, 1.0), g).inside);
}

// The unit square x, z in [0, 1] of the floor y = 0 (edges along z and x, normal +y), bounded by
// `rule`.
PlaneGeometry makeUnitSquare(PlaneEdgeRule rule) {
    Plane p = makeFloor(true);
    p.p1_m = {0, 0, 0};
    p.p2_m = {0, 0, 1};
    p.p3_m = {1, 0, 0};
    p.edge_rule = rule;
    return makePlaneGeometry(p);
}

// A sphere of radius 0.1 at height 0.06 above the unit square: d = 0.04 and the cut circle has
// radius sqrt(0.1^2 - 0.06^2) = 0.08 about the centre's projection (x, z).
bool isSphereCounted(double x, double z, PlaneEdgeRule rule) {
    return calcPenetration(Vec3(0.1), Rotation(), Vec3(x, 0.06, z), makeUnitSquare(rule)).inside;
}

TEST(PlaneContactLaw, CutAreaCountsTheCutCircleOverAnEdge) {
    const PlaneEdgeRule point = PlaneEdgeRule::ContactPoint, area = PlaneEdgeRule::CutArea;
    // Centre projected at x = 1.05, outside: the circle reaches x = 0.97, over the edge x = 1.
    EXPECT_FALSE(isSphereCounted(1.05, 0.5, point));
    EXPECT_TRUE(isSphereCounted(1.05, 0.5, area));
    // At x = 1.09 the circle ends at 1.01: neither rule counts it.
    EXPECT_FALSE(isSphereCounted(1.09, 0.5, point));
    EXPECT_FALSE(isSphereCounted(1.09, 0.5, area));
    // The circle touches x = 1 at x = 1.08: a tangency has no area, the threshold is sharp.
    EXPECT_TRUE(isSphereCounted(1.08 - 1e-9, 0.5, area));
    EXPECT_FALSE(isSphereCounted(1.08 + 1e-9, 0.5, area));
    // Inside the square both count.
    EXPECT_TRUE(isSphereCounted(0.5, 0.5, point));
    EXPECT_TRUE(isSphereCounted(0.5, 0.5, area));
}

TEST(PlaneContactLaw, CutAreaNearACornerNeedsTheCornerInsideTheCircle) {
    const PlaneEdgeRule area = PlaneEdgeRule::CutArea;
    // Centre (1.05, 1.05): the corner (1, 1) is 0.0707 < 0.08 away.
    EXPECT_TRUE(isSphereCounted(1.05, 1.05, area));
    EXPECT_TRUE(isSphereCounted(-0.05, -0.05, area));
    // Centre (1.06, 1.06): 0.0849 > 0.08 from the corner, so no overlap, although the circle
    // crosses both lines x = 1 and z = 1 (0.06 < 0.08 from each).
    EXPECT_FALSE(isSphereCounted(1.06, 1.06, area));
    EXPECT_FALSE(isSphereCounted(-0.06, 1.06, area));
    EXPECT_FALSE(isSphereCounted(1.06, -0.06, PlaneEdgeRule::ContactPoint));
}

TEST(PlaneContactLaw, CutAreaNeedsTheEllipsoidToCutThePlane) {
    const PlaneGeometry square = makeUnitSquare(PlaneEdgeRule::CutArea);
    const Penetration clear = calcPenetration(Vec3(0.1), Rotation(), Vec3(0.5, 0.11, 0.5), square);
    EXPECT_LT(clear.deflection_m, 0);
    EXPECT_FALSE(clear.inside);
    // On an unbounded plane the rule is not used.
    Plane unbounded = makeFloor(false);
    unbounded.edge_rule = PlaneEdgeRule::CutArea;
    EXPECT_TRUE(
        calcPenetration(Vec3(0.1), Rotation(), Vec3(5, 0.06, 0), makePlaneGeometry(unbounded))
            .inside);
}

// min over an (n+1) x (n+1) grid on the unit square of Q = (x - c)^T M (x - c) - 1,
// M = R diag(1/a^2) R^T, straight from the definition.
double calcGridMinimumOfQ(const Vec3& a, const Rotation& R_PE, const Vec3& p_P_center, int n) {
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const Vec3 x_E = ~R_PE * (Vec3(double(i) / n, 0, double(j) / n) - p_P_center);
            const Vec3 scaled(x_E[0] / a[0], x_E[1] / a[1], x_E[2] / a[2]);
            lowest = std::min(lowest, scaled.normSqr() - 1);
        }
    return lowest;
}

// A rotated ellipsoid at d = 0.03 over centres around and across the square's edges and corners:
// the cut-area test agrees with a 201 x 201 grid search for Q < 0 wherever the grid minimum is
// clear of 0 by more than its resolution (Q'' (h/2)^2 / 2 ~ 5e-3 for a >= 0.05, h = 0.005).
TEST(PlaneContactLaw, CutAreaAgreesWithGridSearchForRotatedEllipsoid) {
    const Vec3 a(0.3, 0.12, 0.05);
    const Rotation R_PE(SimTK::BodyRotationSequence, 0.4, SimTK::XAxis, -0.7, SimTK::YAxis, 1.1,
                        SimTK::ZAxis);
    const PlaneGeometry square = makeUnitSquare(PlaneEdgeRule::CutArea);
    const double s = calcPenetration(a, R_PE, Vec3(0), square).deflection_m;  // h = 0: d = s
    int compared = 0, counted = 0, countedOnlyByArea = 0;
    for (int i = 0; i <= 12; ++i)
        for (int j = 0; j <= 12; ++j) {
            const Vec3 p_P_center(-0.3 + 1.6 * i / 12, s - 0.03, -0.3 + 1.6 * j / 12);
            const double gridMinimum = calcGridMinimumOfQ(a, R_PE, p_P_center, 200);
            if (std::abs(gridMinimum) < 0.02) continue;
            ++compared;
            const Penetration p = calcPenetration(a, R_PE, p_P_center, square);
            ASSERT_NEAR(p.deflection_m, 0.03, kTight);
            EXPECT_EQ(p.inside, gridMinimum < 0) << "centre " << p_P_center;
            counted += p.inside;
            countedOnlyByArea +=
                p.inside &&
                !calcPenetration(a, R_PE, p_P_center, makeUnitSquare(PlaneEdgeRule::ContactPoint))
                     .inside;
        }
    EXPECT_GT(compared, 150);  // of 169
    EXPECT_GT(counted, 0);
    EXPECT_LT(counted, compared);
    EXPECT_GT(countedOnlyByArea, 0);
}

// F(d): (0, 0), (0.01, 1000), (0.02, 3000) held beyond; C(d): (0, 0), (0.02, 4000);
// h: 0 below 0, h = ddot up to 1 m/s.
TEST(PlaneContactLaw, NormalForceFromTableWithAndWithoutDamping) {
    PlaneContact c;
    c.force = {"F", makeTable({{0, 0}, {0.01, 1000}, {0.02, 3000}})};
    EXPECT_EQ(calcNormalForce(c, makeFreshMemory(c), -0.001, 0), 0);
    EXPECT_EQ(calcNormalForce(c, makeFreshMemory(c), 0, 0), 0);
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.005, 0), 500, 1e-9);
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.015, 0.5), 2000, 1e-9);
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.03, 0), 3000, 1e-9);  // held at F(max)
    c.damping = NamedFunction{"C", makeTable({{0, 0}, {0.02, 4000}})};
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.015, 0.5), 2000,
                1e-9);  // C without h: no damping
    c.rate_factor = NamedFunction{"h", makeTable({{0, 0}, {1, 1}})};
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.015, 0.5), 2000 + 3000 * 0.5,
                1e-9);  // loading
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.015, -0.5), 2000,
                1e-9);  // unloading: h = 0
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.015, 3.0), 2000 + 3000,
                1e-9);                                                     // h held at 1
    c.rate_force = NamedFunction{"k", makeTable({{-1, -100}, {1, 100}})};  // F.1 NF4 < 0: + k(ddot)
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.015, 0.5), 2000 + 3000 * 0.5 + 50, 1e-9);
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.015, -0.5), 2000 - 50, 1e-9);
    EXPECT_EQ(calcNormalForce(c, makeFreshMemory(c), -0.001, 0.5), 0);  // apart: no rate force
}

TEST(PlaneContactLaw, NormalForceNeverPulls) {
    PlaneContact c;
    c.force = {"F", makeTable({{0, 0}, {0.01, 1000}})};
    c.damping = NamedFunction{"C", makeTable({{0, 0}, {0.01, 2000}})};
    c.rate_factor = NamedFunction{"h", makeTable({{-1, -1}, {1, 1}})};
    EXPECT_NEAR(calcNormalForce(c, makeFreshMemory(c), 0.005, -0.2), 500 - 1000 * 0.2, 1e-9);
    EXPECT_EQ(calcNormalForce(c, makeFreshMemory(c), 0.005, -1.0), 0);  // 500 - 1000 < 0, clipped
}

TEST(PlaneContactLaw, FrictionMagnitudeAndDirection) {
    const double mu = 0.5, fn = 100;
    const Vec3 fast = calcFrictionForce(mu, fn, Vec3(0.1, 0, 0), kFullFriction);
    EXPECT_NEAR((fast - Vec3(-50, 0, 0)).norm(), 0, kTight);  // full mu F_n against v_t
    // Half of v_full: mu F_n x (2 - x) = 50 * 0.5 * 1.5 = 37.5, against v_t.
    const Vec3 v_slip(0, 0.6 * kFullFriction / 2, 0.8 * kFullFriction / 2);
    const Vec3 half = calcFrictionForce(mu, fn, v_slip, kFullFriction);
    EXPECT_NEAR((half + 37.5 * v_slip / v_slip.norm()).norm(), 0, 1e-12);
    EXPECT_EQ(calcFrictionForce(mu, fn, Vec3(0), kFullFriction).norm(), 0);
    EXPECT_NEAR(calcFrictionForce(mu, -fn, Vec3(0.1, 0, 0), kFullFriction)[0], -50, kTight);
}

// Value and slope are continuous at v_full: |F_t| = mu F_n x (2 - x) has slope 0 at x = 1.
TEST(PlaneContactLaw, FrictionContinuousAtFullVelocity) {
    const double mu = 0.4, fn = 250, full = mu * fn, h = 1e-7;
    auto magnitude = [&](double speed) {
        return calcFrictionForce(mu, fn, Vec3(speed, 0, 0), kFullFriction).norm();
    };
    EXPECT_NEAR(magnitude(kFullFriction), full, 1e-12);
    EXPECT_NEAR(magnitude(kFullFriction * (1 - 1e-9)), full, 1e-6);
    EXPECT_NEAR(magnitude(kFullFriction * (1 + 1e-9)), full, 1e-12);
    const double slopeBelow = (magnitude(kFullFriction) - magnitude(kFullFriction - h)) / h;
    EXPECT_NEAR(slopeBelow, 0, 1e-2);  // against mu F_n / v_full ~ 2000 N s/m at x = 0
}

TEST(PlaneContactLaw, ElasticEnergyIsIntegralOfForce) {
    const PlaneContact c = makeLinearContact(kStiffness, 0);
    EXPECT_NEAR(calcElasticEnergy(c, 0.01), 0.5 * kStiffness * 0.01 * 0.01, 1e-9);
    EXPECT_EQ(calcElasticEnergy(c, -0.01), 0);
    PlaneContact table;
    table.force = {"F", makeTable({{0, 0}, {0.01, 1000}, {0.02, 3000}})};
    EXPECT_NEAR(calcElasticEnergy(table, 0.015), 5 + 0.005 * (1000 + 2000) / 2, 1e-9);
}

// A 10 kg solid ellipsoid on a Free mobilizer (or a Slider along Ground y), its contact
// ellipsoid at its origin, against the Ground floor (plane points in Ground's frame), with
// optional gravity along -y.
struct FloorRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    PlaneContact spec;
    MobilizedBody body;
    const PlaneContactForce* contact = nullptr;

    FloorRig(PlaneContact contactSpec, const Vec3& semi_axes, bool bounded, bool gravity,
             bool slider = false, PlaneEdgeRule rule = PlaneEdgeRule::ContactPoint)
        : spec(std::move(contactSpec)) {
        const SimTK::Body::Rigid rigid(SimTK::MassProperties(
            10, Vec3(0),
            SimTK::UnitInertia(0.2 * (semi_axes[1] * semi_axes[1] + semi_axes[2] * semi_axes[2]),
                               0.2 * (semi_axes[0] * semi_axes[0] + semi_axes[2] * semi_axes[2]),
                               0.2 * (semi_axes[0] * semi_axes[0] + semi_axes[1] * semi_axes[1]))));
        if (slider) {  // translation along Ground y, body axes kept parallel to Ground's
            const Transform X_y(Rotation(SimTK::Pi / 2, SimTK::ZAxis), Vec3(0));
            body = MobilizedBody::Slider(matter.Ground(), X_y, rigid, X_y);
        } else {
            body = MobilizedBody::Free(matter.Ground(), rigid);
        }
        Plane floor = makeFloor(bounded);
        floor.edge_rule = rule;
        ContactPair pair{
            &spec,  makePlaneGeometry(floor), matter.Ground(), Transform(), body, semi_axes,
            Vec3(0)};
        auto* impl = new PlaneContactForce(forces, atb::body::addBodyKinematics(forces), {pair});
        contact = impl;
        const SimTK::Force::Custom element(forces, impl);  // the subsystem owns impl
        if (gravity) SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, kGravity);
        system.realizeTopology();
    }

    ContactState calcState(const State& s) const { return contact->calcContactStates(s).at(0); }

    double calcEnergy(const State& s) const {
        system.realize(s, SimTK::Stage::Dynamics);
        return system.calcEnergy(s);
    }
};

TEST(PlaneContactForce, ContactPointAlongPenetrationLine) {
    FloorRig rig(makeLinearContact(kStiffness, 0), Vec3(0.1), true, false);
    State s = rig.system.getDefaultState();
    rig.body.setQToFitTransform(s, Transform(Vec3(0.2, 0.08, -0.3)));
    rig.system.realize(s, SimTK::Stage::Velocity);
    ContactState c = rig.calcState(s);
    EXPECT_NEAR(c.deflection_m, 0.02, kTight);
    EXPECT_NEAR(c.normal_force_N, kStiffness * 0.02, 1e-6);
    EXPECT_NEAR((c.point_G - Vec3(0.2, 0, -0.3)).norm(), 0, kTight);  // fraction 1: on the plane
    EXPECT_NEAR((c.force_G - Vec3(0, kStiffness * 0.02, 0)).norm(), 0, 1e-6);
    rig.spec.contact_point_fraction = 0;
    EXPECT_NEAR((rig.calcState(s).point_G - Vec3(0.2, -0.02, -0.3)).norm(), 0, kTight);
    // Off the bounded floor: no force, the deflection is still reported.
    rig.body.setQToFitTransform(s, Transform(Vec3(1.2, 0.08, -0.3)));
    rig.system.realize(s, SimTK::Stage::Velocity);
    c = rig.calcState(s);
    EXPECT_NEAR(c.deflection_m, 0.02, kTight);
    EXPECT_EQ(c.normal_force_N, 0);
    EXPECT_EQ(c.force_G.norm(), 0);
}

// Under the cut-area rule a ball whose centre is off the floor (x = 1.05 > 1) but whose cut
// circle (radius 0.08) reaches over the edge pushes with k d at its contact point, which lies off
// the floor: the rule decides whether the force acts, not where.
TEST(PlaneContactForce, CutAreaForceActsAtTheContactPointOffTheFloor) {
    FloorRig rig(makeLinearContact(kStiffness, 0), Vec3(0.1), true, false, false,
                 PlaneEdgeRule::CutArea);
    State s = rig.system.getDefaultState();
    rig.body.setQToFitTransform(s, Transform(Vec3(1.05, 0.06, -0.3)));
    rig.system.realize(s, SimTK::Stage::Velocity);
    const ContactState c = rig.calcState(s);
    EXPECT_NEAR(c.deflection_m, 0.04, kTight);
    EXPECT_NEAR((c.point_G - Vec3(1.05, 0, -0.3)).norm(), 0, kTight);
    EXPECT_NEAR((c.force_G - Vec3(0, kStiffness * 0.04, 0)).norm(), 0, 1e-6);
    rig.body.setQToFitTransform(s, Transform(Vec3(1.09, 0.06, -0.3)));  // the circle ends at 1.01
    rig.system.realize(s, SimTK::Stage::Velocity);
    EXPECT_EQ(rig.calcState(s).normal_force_N, 0);
}

TEST(PlaneContactForce, RejectsInvalidPairs) {
    const PlaneContact spec = makeLinearContact(kStiffness, 0);
    SimTK::MultibodySystem system;
    const SimTK::GeneralForceSubsystem forces(system);
    const atb::body::BodyKinematicsCache kinematics(forces);
    ContactPair pair{&spec,           makePlaneGeometry(makeFloor(true)),
                     MobilizedBody(), Transform(),
                     MobilizedBody(), Vec3(0.1, 0.0, 0.1),
                     Vec3(0)};
    EXPECT_THROW(PlaneContactForce(forces, kinematics, {pair}), std::invalid_argument);
    pair.semi_axes = Vec3(0.1);
    EXPECT_NO_THROW(PlaneContactForce(forces, kinematics, {pair}));
    PlaneContact slow = spec;
    slow.friction_velocity_m_per_s = 0;
    pair.spec = &slow;
    EXPECT_THROW(PlaneContactForce(forces, kinematics, {pair}), std::invalid_argument);
    PlaneContact beyond = spec;
    beyond.contact_point_fraction = 1.5;
    pair.spec = &beyond;
    EXPECT_THROW(PlaneContactForce(forces, kinematics, {pair}), std::invalid_argument);
    pair.spec = nullptr;
    EXPECT_THROW(PlaneContactForce(forces, kinematics, {pair}), std::invalid_argument);
}

// The plane fixed (through X_B_P) in a second free body; both bodies move and spin.
struct TwoBodyRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    PlaneContact spec;
    MobilizedBody::Free plate;
    MobilizedBody::Free segment;
    const PlaneContactForce* contact = nullptr;
    State state;

    TwoBodyRig()
        : spec(makeLinearContact(kStiffness, 0.6)),
          plate(matter.Ground(),
                SimTK::Body::Rigid(SimTK::MassProperties(5, Vec3(0), SimTK::UnitInertia(1)))),
          segment(matter.Ground(),
                  SimTK::Body::Rigid(SimTK::MassProperties(3, Vec3(0), SimTK::UnitInertia(0.01)))) {
        addDamping(spec, 800, false);
        spec.contact_point_fraction = 0.4;
        const Transform X_B_P(Rotation(0.3, SimTK::XAxis), Vec3(0.1, 0.2, 0));
        const Vec3 semi_axes(0.1, 0.08, 0.06), p_S_center(0.02, -0.01, 0.03);
        ContactPair pair{
            &spec,     makePlaneGeometry(makeFloor(false)), plate, X_B_P, segment, semi_axes,
            p_S_center};
        auto* impl = new PlaneContactForce(forces, atb::body::addBodyKinematics(forces), {pair});
        contact = impl;
        const SimTK::Force::Custom element(forces, impl);  // the subsystem owns impl
        system.realizeTopology();
        state = system.getDefaultState();
        const Transform X_GB(Rotation(-0.2, SimTK::ZAxis), Vec3(0.3, -0.1, 0.2));
        plate.setQToFitTransform(state, X_GB);
        plate.setUToFitVelocity(state, SimTK::SpatialVec(Vec3(0.5, -1, 0.3), Vec3(0.2, 0.4, -0.1)));
        // The ellipsoid's centre 0.05 above the plane (min semi-axis 0.06), tumbled.
        const Vec3 p_G_center = X_GB * X_B_P * Vec3(0.1, 0.05, 0.2);
        const Rotation R_GS(SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, 0.5, SimTK::YAxis, -0.2,
                            SimTK::ZAxis);
        segment.setQToFitTransform(state, Transform(R_GS, p_G_center - R_GS * p_S_center));
        segment.setUToFitVelocity(state, SimTK::SpatialVec(Vec3(2, -1, 3), Vec3(0.5, -0.3, 0.8)));
        system.realize(state, SimTK::Stage::Velocity);
    }
};

TEST(PlaneContactForce, EqualAndOppositeOnTheTwoBodies) {
    TwoBodyRig rig;
    const ContactState c = rig.contact->calcContactStates(rig.state).at(0);
    ASSERT_GT(c.normal_force_N, 0);
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(rig.matter.getNumBodies(),
                                                 SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particleForces;
    SimTK::Vector mobilityForces(rig.matter.getNumMobilities(), 0.0);
    rig.contact->calcForce(rig.state, bodyForces, particleForces, mobilityForces);
    const SimTK::SpatialVec& onSegment = bodyForces[rig.segment.getMobilizedBodyIndex()];
    EXPECT_NEAR((onSegment[1] - c.force_G).norm(), 0, 1e-9);
    Vec3 force(0), moment_G(0);  // moments about the Ground origin
    for (SimTK::MobodIndex i(0); i < rig.matter.getNumBodies(); ++i) {
        const Vec3 p_G_origin = rig.matter.getMobilizedBody(i).getBodyOriginLocation(rig.state);
        force += bodyForces[i][1];
        moment_G += bodyForces[i][0] + p_G_origin % bodyForces[i][1];
    }
    EXPECT_NEAR(force.norm(), 0, 1e-9 * c.force_G.norm());
    EXPECT_NEAR(moment_G.norm(), 0, 1e-9 * c.force_G.norm());
    EXPECT_GT(c.force_G.norm(), c.normal_force_N);  // friction acts too
}

// ddot from velocities (envelope theorem) against a central difference of d along the motion.
TEST(PlaneContactForce, DeflectionRateMatchesFiniteDifference) {
    TwoBodyRig rig;
    const double rate = rig.contact->calcContactStates(rig.state).at(0).deflection_rate_m_per_s;
    const double h = 1e-6;
    auto deflectionAt = [&](double dt) {
        State s = rig.state;
        s.updQ() = rig.state.getQ() + dt * rig.state.getQDot();
        rig.system.realize(s, SimTK::Stage::Velocity);
        return rig.contact->calcContactStates(s).at(0).deflection_m;
    };
    const double finiteDifference = (deflectionAt(h) - deflectionAt(-h)) / (2 * h);
    EXPECT_GT(std::abs(rate), 0.1);
    EXPECT_NEAR(rate, finiteDifference, 1e-7);
}

// F(d) = k d with damping while loading: the ball settles at d = mg/k, carrying m g.
TEST(PlaneContactForce, BallSettlesAtWeightOverStiffness) {
    PlaneContact spec = makeLinearContact(kStiffness, 0.5);
    addDamping(spec, 1000, false);
    FloorRig rig(spec, Vec3(0.1), true, true);
    State s = rig.system.getDefaultState();
    rig.body.setQToFitTransform(s, Transform(Vec3(0.1, 0.1, -0.2)));  // touching, at rest
    ContactState c;
    simulate(rig.system, s, 2.0, 0.5, 1e-8,
             [&](const State& sample) { c = rig.calcState(sample); });
    const double weight = 10 * kGravity;
    EXPECT_NEAR(c.deflection_m, weight / kStiffness, 1e-5 * weight / kStiffness);
    EXPECT_NEAR(c.normal_force_N, weight, 1e-5 * weight);
    EXPECT_NEAR((c.force_G - Vec3(0, weight, 0)).norm(), 0, 1e-5 * weight);
    EXPECT_NEAR(c.deflection_rate_m_per_s, 0, 1e-6);
}

// No damping, no friction: a spinning ellipsoid dropped on the unbounded floor keeps
// KE + gravity PE + contact energy, and the contact pushes at every sample.
TEST(PlaneContactForce, ElasticDropConservesEnergy) {
    FloorRig rig(makeLinearContact(kStiffness, 0), Vec3(0.15, 0.09, 0.12), false, true);
    State s = rig.system.getDefaultState();
    rig.body.setQToFitTransform(s, Transform(Rotation(0.4, SimTK::XAxis), Vec3(0, 0.2, 0)));
    rig.body.setUToFitVelocity(s, SimTK::SpatialVec(Vec3(1, 2, 0.5), Vec3(0.3, 0, 0)));
    const double initial = rig.calcEnergy(s);
    double maxError = 0, maxForce = 0, minForce = 0;
    simulate(rig.system, s, 0.6, 1e-3, 1e-8, [&](const State& sample) {
        maxError = std::max(maxError, std::abs(rig.calcEnergy(sample) - initial));
        const ContactState c = rig.calcState(sample);
        maxForce = std::max(maxForce, c.normal_force_N);
        minForce = std::min(minForce, ~c.force_G * Vec3(0, 1, 0));
    });
    EXPECT_GT(maxForce, 500);  // it hit the floor hard
    EXPECT_EQ(minForce, 0);
    EXPECT_LT(maxError, 1e-5 * std::abs(initial));
}

// A ball on a vertical slider dropped onto the floor with the F.9 rule R = 0.6, G = 0.2 on its
// linear F(d) (no clipping for R in [0.533, 0.8]): the energy of each free flight (out of
// contact) against the first one and the first contact's largest deflection.
struct Drop {
    std::vector<double> flight_energy_J;
    double first_max_deflection_m = 0;
};

Drop dropWithUnloading(double r) {
    PlaneContact spec = makeLinearContact(kStiffness, 0);
    spec.unloading.r_factor = NamedFunction{"R", makeConstant(r)};
    spec.unloading.permanent_set = NamedFunction{"G", makeConstant(0.2)};
    FloorRig rig(spec, Vec3(0.1), false, true, true);
    State s = rig.system.getDefaultState();
    rig.body.setOneQ(s, 0, 0.15);  // the ball's bottom 5 cm above the floor
    Drop drop;
    bool flying = true, firstContact = true;
    simulate(rig.system, s, 1.5, 1e-4, 1e-9, [&](const State& sample) {
        const double d = rig.calcState(sample).deflection_m;
        if (d <= 0 && !flying) drop.flight_energy_J.push_back(rig.calcEnergy(sample));
        if (d <= 0 && !flying) firstContact = false;
        if (firstContact) drop.first_max_deflection_m = std::max(drop.first_max_deflection_m, d);
        flying = d <= 0;
    });
    return drop;
}

// Verify R = 1 bounces elastically and R = 0.6 loses (1 - R) of the first loading work
// k d_max^2 / 2, then more energy on every later bounce.
TEST(PlaneContactForce, DropWithRFactorLosesEnergyEachBounce) {
    const Drop elastic = dropWithUnloading(1);
    ASSERT_GE(elastic.flight_energy_J.size(), 3u);
    for (double e : elastic.flight_energy_J) EXPECT_NEAR(e, elastic.flight_energy_J[0], 1e-5);
    const Drop lossy = dropWithUnloading(0.6);
    ASSERT_GE(lossy.flight_energy_J.size(), 3u);
    const double work =
        0.5 * kStiffness * lossy.first_max_deflection_m * lossy.first_max_deflection_m;
    EXPECT_NEAR(elastic.flight_energy_J[0] - lossy.flight_energy_J[0], 0.4 * work, 0.01 * work);
    for (std::size_t i = 1; i < lossy.flight_energy_J.size(); ++i)
        EXPECT_LT(lossy.flight_energy_J[i], lossy.flight_energy_J[i - 1] - 1e-4) << "bounce " << i;
}

// Symmetric viscous damping would pull while the ball rebounds (F(d) + c ddot < 0 at d > 0);
// the clip keeps F_n >= 0 throughout.
TEST(PlaneContactForce, ReboundNeverPulls) {
    PlaneContact spec = makeLinearContact(kStiffness, 0);
    addDamping(spec, 500, true);
    FloorRig rig(spec, Vec3(0.1), false, true, true);
    State s = rig.system.getDefaultState();
    rig.body.setOneQ(s, 0, 0.15);
    bool clipped = false;
    double minForce = 0;
    simulate(rig.system, s, 0.4, 2e-4, 1e-7, [&](const State& sample) {
        const ContactState c = rig.calcState(sample);
        minForce = std::min({minForce, c.normal_force_N, c.force_G[1]});
        const double unclipped = kStiffness * c.deflection_m + 500 * c.deflection_rate_m_per_s;
        clipped = clipped || (c.deflection_m > 0 && unclipped < 0 && c.normal_force_N == 0);
    });
    EXPECT_TRUE(clipped);
    EXPECT_EQ(minForce, 0);
}

}  // namespace
}  // namespace atb::env
