#pragma once
// ATB plane-segment contacts (F.1) as one Simbody force element: for every pair in contact, the
// normal force F_n n and the friction F_t act on the segment at the contact point, and their
// opposite on the plane's body at the same point (Ground is fine). The laws are the pure
// functions of plane_contact_law.h.
//
// The deflection rate is exact, not ATB's backward difference: d = max over the ellipsoid's
// points x of n . (p1 - x), attained at the deepest point x*. By the envelope (Danskin) theorem
// its rate is that of n . (p1 - x) with x held at the body-fixed station at x*, which is
// ddot = -n . (v_S(x*) - v_B(x*)), the velocity of that station on the segment minus that of the
// plane body's point at the same place.
//
// Each pair's F.9 unloading memory (R, G, spike) is an auto-update discrete variable
// (env/unloading_memory.h), updated once per step from the deflection while in contact (0 when
// out of contact or outside a bounded plane).

#include <vector>

#include "simbody_headers.h"

#include "body/body_kinematics.h"
#include "env/plane_contact_law.h"
#include "env/unloading_memory.h"
#include "model/environment.h"
#include "sim/force_jacobian.h"
#include "sim/law_corners.h"

namespace atb::env {

// A segment's contact ellipsoid against a plane fixed in a mobilized body.
struct ContactPair {
    const PlaneContact* spec = nullptr;  // laws and contact-point fraction; must outlive the force
    PlaneGeometry plane;                 // in the plane frame P
    SimTK::MobilizedBody plane_body;     // B, the body the plane is fixed in
    SimTK::Transform X_B_P;              // identity if the plane's points are given in B's frame
    SimTK::MobilizedBody segment_body;   // S, with the ellipsoid's axes parallel to S's
    SimTK::Vec3 semi_axes;               // [m]
    SimTK::Vec3 p_S_center;              // the ellipsoid's centre in S [m]
};

// One pair at one instant, in Ground. Out of contact (d <= 0 or, on a bounded plane, outside the
// parallelogram) the forces are 0; the deflection and its rate are reported either way.
struct ContactState {
    double deflection_m = 0;
    double deflection_rate_m_per_s = 0;
    double normal_force_N = 0;
    SimTK::Vec3 force_G{0};     // the total force on the segment (normal plus friction) [N]
    SimTK::Vec3 friction_G{0};  // its friction part, in the plane [N]
    SimTK::Vec3 point_G{0};     // where it acts: the deepest point + fraction d n [m]
};

// Shared by the contact force elements: the velocity of a's material point at the Ground
// point p_G minus that of b's [m/s], and a force applied to the body's material point at p_G.
SimTK::Vec3 calcRelativeVelocity(const body::BodyKinematics& kinematics,
                                 const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b,
                                 const SimTK::Vec3& p_G);
void applyForceAtGroundPoint(const body::BodyKinematics& kinematics,
                             const SimTK::MobilizedBody& body, const SimTK::Vec3& p_G,
                             const SimTK::Vec3& force_G,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces);

class PlaneContactForce : public SimTK::Force::Custom::Implementation,
                          public sim::ForceJacobianSource,
                          public sim::LawCornerSource {
public:
    // `forces` is the subsystem the element is added to (for its State variables); the bodies'
    // kinematics are read from `kinematics` (it must outlive the force).
    // @throws std::invalid_argument for a pair without a spec, with a semi-axis <= 0, a friction
    // velocity <= 0 or a contact-point fraction outside [0, 1].
    PlaneContactForce(const SimTK::GeneralForceSubsystem& forces,
                      const body::BodyKinematicsCache& kinematics, std::vector<ContactPair> pairs);

    const std::vector<ContactPair>& getPairs() const { return m_pairs; }

    // One entry per pair, in order; the State must be realized to Stage::Velocity at least.
    std::vector<ContactState> calcContactStates(const SimTK::State& s) const;
    // The same for pair i alone (an output column needs one pair, not all).
    ContactState calcContactState(const SimTK::State& s, std::size_t i) const;

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // The sum of the elastic energies of F(d) (exact when there is no damping, friction or
    // F.9 unloading).
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& s) const override;
    // Computes the next step's F.9 memories from the current deflections.
    void realizePosition(const SimTK::State& s) const override;
    // Per pair in contact a point block: -dF/dv of the normal force's rate terms and the
    // friction at the contact point, and -dF/dx of F(d) and the friction, by central differences.
    void addForceJacobian(const SimTK::State& s, sim::ForceJacobian& jacobian) const override;
    // Per pair (sim/law_corners.h): the onset (deflection 0), the nodes of F(d) and C(d) in the
    // deflection, the rate factor's nodes in the deflection rate and the friction's full
    // strength in the sliding speed; all but the onset act only in contact.
    void appendLawArguments(const SimTK::State& s,
                            std::vector<sim::LawArgument>& out) const override;

private:
    // A pair's law corners: in the deflection (F(d), C(d)), in its rate (h, k) and in the
    // sliding speed (v_full).
    struct PairCorners {
        std::vector<double> deflection, rate, sliding;
    };
    static PairCorners makePairCorners(const ContactLaw& law);

    const body::BodyKinematicsCache& m_kinematics;
    std::vector<ContactPair> m_pairs;
    std::vector<PairCorners> m_corners;
    UnloadingMemoryVariable m_memory;
};

}  // namespace atb::env
