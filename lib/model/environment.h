#pragma once
// The surroundings of the body as plain data, in SI: ATB-style functions, planes with their
// contacts, belts, a vehicle acceleration pulse and segments held fixed in the vehicle.
// The vehicle frame is Ground (the pulse acts as an inertial load, docs/simbody-notes.md section
// 2), so its segment name is "vehicle" (an alias of "ground").

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/musculature.h"
#include "model/vector3.h"

namespace atb {

// An ATB E-card function of one variable, in SI: a constant, a table interpolated linearly, a
// polynomial F = c0 + c1 x + ... valid on [x_min, x_max], ATB's analytic half-sine pulse
// F = constant sin(pi x / x_max) on [0, x_max] (C.2 option 1; 0 outside), or a quadratic table:
// an odd number of points interpolated by the quadratic (Lagrange) through each triple
// (0, 1, 2), (2, 3, 4), ..., as ATB interpolates its C.3 vehicle acceleration table. Outside its
// range a table or polynomial keeps its value at the nearest end (ATB: "held").
struct Function1D {
    enum class Kind { Constant, Table, Polynomial, HalfSine, QuadraticTable };
    Kind kind = Kind::Constant;
    double constant = 0;                            // also the half-sine's peak
    std::vector<std::pair<double, double>> points;  // (x, F), x strictly increasing
    std::vector<double> coefficients;               // c0, c1, ...
    double x_min = 0;
    double x_max = std::numeric_limits<double>::infinity();  // also the half-sine's duration
};

// A function with the name the input gave it, kept for outputs and the resolved file.
struct NamedFunction {
    std::string name;
    Function1D function;
};

// When a contact with a bounded plane counts (ATB F.1.b NX, env/plane_contact_law.h):
// ContactPoint (NX = 0) when the contact point projects inside the parallelogram, CutArea
// (NX > 0) when the ellipse the plane cuts from the contact ellipsoid overlaps it with positive
// area.
enum class PlaneEdgeRule { ContactPoint, CutArea };

// The parallelogram with corner p1 and edges p1->p2, p1->p3, fixed in `segment` (its frame), or
// the unbounded plane through them. Outward normal n = unit((p2 - p1) x (p3 - p1)): the side
// where the body belongs.
struct Plane {
    std::string name;
    std::string segment = "vehicle";
    Vector3 p1_m{}, p2_m{}, p3_m{};
    bool bounded = true;
    PlaneEdgeRule edge_rule = PlaneEdgeRule::ContactPoint;  // bounded planes only
};

// ATB's F.9 unloading of a contact or a belt (F.1 and F.8.c NF2/NF3/NF4 > 0), each a function of
// the force function's argument x (deflection in m, or strain). On unloading from the largest x so
// far, D_ref, a quadratic from the permanent set D_g = D0 + G(D_ref) (D_ref - D0) returns the share
// R(D_ref) of the loading work; reloading is a cubic back to (D_ref, F(D_ref)). No R, or R = 1:
// elastic, unloading follows the loading curve (env/unloading_law.h).
struct Unloading {
    std::optional<NamedFunction> r_factor;       // R in [0, 1]
    std::optional<NamedFunction> permanent_set;  // G in [0, 1]; absent: 0
    std::optional<NamedFunction> spike;  // N, added while loading above D_ref, to its extent
};

// The force laws of an ATB contact (F.1 plane-segment, F.3 segment-segment): normal force
// F_n = F(d) + C(d) h(ddot) + k(ddot) along the contact normal for a deflection d > 0 (each rate
// term only when given), friction mu(d) F_n
// against the sliding velocity, reaching full strength at friction_velocity. F(d) unloads by
// the F.9 rule of `unloading`.
struct ContactLaw {
    NamedFunction force;                        // F(d): N against deflection in m
    Unloading unloading;                        // of F(d), against deflection in m
    std::optional<NamedFunction> damping;       // C(d): N against deflection in m
    std::optional<NamedFunction> rate_factor;   // h(ddot): factor against deflection rate in m/s
    std::optional<NamedFunction> rate_force;    // k(ddot): N against deflection rate in m/s
    NamedFunction friction;                     // mu(d), against deflection in m
    double friction_velocity_m_per_s = 0.0508;  // ATB: 2 in/s
    // Where the force acts on the line of penetration (ATB's D4 = rho of the force function):
    // 0 at the ellipsoid's deepest point, 1 on the plane's surface; for two segments, 0 at
    // `segment`'s deepest point into the other, 1 at `other_segment`'s deepest point into it.
    double contact_point_fraction = 1;
};

// A segment's contact ellipsoid against a plane (ATB F.1).
struct PlaneContact : ContactLaw {
    std::string plane;
    std::string segment;
};

// Two segments' contact ellipsoids against each other (ATB F.3). The normal runs from
// `segment`'s ellipsoid towards `other_segment`'s; F_n pushes them apart, friction opposes their
// relative sliding. Body ellipsoids collide only when listed.
struct SegmentContact : ContactLaw {
    std::string segment;
    std::string other_segment;
};

// A belt point: fixed on `segment` at p_S_m in its axes or, with on_ellipsoid (ATB F.8.d.1
// KE != 0, the "adjusted reference"), at the point where the ray from the segment's contact
// ellipsoid centre along p_S_m meets the ellipsoid's surface.
//
// With `friction` (ATB F.8.d.1 NF5 > 0) the point is a slip ring: belt material slides through it
// while the belt's net pull there along the belt exceeds mu times its part normal to the surface
// (the point's normal, else the belt's own bisector there), mu the function at 0; all points of
// a belt are solved at once (env/harness_slip_solve.h).
// Without it the belt is fixed to the point. The belt's end points never slip.
// With `lateral_friction` as well (ATB: D2 of the NF5 function, `friction` being its D4) a point
// on_ellipsoid slides over the ellipsoid across the belt while the belt's pull across it exceeds
// that mu times the pull's normal part (env/harness_slip_solve.h).
// A point on_ellipsoid may leave the path (leaves_path) when the belt stops wrapping on it and
// come back when it wraps again (env/belt_path.h); other points always hold the belt.
struct BeltPoint : PathPoint {
    bool on_ellipsoid = false;
    bool leaves_path = false;
    std::optional<NamedFunction> friction;          // mu along the belt, dimensionless, taken at 0
    std::optional<NamedFunction> lateral_friction;  // mu across the belt, taken at 0
};

// A belt (ATB F.8 harness belt): straight spans from an anchor over points on segments to an
// anchor. The span lengths at the start, with the slack shared out in proportion to their
// length, are the reference; a span's strain is length/reference - 1 and it carries F(strain)
// only when stretched, unloading by the F.9 rule of `unloading`. Negative slack is pre-stretch.
// Material slides through the slip-ring points once per step, in passes over them until the
// largest transfer is below `tolerance_m` or after `max_iterations` passes (F.8.a MAXITR, EPSDEL).
struct Belt {
    std::string name;
    std::vector<BeltPoint> points;  // first and last usually on "vehicle"
    NamedFunction force;            // N against strain
    Unloading unloading;            // against strain
    double slack_m = 0;
    int max_iterations = 10;    // ATB F.8.a MAXITR (0 there means 10)
    double tolerance_m = 1e-6;  // ATB F.8.a EPSDEL
};

// The vehicle's acceleration a(t) along `direction_G`; the body feels -m a(t) at every centre of
// mass and all kinematics are relative to the vehicle.
struct VehiclePulse {
    Vector3 direction_G{1, 0, 0};  // unit vector in the vehicle (Ground) frame
    NamedFunction acceleration;    // m/s^2 against time in s
};

struct Environment {
    std::vector<Plane> planes;
    std::vector<PlaneContact> contacts;
    std::vector<SegmentContact> segment_contacts;  // none unless listed
    std::vector<Belt> belts;
    std::optional<VehiclePulse> pulse;
    std::vector<std::string> fixed_segments;  // welded to the vehicle in their posture pose
};

}  // namespace atb
