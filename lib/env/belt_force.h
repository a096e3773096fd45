#pragma once
// An ATB harness belt (F.8 cards) as a Simbody force element: straight spans through points fixed
// on segments or on the vehicle (Ground), each span pulling its two end points together with the
// belt force F of its own strain. The reference (unstretched) span lengths start from the initial
// span lengths and the belt's SLACK. Each span unloads by the F.9 rule of belt.unloading (R, G,
// spike) against its strain, its memory an auto-update discrete variable
// (env/unloading_memory.h) updated once per step; without an R factor it is elastic.
//
// Belt sliding (ATB F.8 "points with friction slide", HPTURB with HSETC and FSMSOL): once per
// step the sliding of every point of the belt is solved at once (env/harness_slip_solve.h):
// belt material slides through a point with friction (BeltPoint::friction, mu along the belt)
// while the belt's pull along the belt there exceeds mu times its normal part, and a point given
// a BeltSurface moves over its ellipsoid while the pull across the belt exceeds mu_across times
// the normal part, until each is at its limit. The reference lengths and the points' positions
// are step variables (env/step_variable.h); the reference lengths' sum is conserved. At every
// slip ring with a normal the force the body feels is the belt's net pull with its parts across
// and along the belt clipped to their friction limits, as ATB's HBELT applies it.
//
// Points leaving the path (ATB F.8, [U], the project's rule, env/belt_path.h): a point given an
// outward surface normal leaves the path when the belt stops wrapping on it and comes back when
// it wraps again, decided once per step with the material conserved; the new span takes the F.9
// memory of the most loaded span it takes material from (largest D_ref, [U]).

#include <functional>
#include <optional>
#include <vector>

#include "simbody_headers.h"

#include "body/path_station.h"
#include "env/belt_path.h"
#include "env/harness_slip_solve.h"
#include "env/step_variable.h"
#include "env/unloading_memory.h"
#include "model/environment.h"

namespace atb::env {

// The reference span lengths of ATB F.8 (SLACK card F.8.c), in m:
//     BB_k = (1 + SLACK/L) l_k,   L = sum_k l_k,
// where l_k are the initial span lengths. The slack is shared out in proportion to span length
// (sum BB_k = L + SLACK); a negative slack is a pre-stretch, giving every span the same initial
// strain l_k/BB_k - 1 = -SLACK/(L + SLACK). ATB replaces SLACK = 0 by a tiny epsilon to keep its
// own bookkeeping apart; here 0 simply makes BB_k = l_k.
// Throws InputError if there is no span, a span length is negative or not finite, L = 0, or
// SLACK <= -L (a reference length would not be positive).
std::vector<double> calcBeltReferenceLengths(const std::vector<double>& initial_span_lengths,
                                             double slack_m);

// The lengths |p_G(k+1) - p_G(k)| of the spans between successive path stations, in m.
// The State must be realized to Stage::Position.
std::vector<double> calcBeltSpanLengths(const SimTK::State& s,
                                        const std::vector<body::PathStation>& path);

// What the belt carries at one instant. span_strain is the signed geometric strain
// l_k/BB_k - 1 (negative while the span is slack); the tension is F(strain) by the F.9 rule for
// a positive strain and exactly 0 otherwise.
// The ellipsoid a sliding belt point moves over, in the axes of the point's body, and the
// friction across the belt that holds it (ATB: D2 of the point's friction function).
struct BeltSurface {
    SimTK::Vec3 semi_axes_m{0};
    SimTK::Vec3 p_B_center_m{0};
    double mu_across = 0;
};

struct BeltState {
    std::vector<double> span_strain;
    std::vector<double> span_tension_N;
    double max_tension_N = 0;
};

class BeltForce : public SimTK::Force::Custom::Implementation {
public:
    // `forces` is the subsystem the element is added to (for its State variables); `path`
    // holds the belt's points as stations (Ground for vehicle anchors), in belt order, one per
    // belt.points entry; `initial` the points on the path at the start (ends included, in order)
    // and their spans' BB_k (calcBeltReferenceLengths); `n_B` the outward unit normal, in the
    // station's body, of each point the belt may leave (nothing for a kept point; an empty vector:
    // every point kept). belt.force is F(e) in N against strain, expected >= 0 for e > 0 (a
    // polynomial is not checked). Throws InputError if the path has fewer than two points, the
    // counts do not match, the initial stations are not increasing from the first point to the
    // last, a reference length is not positive, F is a constant or table with a negative value,
    // an end point has friction or a normal, mu(0) is negative, max_iterations < 1 or
    // tolerance_m <= 0. `surfaces` (empty: none) gives, per point, the ellipsoid a point with
    // lateral friction slides over (nothing for a point that stays where it is on its body);
    // only a point with friction and a normal may have one.
    BeltForce(const SimTK::GeneralForceSubsystem& forces, const Belt& belt,
              std::vector<body::PathStation> path, BeltPath initial,
              std::vector<std::optional<SimTK::Vec3>> n_B,
              std::vector<std::optional<BeltSurface>> surfaces = {});
    // Every point kept and on the path, one reference length per span.
    BeltForce(const SimTK::GeneralForceSubsystem& forces, const Belt& belt,
              std::vector<body::PathStation> path, std::vector<double> reference_lengths_m);

