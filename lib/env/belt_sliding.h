#pragma once
// How a belt point with friction carries the belt, as pure functions (ATB V.3 HBELT and HPTURB,
// the F.8.d.1 friction function NF5; the project's reading of them).
//
// At a belt point on an ellipsoid the belt's two spans pull the body with the net force
//     f = T_next u_next + T_prev u_prev,   u = unit vector from the point to a neighbour.
// ATB splits f in the point's frame: e3 the ellipsoid's outward normal, e1 = (u_next - u_prev) x e3
// across the belt in the surface, e2 = e3 x e1 along it (both normalised). The friction function's
// D2 limits the part across the belt and its D4 the part along it:
//     |f . e1| <= D2 |f . e3|,   |f . e2| <= D4 |f . e3|.
// Where a part exceeds its limit the belt slides: along it, material moves between the spans;
// across it, the point itself moves over the ellipsoid (both solved together for the whole belt,
// env/harness_slip_solve.h). The force the body feels is f with both parts clipped to their
// limits (calcLimitedBeltPointForce), as HBELT applies it.

#include <optional>

#include "simbody_headers.h"

namespace atb::env {

struct BeltPointFrame {
    SimTK::Vec3 e1_G;  // across the belt, in the surface
    SimTK::Vec3 e2_G;  // along the belt, in the surface
    SimTK::Vec3 e3_G;  // outward surface normal
};

// The frame above from the unit vectors to the two neighbours and the outward unit normal;
// nothing where the belt runs along the normal (e1 undefined).
std::optional<BeltPointFrame> calcBeltPointFrame(const SimTK::Vec3& u_prev_G,
                                                 const SimTK::Vec3& u_next_G,
                                                 const SimTK::Vec3& n_G);

// f with |f . e1| clipped to mu_across |f . e3| and |f . e2| to mu_along |f . e3|.
SimTK::Vec3 calcLimitedBeltPointForce(const SimTK::Vec3& f_G, const BeltPointFrame& frame,
                                      double mu_across, double mu_along);

// The point where the ray from the ellipsoid's centre c through p meets the surface
// (semi-axes a, all in one frame): where ATB puts a belt point back after it moved.
SimTK::Vec3 calcProjectionOnEllipsoid(const SimTK::Vec3& a, const SimTK::Vec3& c,
                                      const SimTK::Vec3& p);

// The outward unit normal of the ellipsoid (semi-axes a, centre c) at its surface point p.
SimTK::Vec3 calcEllipsoidNormal(const SimTK::Vec3& a, const SimTK::Vec3& c, const SimTK::Vec3& p);

}  // namespace atb::env
