// The friction rule at a belt point (env/belt_sliding.h, ATB HBELT/HPTURB): the point's frame,
// the clipped force and the slide across the belt, on hand-computed geometries.

#include <gtest/gtest.h>

#include <cmath>

#include "env/belt_sliding.h"

namespace atb::env {
namespace {

using SimTK::Vec3;

void expectNear(const Vec3& a, const Vec3& b, double tol) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

// A belt along x wrapping a surface whose normal is +z at the point: its neighbours lie below the
// tangent plane, at angle 0.3 rad on either side.
BeltPointFrame makeFrameAlongX() {
    const double a = 0.3;
    const Vec3 u_prev(-std::cos(a), 0, -std::sin(a)), u_next(std::cos(a), 0, -std::sin(a));
    return *calcBeltPointFrame(u_prev, u_next, Vec3(0, 0, 1));
}

TEST(BeltPointFrame, AcrossIsInTheSurfaceNormalToTheBeltAndAlongFollowsIt) {
    const BeltPointFrame f = makeFrameAlongX();
    // e1 = (u_next - u_prev) x e3 = (2 cos a, 0, 0) x (0, 0, 1), normalised: -y.
    expectNear(f.e1_G, Vec3(0, -1, 0), 1e-15);
    expectNear(f.e2_G, Vec3(1, 0, 0), 1e-15);  // e3 x e1
    expectNear(f.e3_G, Vec3(0, 0, 1), 1e-15);
}

TEST(BeltPointFrame, UndefinedWhereTheBeltRunsAlongTheNormal) {
    EXPECT_FALSE(calcBeltPointFrame(Vec3(0, 0, -1), Vec3(0, 0, 1), Vec3(0, 0, 1)));
}

TEST(BeltPointForce, EachTangentialPartIsClippedToItsCoefficientTimesTheNormalPart) {
    const BeltPointFrame f = makeFrameAlongX();
    // f = (3, 4, -2): across f.e1 = -4, along f.e2 = 3, normal -2. Limits 1 * 2 and 0.5 * 2.
    expectNear(calcLimitedBeltPointForce(Vec3(3, 4, -2), f, 1.0, 0.5), Vec3(1, 2, -2), 1e-14);
    // Within both limits nothing changes.
    expectNear(calcLimitedBeltPointForce(Vec3(0.5, -0.4, -2), f, 1.0, 0.5), Vec3(0.5, -0.4, -2),
               1e-14);
}

TEST(BeltEllipsoidSurface, ProjectionAlongTheRayFromTheCentreAndOutwardNormal) {
    const Vec3 a(2, 2, 2), c(1, 0, 0);
    expectNear(calcProjectionOnEllipsoid(a, c, Vec3(4, 0, 0)), Vec3(3, 0, 0), 1e-15);
    // An ellipsoid x^2/4 + y^2 + z^2/9 = 1 at (0, 0, 3) and at (2, 0, 0).
    const Vec3 b(2, 1, 3);
    expectNear(calcEllipsoidNormal(b, Vec3(0), Vec3(0, 0, 3)), Vec3(0, 0, 1), 1e-15);
    expectNear(calcEllipsoidNormal(b, Vec3(0), Vec3(2, 0, 0)), Vec3(1, 0, 0), 1e-15);
}

}  // namespace
}  // namespace atb::env