    const std::vector<double>& getInitialReferenceLengths() const { return m_initial.reference_m; }
    // The points on the path and the reference lengths BB_k of the current step, in m.
    const BeltPath& getPath(const SimTK::State& s) const;
    const std::vector<double>& getReferenceLengths(const SimTK::State& s) const;
    // Every belt point's position on its body (B axes) in the current step, in m: where the
    // path put it, moved by sliding across the belt.
    const std::vector<SimTK::Vec3>& getPoints_B(const SimTK::State& s) const;

    // Needs the State realized to Stage::Position.
    BeltState calcBeltState(const SimTK::State& s) const;

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // The elastic energy sum_k BB_k * integral of F(e) de from 0 to e_k over the stretched spans
    // (dl_k = BB_k de_k), the exact potential of the applied tensions while they follow the
    // loading curve (the F.9 unloading is not counted).
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
    // The tensions depend on the F.9 memory as well.
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& s) const override;
    // Computes the next step's reference lengths and the points' slides across the belt
    // (calcHarnessSlip), from the span strains the next step's F.9 memories, and then the next
    // step's path (env/belt_path.h).
    void realizePosition(const SimTK::State& s) const override;

private:
    // One span at one instant: its unit vector from its first to its second station, in Ground
    // (zero for a span of zero length).
    struct Span {
        SimTK::Vec3 u_G{0};
        double length_m = 0;
        double strain = 0;
        double tension_N = 0;
    };

    std::vector<Span> calcSpans(const SimTK::State& s) const;
    std::vector<SimTK::Vec3> calcPoints_G(const SimTK::State& s) const;
    HarnessSlip calcSlipUpdate(const SimTK::State& s) const;
    SimTK::Vec3 calcNormal_G(const SimTK::State& s, std::size_t point) const;
    std::vector<SimTK::Vec3> calcForces_G(const SimTK::State& s,
                                          const std::vector<Span>& spans) const;
    void updatePath(const SimTK::State& s, BeltPath& path,
                    std::vector<UnloadingMemory>& memory) const;

    struct Ring {
        std::size_t point;
        double friction;  // mu along the belt
    };

    Function1D m_force;  // N against strain
    Unloading m_unloading;
    UnloadingMemoryVariable m_memory;
    StepVariable<BeltPath> m_path;  // the points on the path and BB_k of the step, m
    HarnessSlipParams m_slip;
    std::vector<Ring> m_rings;                            // by belt point
    std::vector<body::PathStation> m_stations;            // every belt point
    std::vector<std::optional<SimTK::Vec3>> m_normals_B;  // of the points the belt may leave
    std::vector<std::optional<BeltSurface>> m_surfaces;   // of the points that slide across
    StepVariable<std::vector<SimTK::Vec3>> m_points_B;    // every point, on its body, m
    BeltPath m_initial;
};

}  // namespace atb::env
