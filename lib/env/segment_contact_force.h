#pragma once
// ATB segment-segment contacts (F.3) as one Simbody force element: for every listed pair whose
// contact ellipsoids overlap (ellipsoid_contact_geometry.h), -F_n n plus friction acts on
// `segment`'s body at the contact point and the opposite on `other_segment`'s body at the same
// point, so force and moment balance. n runs from segment (A) to other_segment (B). The laws
// are those of the plane contacts (plane_contact_law.h).
//
// Deflection rate, exact by the envelope (Danskin) theorem: d(t) = min over unit n of
// o(n, t) = max_{x in A} n . x - min_{y in B} n . y, so ddot = the partial time derivative of o at
// the minimising n with the maximising material points held: ddot = n . v_A(P_A) - n . v_B(P_B).
// A rigid body's velocity changes along n only by w x (lambda n), normal to n, so every point P
// of the penetration line gives the same: ddot = -n . (v_B(P) - v_A(P)), > 0 while A and B close.
// The friction uses the relative velocity at that same P.

#include <optional>
#include <vector>

#include "simbody_headers.h"

#include "env/ellipsoid_contact_geometry.h"
#include "env/ellipsoid_contact_geometry.h"
#include "env/plane_contact_force.h"
#include "env/unloading_memory.h"
#include "model/environment.h"

namespace atb::env {

// A segment's contact ellipsoid on the mobilized body that carries it.
struct ContactEllipsoid {
    SimTK::MobilizedBody body;  // the segment's body, or Ground for a segment not simulated
    SimTK::Transform X_BS;      // the segment frame S in the body's (identity when simulated)
    SimTK::Vec3 semi_axes;      // along S's axes [m]
    SimTK::Vec3 p_S_center;     // [m]
};

struct SegmentContactPair {
    const SegmentContact* spec = nullptr;  // the laws; must outlive the force
    ContactEllipsoid a;                    // spec->segment
    ContactEllipsoid b;                    // spec->other_segment
};

class SegmentContactForce : public SimTK::Force::Custom::Implementation {
public:
    // The bodies' kinematics are read from `kinematics` (it must outlive the force).
    // @throws std::invalid_argument for a pair without a spec, with a semi-axis <= 0, a friction
    // velocity <= 0 or a contact-point fraction outside [0, 1].
    SegmentContactForce(const SimTK::GeneralForceSubsystem& forces,
                        const body::BodyKinematicsCache& kinematics,
                        std::vector<SegmentContactPair> pairs);

    const std::vector<SegmentContactPair>& getPairs() const { return m_pairs; }

    // Per pair its penetration, nothing while the bounding spheres are apart, solved anew (the
    // forces use the copy realizePosition keeps in a Stage::Position cache entry, shared by the
    // memory update, the forces, the energy and the outputs).
    // @throws std::runtime_error naming the pair if the penetration solver does not converge.
    using Penetrations = std::vector<std::optional<EllipsoidPenetration>>;
    Penetrations calcPenetrations(const SimTK::State& s) const;

    // Pair i at the State (realized to Stage::Velocity at least): d (minus the distance when
    // apart), ddot, F_n, and force_G, the total force on `segment`, at point_G = P_A - f d n
    // (fraction f: 0 at A's deepest point, 1 at B's).
    // @throws std::runtime_error naming the pair if the penetration solver does not converge.
    ContactState calcContactState(const SimTK::State& s, std::size_t i) const;

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // The sum of the elastic energies of F(d) (exact when there is no damping or friction).
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
    bool dependsOnlyOnPositions() const override { return false; }
    // The F.9 memories and the penetration cache: allocated here; realizePosition solves the
    // penetrations and updates the memories from each pair's deflection.
    void realizeTopology(SimTK::State& s) const override;
    void realizePosition(const SimTK::State& s) const override;

private:
    // The cached calcPenetrations; the State realized to Stage::Position.
    const Penetrations& getPenetrations(const SimTK::State& s) const;

    std::vector<SegmentContactPair> m_pairs;
    const SimTK::GeneralForceSubsystem& m_forces;
    const body::BodyKinematicsCache& m_kinematics;
    UnloadingMemoryVariable m_memory;
    mutable SimTK::CacheEntryIndex m_penetrations;  // allocated in realizeTopology()
};

}  // namespace atb::env
