#include "env/plane_contact_force.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "env/function1d.h"
#include "env/function_corners.h"

namespace atb::env {

using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;

namespace {

// Where a pair's ellipsoid stands against its plane: the position-level part of the evaluation.
struct PairGeometry {
    Penetration penetration;
    bool in_contact = false;  // d > 0 and, on a bounded plane, inside the parallelogram
    Vec3 normal_G;
    Vec3 p_G_deepest;
};

void validatePair(const ContactPair& pair) {
    if (pair.spec == nullptr) throw std::invalid_argument("plane contact pair without a spec");
    const std::string name =
        "plane contact '" + pair.spec->plane + "'/'" + pair.spec->segment + "'";
    if (!(pair.semi_axes[0] > 0 && pair.semi_axes[1] > 0 && pair.semi_axes[2] > 0))
        throw std::invalid_argument(name + ": ellipsoid semi-axes must be > 0");
    validateContactLaw(*pair.spec, name);
}

// From the poses of the plane's body B and of the segment S.
PairGeometry calcPairGeometry(const SimTK::Transform& X_GB, const SimTK::Transform& X_GS,
                              const ContactPair& pair) {
    const SimTK::Transform X_GP = X_GB * pair.X_B_P;
    const SimTK::Rotation& R_GS = X_GS.R();
    const Vec3 p_G_center = X_GS * pair.p_S_center;
    PairGeometry g;
    // The ellipsoid axes E are the segment axes S, so R_PE = R_PG R_GS.
    g.penetration =
        calcPenetration(pair.semi_axes, ~X_GP.R() * R_GS, ~X_GP * p_G_center, pair.plane);
    g.in_contact = g.penetration.deflection_m > 0 && g.penetration.inside;
    g.normal_G = X_GP.R() * pair.plane.normal_P;
    g.p_G_deepest = p_G_center + R_GS * g.penetration.deepest_point_E;
    return g;
}

// At Stage::Position, before the snapshot of Stage::Velocity exists.
PairGeometry calcPairGeometry(const State& s, const ContactPair& pair) {
    return calcPairGeometry(pair.plane_body.getBodyTransform(s),
                            pair.segment_body.getBodyTransform(s), pair);
}

PairGeometry calcPairGeometry(const body::BodyKinematics& kinematics, const ContactPair& pair) {
    return calcPairGeometry(kinematics.getBodyTransform(pair.plane_body),
                            kinematics.getBodyTransform(pair.segment_body), pair);
}

// The deflection the F.9 memory sees: d while in contact, otherwise at most 0.
double getMemoryDeflection(const PairGeometry& g) {
    return g.in_contact ? g.penetration.deflection_m : std::min(g.penetration.deflection_m, 0.0);
}

// The total force on the segment (normal plus friction) for the deflection d, its rate and the
// segment's velocity v_G relative to the plane's body at the contact point.
Vec3 calcPairForce(const PlaneContact& spec, const UnloadingMemory& memory, double d_m,
                   double ddot_m_per_s, const Vec3& normal_G, const Vec3& v_G) {
    const double normal = calcNormalForce(spec, memory, d_m, ddot_m_per_s);
    const Vec3 v_slip_G = v_G - (~normal_G * v_G) * normal_G;  // tangential part
    const double mu = evaluateFunction(spec.friction.function, d_m);
    return normal * normal_G +
           calcFrictionForce(mu, normal, v_slip_G, spec.friction_velocity_m_per_s);
}

// The one per-pair evaluation behind calcForce and calcContactStates.
ContactState calcPairState(const body::BodyKinematics& kinematics, const ContactPair& pair,
                           const UnloadingMemory& memory) {
    const PlaneContact& spec = *pair.spec;
    const PairGeometry g = calcPairGeometry(kinematics, pair);
    ContactState c;
    c.deflection_m = g.penetration.deflection_m;
    // Envelope theorem (header): ddot = -n . (v_S - v_B) at the deepest point.
    const Vec3 v_G_deepest =
        calcRelativeVelocity(kinematics, pair.segment_body, pair.plane_body, g.p_G_deepest);
    c.deflection_rate_m_per_s = -~g.normal_G * v_G_deepest;
    // F.1: the contact point on the penetration line, from the deepest point (fraction 0) to
    // the plane's surface (fraction 1), which lies d above it along n.
    c.point_G = g.p_G_deepest + spec.contact_point_fraction * c.deflection_m * g.normal_G;
    if (!g.in_contact) return c;
    c.normal_force_N = calcNormalForce(spec, memory, c.deflection_m, c.deflection_rate_m_per_s);
    const Vec3 v_G =
        calcRelativeVelocity(kinematics, pair.segment_body, pair.plane_body, c.point_G);
    c.force_G =
        calcPairForce(spec, memory, c.deflection_m, c.deflection_rate_m_per_s, g.normal_G, v_G);
    c.friction_G = c.force_G - c.normal_force_N * g.normal_G;
    return c;
}

// Two sorted lists of corners as one, without repeats.
std::vector<double> mergeCorners(std::vector<double> into, const std::vector<double>& more) {
    into.insert(into.end(), more.begin(), more.end());
    std::sort(into.begin(), into.end());
    into.erase(std::unique(into.begin(), into.end()), into.end());
    return into;
}

}  // namespace

PlaneContactForce::PairCorners PlaneContactForce::makePairCorners(const ContactLaw& law) {
    PairCorners c;
    std::vector<double> deflection = calcFunctionCorners(law.force.function);
    if (law.damping)
        deflection = mergeCorners(deflection, calcFunctionCorners(law.damping->function));
    deflection = mergeCorners(deflection, calcFunctionCorners(law.friction.function));
    for (double d : deflection)
        if (d > 0) c.deflection.push_back(d);
    if (law.damping && law.rate_factor) c.rate = calcFunctionCorners(law.rate_factor->function);
    if (law.rate_force)
        c.rate = mergeCorners(c.rate, calcFunctionCorners(law.rate_force->function));
    c.sliding = {law.friction_velocity_m_per_s};
    return c;
}

Vec3 calcRelativeVelocity(const body::BodyKinematics& kinematics, const MobilizedBody& a,
                          const MobilizedBody& b, const Vec3& p_G) {
    return kinematics.findStationVelocityInGround(a, kinematics.findStationAtGroundPoint(a, p_G)) -
           kinematics.findStationVelocityInGround(b, kinematics.findStationAtGroundPoint(b, p_G));
}

void applyForceAtGroundPoint(const body::BodyKinematics& kinematics, const MobilizedBody& body,
                             const Vec3& p_G, const Vec3& force_G,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces) {
    kinematics.applyForceToBodyPoint(body, kinematics.findStationAtGroundPoint(body, p_G), force_G,
                                     bodyForces);
}

PlaneContactForce::PlaneContactForce(const SimTK::GeneralForceSubsystem& forces,
                                     const body::BodyKinematicsCache& kinematics,
                                     std::vector<ContactPair> pairs)
    : m_kinematics(kinematics), m_pairs(std::move(pairs)), m_memory(forces) {
    for (const ContactPair& pair : m_pairs) {
        validatePair(pair);
        m_corners.push_back(makePairCorners(*pair.spec));
    }
}

void PlaneContactForce::realizeTopology(State& s) const {
    std::vector<UnloadingMemory> initial;
    for (const ContactPair& pair : m_pairs)
        initial.push_back(makeUnloadingMemory(pair.spec->force.function, pair.spec->unloading));
    m_memory.allocate(s, std::move(initial));
}

void PlaneContactForce::realizePosition(const State& s) const {
    std::vector<UnloadingMemory> next = m_memory.get(s);
    for (std::size_t i = 0; i < m_pairs.size(); ++i) {
        const ContactLaw& law = *m_pairs[i].spec;
        if (!needsUnloadingMemory(law.unloading)) continue;
        const double d = getMemoryDeflection(calcPairGeometry(s, m_pairs[i]));
        next[i] = updateUnloadingMemory(law.force.function, law.unloading, next[i], d);
    }
    m_memory.setUpdate(s, std::move(next));
}

std::vector<ContactState> PlaneContactForce::calcContactStates(const State& s) const {
    const std::vector<UnloadingMemory>& memory = m_memory.get(s);
    const body::BodyKinematics kinematics = m_kinematics.getKinematics(s);
    std::vector<ContactState> states;
    states.reserve(m_pairs.size());
    for (std::size_t i = 0; i < m_pairs.size(); ++i)
        states.push_back(calcPairState(kinematics, m_pairs[i], memory[i]));
    return states;
}

ContactState PlaneContactForce::calcContactState(const State& s, std::size_t i) const {
    return calcPairState(m_kinematics.getKinematics(s), m_pairs.at(i), m_memory.get(s).at(i));
}

void PlaneContactForce::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                  SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    const std::vector<UnloadingMemory>& memory = m_memory.get(s);
    const body::BodyKinematics kinematics = m_kinematics.getKinematics(s);
    for (std::size_t i = 0; i < m_pairs.size(); ++i) {
        const ContactPair& pair = m_pairs[i];
        const ContactState c = calcPairState(kinematics, pair, memory[i]);
        if (c.normal_force_N == 0) continue;  // no normal force means no friction either
        applyForceAtGroundPoint(kinematics, pair.segment_body, c.point_G, c.force_G, bodyForces);
        applyForceAtGroundPoint(kinematics, pair.plane_body, c.point_G, -c.force_G, bodyForces);
    }
}

