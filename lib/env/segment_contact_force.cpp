#include "env/segment_contact_force.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "env/ellipsoid_contact_geometry.h"
#include "env/function1d.h"
#include "env/plane_contact_law.h"

namespace atb::env {

using SimTK::State;
using SimTK::Vec3;

namespace {

std::string describe(const SegmentContact& c) {
    return "segment contact '" + c.segment + "'/'" + c.other_segment + "'";
}

void validatePair(const SegmentContactPair& pair) {
    if (pair.spec == nullptr) throw std::invalid_argument("segment contact pair without a spec");
    const std::string name = describe(*pair.spec);
    for (const ContactEllipsoid* e : {&pair.a, &pair.b})
        if (!(e->semi_axes[0] > 0 && e->semi_axes[1] > 0 && e->semi_axes[2] > 0))
            throw std::invalid_argument(name + ": ellipsoid semi-axes must be > 0");
    validateContactLaw(*pair.spec, name);
}

EllipsoidPlacement placeEllipsoid(const State& s, const ContactEllipsoid& e) {
    const SimTK::Transform X_GS = e.body.getBodyTransform(s) * e.X_BS;
    return {e.semi_axes, X_GS.R(), X_GS * e.p_S_center};
}

// Each ellipsoid lies within the sphere of its largest semi-axis about its centre, so spheres
// that do not overlap leave no contact: the forces skip the solver then.
bool areBoundingSpheresApart(const EllipsoidPlacement& a, const EllipsoidPlacement& b) {
    const double reach = SimTK::max(a.semi_axes_m) + SimTK::max(b.semi_axes_m);
    return (b.p_G_center - a.p_G_center).normSqr() >= reach * reach;
}

EllipsoidPenetration calcPairPenetration(const SegmentContactPair& pair,
                                         const EllipsoidPlacement& a, const EllipsoidPlacement& b) {
    const EllipsoidPenetration p = calcEllipsoidPenetration(a, b);
    if (!p.converged)
        throw std::runtime_error(describe(*pair.spec) +
                                 ": the ellipsoid penetration did not converge in " +
                                 std::to_string(p.iterations) + " Newton iterations");
    return p;
}

ContactState calcPairState(const body::BodyKinematics& kinematics, const SegmentContactPair& pair,
                           const EllipsoidPenetration& p, const UnloadingMemory& memory) {
    const SegmentContact& spec = *pair.spec;
    const Vec3& n = p.normal_G;
    ContactState c;
    c.deflection_m = p.deflection_m;
    // F.3 with F.1's rho: from A's deepest point (0) back along n to B's (1), d away.
    c.point_G = p.p_G_deepest_a - spec.contact_point_fraction * p.deflection_m * n;
    const Vec3 v_G =
        calcRelativeVelocity(kinematics, pair.a.body, pair.b.body, c.point_G);  // A from B
    c.deflection_rate_m_per_s = ~n * v_G;  // envelope theorem (header)
    if (c.deflection_m <= 0) return c;
    c.normal_force_N = calcNormalForce(spec, memory, c.deflection_m, c.deflection_rate_m_per_s);
    const Vec3 v_slip_G = v_G - (~n * v_G) * n;  // tangential part
    const double mu = evaluateFunction(spec.friction.function, c.deflection_m);
    c.force_G = -c.normal_force_N * n +
                calcFrictionForce(mu, c.normal_force_N, v_slip_G, spec.friction_velocity_m_per_s);
    return c;
}

}  // namespace

SegmentContactForce::SegmentContactForce(const SimTK::GeneralForceSubsystem& forces,
                                         const body::BodyKinematicsCache& kinematics,
                                         std::vector<SegmentContactPair> pairs)
    : m_pairs(std::move(pairs)), m_forces(forces), m_kinematics(kinematics), m_memory(forces) {
    for (const SegmentContactPair& pair : m_pairs) validatePair(pair);
}

void SegmentContactForce::realizeTopology(State& s) const {
    std::vector<UnloadingMemory> initial;
    for (const SegmentContactPair& pair : m_pairs)
        initial.push_back(makeUnloadingMemory(pair.spec->force.function, pair.spec->unloading));
    m_memory.allocate(s, std::move(initial));
    m_penetrations = s.allocateCacheEntry(m_forces.getMySubsystemIndex(), SimTK::Stage::Position,
                                          new SimTK::Value<Penetrations>());
}

SegmentContactForce::Penetrations SegmentContactForce::calcPenetrations(const State& s) const {
    Penetrations penetrations(m_pairs.size());
    for (std::size_t i = 0; i < m_pairs.size(); ++i) {
        const EllipsoidPlacement a = placeEllipsoid(s, m_pairs[i].a),
                                 b = placeEllipsoid(s, m_pairs[i].b);
        if (!areBoundingSpheresApart(a, b)) penetrations[i] = calcPairPenetration(m_pairs[i], a, b);
    }
    return penetrations;
}

const SegmentContactForce::Penetrations& SegmentContactForce::getPenetrations(
    const State& s) const {
    return SimTK::Value<Penetrations>::downcast(
        s.getCacheEntry(m_forces.getMySubsystemIndex(), m_penetrations));
}

// Solves the penetrations of the configuration once, and the memory sees the deflection d (<= 0
// apart; bounding spheres apart count as 0 unsolved).
void SegmentContactForce::realizePosition(const State& s) const {
    Penetrations& cache = SimTK::Value<Penetrations>::updDowncast(
        s.updCacheEntry(m_forces.getMySubsystemIndex(), m_penetrations));
    cache = calcPenetrations(s);
    std::vector<UnloadingMemory> next = m_memory.get(s);
    for (std::size_t i = 0; i < m_pairs.size(); ++i) {
        const SegmentContactPair& pair = m_pairs[i];
        if (!needsUnloadingMemory(pair.spec->unloading)) continue;
        const double d = cache[i] ? cache[i]->deflection_m : 0.0;
        next[i] =
            updateUnloadingMemory(pair.spec->force.function, pair.spec->unloading, next[i], d);
    }
    m_memory.setUpdate(s, std::move(next));
}

ContactState SegmentContactForce::calcContactState(const State& s, std::size_t i) const {
    const SegmentContactPair& pair = m_pairs.at(i);
    const EllipsoidPlacement a = placeEllipsoid(s, pair.a), b = placeEllipsoid(s, pair.b);
    const std::optional<EllipsoidPenetration>& cached = getPenetrations(s).at(i);
    return calcPairState(m_kinematics.getKinematics(s), pair,
                         cached ? *cached : calcPairPenetration(pair, a, b), m_memory.get(s).at(i));
}

void SegmentContactForce::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                    SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    const std::vector<UnloadingMemory>& memory = m_memory.get(s);
    const Penetrations& penetrations = getPenetrations(s);
    const body::BodyKinematics kinematics = m_kinematics.getKinematics(s);
    for (std::size_t i = 0; i < m_pairs.size(); ++i) {
        const SegmentContactPair& pair = m_pairs[i];
        if (!penetrations[i] || penetrations[i]->deflection_m <= 0) continue;
        const ContactState c = calcPairState(kinematics, pair, *penetrations[i], memory[i]);
        if (c.normal_force_N == 0) continue;  // no normal force means no friction either
        applyForceAtGroundPoint(kinematics, pair.a.body, c.point_G, c.force_G, bodyForces);
        applyForceAtGroundPoint(kinematics, pair.b.body, c.point_G, -c.force_G, bodyForces);
    }
}

SimTK::Real SegmentContactForce::calcPotentialEnergy(const State& s) const {
    double energy = 0;
    const Penetrations& penetrations = getPenetrations(s);
    for (std::size_t i = 0; i < m_pairs.size(); ++i)
        if (penetrations[i])
            energy += calcElasticEnergy(*m_pairs[i].spec, penetrations[i]->deflection_m);
    return energy;
}

}  // namespace atb::env
