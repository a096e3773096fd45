#pragma once
// The sliding of every point of one belt solved at once, as pure functions (ATB V.3 HPTURB with
// HSETC and FSMSOL; the project's reading of them, below).
//
// At a belt point with friction the belt's two spans pull with the net force
//     f = T_next u_next + T_prev u_prev,   u = unit vector from the point to a neighbour,
// split in the point's frame (env/belt_sliding.h: e1 across the belt, e2 along it, e3 the outward
// normal). Friction holds the point while
//     |f . e1| <= mu_across |f . e3|   (across: the point stays where it is on its body),
//     |f . e2| <= mu_along  |f . e3|   (along: no belt material passes through the point).
// Where a part exceeds its limit the belt slides until it is at the limit: across, the point moves
// over its surface along e1 by a_j; along, reference length t_j passes from the span before the
// point into the span after it (BB_j += t_j, BB_{j-1} -= t_j). Every point's two constraints
// depend on its neighbours' moves and transfers through the spans' tensions, so ATB solves them
// together. Per iteration, with the frames and the stick/slide decision taken at the iterate
// (no memory between iterations, as in HSETC):
//     sliding part:  -EV (d r_{j,m}/dz) dz + dz_{j,m} = EV r_{j,m},
//                    r_{j,m} = s_m (f_j . e_m) - mu_m |f_j . e3|  (the excess, s_m its sign),
//                    EV = sign(-d r_{j,m}/dz_{j,m}) / |V|,  V = d r_{j,m}/d(own point's across,
//                    along and normal coordinates),
//     sticking part: dz_{j,m} = 0.
// The added identity is ATB's: it damps each step to between a half and the whole Newton step,
// so that a slide approaches its limit from the sliding side. ATB's HSETC sets up the gradient
// analytically for frames held fixed, from each span's stiffness (for span k with T_k, L_k, BB_k
// and slope F'_k = dT/de: d(T_k u_k)/dp_{k+1} = (T_k/L_k)(1 - u_k u_k^T) + (F'_k/BB_k) u_k u_k^T,
// d(T_k u_k)/dBB_k = -F'_k L_k/BB_k^2 u_k); here it is the difference quotient of the excesses,
// which also holds the turn of the frame as a point moves over its curved surface (with frames
// held fixed, a point on a sphere overshoots its limit by the surface's curvature).
// The step is scaled so that no move exceeds a tenth of the shorter span at its point and no
// transfer a tenth of the shorter of its two spans (ATB's EPS(1) step limit; ATB measures a move
// against the point's coordinate in its segment, the spans here, so that the limit does not depend
// on where the segment's origin is); moved points are put back on their ellipsoid along the ray
// from its centre. Iterations stop when the largest move or transfer is below the tolerance
// (EPSDEL, here a length) or after max_iterations (MAXITR): like ATB's, a solve may end before its
// limits are met; the force the body feels is clipped to them (env/belt_sliding.h).
//
// Not taken from ATB: its third constraint (the point's own force-deflection into the surface,
// F.8.d.1 NF1) moves the point along the normal; without that function ATB holds it there, as
// here, where belt points have none. A point with friction along the belt but no normal takes
// the bisector -(u_prev + u_next) as e3, so that its limit is the belt's own pressure on it
// (ATB would use the reference point's direction from the segment's origin, [U] for the
// project).

#include <functional>
#include <optional>
#include <vector>

#include "simbody_headers.h"

namespace atb::env {

// The ellipsoid a point moves over, in Ground at the instant of the solve: its body's rotation,
// its centre and semi-axes (in the body's axes).
struct SlipSurface {
    SimTK::Rotation R_GB;
    SimTK::Vec3 p_G_center{0};
    SimTK::Vec3 semi_axes_m{1};
};

// One point on the belt's path, in path order (the two ends are anchors: nothing set).
struct HarnessSlipPoint {
    SimTK::Vec3 p_G{0};
    std::optional<double> mu_along;   // material may slide through the point (ATB: D4)
    std::optional<double> mu_across;  // the point may move across the belt (ATB: D2), needs surface
    std::optional<SlipSurface> surface;  // where it moves; its normal is the point's e3
    std::optional<SimTK::Vec3> n_G;      // the outward normal of a point off a surface
};

// The tension in N of span `span` at strain e; 0 for e <= 0, non-decreasing in e.
using SpanStrainTension = std::function<double(std::size_t span, double strain)>;

struct HarnessSlipParams {
    int max_iterations = 10;    // MAXITR
    double tolerance_m = 1e-6;  // EPSDEL, as a length
};

struct HarnessSlip {
    std::vector<SimTK::Vec3> p_G;     // the points after their moves across the belt
    std::vector<double> reference_m;  // the spans' BB after the transfers (sum conserved)
    int iterations = 0;               // linearised solves taken (0: every point held)
};

// The solution above for the points on a path and their spans' reference lengths. Throws
// std::invalid_argument if the counts do not match, there are fewer than two points, an end has
// friction, or a point slides across without a surface.
HarnessSlip calcHarnessSlip(const HarnessSlipParams& params,
                            const std::vector<HarnessSlipPoint>& points,
                            const SpanStrainTension& tension, std::vector<double> reference_m);

}  // namespace atb::env