// Damping: the rate of deflection is taken at the contact point (it is the deepest point's, which
// differs by the rotation over fraction x d, negligible for the Jacobian); the difference step is
// well inside the friction's full-strength speed and the rate factor's range. Stiffness: F(d) and
// the friction's mu(d) F_n by the deflection.
void PlaneContactForce::addForceJacobian(const State& s, sim::ForceJacobian& jacobian) const {
    const std::vector<UnloadingMemory>& memory = m_memory.get(s);
    const body::BodyKinematics kinematics = m_kinematics.getKinematics(s);
    for (std::size_t i = 0; i < m_pairs.size(); ++i) {
        const ContactPair& pair = m_pairs[i];
        const ContactState c = calcPairState(kinematics, pair, memory[i]);
        if (c.normal_force_N == 0) continue;
        const PairGeometry g = calcPairGeometry(kinematics, pair);
        const Vec3 v0_G =
            calcRelativeVelocity(kinematics, pair.segment_body, pair.plane_body, c.point_G);
        const auto force_G = [&](const Vec3& v_G) {
            const double ddot = c.deflection_rate_m_per_s - ~g.normal_G * (v_G - v0_G);
            return calcPairForce(*pair.spec, memory[i], c.deflection_m, ddot, g.normal_G, v_G);
        };
        // The segment displaced by x_G relative to the plane deflects by -n . x_G.
        const auto displacedForce_G = [&](const Vec3& x_G) {
            return calcPairForce(*pair.spec, memory[i], c.deflection_m - ~g.normal_G * x_G,
                                 c.deflection_rate_m_per_s, g.normal_G, v0_G);
        };
        constexpr double kDisplacementStep_m = 1e-6;
        jacobian.addPointBlock(
            pair.segment_body, pair.plane_body, c.point_G,
            sim::calcNegativeSlope(force_G, v0_G, 1e-3 * pair.spec->friction_velocity_m_per_s),
            sim::calcNegativeSlope(displacedForce_G, Vec3(0), kDisplacementStep_m));
    }
}

void PlaneContactForce::appendLawArguments(const State& s,
                                           std::vector<sim::LawArgument>& out) const {
    const body::BodyKinematics kinematics = m_kinematics.getKinematics(s);
    for (std::size_t i = 0; i < m_pairs.size(); ++i) {
        const ContactPair& pair = m_pairs[i];
        const PairGeometry g = calcPairGeometry(kinematics, pair);
        const double d = g.penetration.deflection_m;
        const Vec3 v_G =
            calcRelativeVelocity(kinematics, pair.segment_body, pair.plane_body, g.p_G_deepest);
        const double rate = -~g.normal_G * v_G;  // as calcPairState's
        const Vec3 point_G = g.p_G_deepest + pair.spec->contact_point_fraction * d * g.normal_G;
        const Vec3 v_point_G =
            calcRelativeVelocity(kinematics, pair.segment_body, pair.plane_body, point_G);
        const double sliding = (v_point_G - (~g.normal_G * v_point_G) * g.normal_G).norm();
        const PairCorners& c = m_corners[i];
        // The onset and the rate factor's nodes (its 0: the damper acting from there on) are
        // stiff branches' starts; the force table's nodes and the friction's end are not.
        out.push_back(
            {sim::CornerKind::ContactOnset, d, &sim::getZeroCorner(), g.penetration.inside, true});
        out.push_back({sim::CornerKind::ContactForceTable, d, &c.deflection, g.in_contact, false});
        out.push_back({sim::CornerKind::ContactRateTable, rate, &c.rate, g.in_contact, true});
        out.push_back({sim::CornerKind::ContactFriction, sliding, &c.sliding, g.in_contact, false});
    }
}

SimTK::Real PlaneContactForce::calcPotentialEnergy(const State& s) const {
    double energy = 0;
    for (const ContactPair& pair : m_pairs) {
        const PairGeometry g = calcPairGeometry(s, pair);
        if (g.in_contact) energy += calcElasticEnergy(*pair.spec, g.penetration.deflection_m);
    }
    return energy;
}

}  // namespace atb::env
