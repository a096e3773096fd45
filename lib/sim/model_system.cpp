#include "sim/model_system.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>

#include "body/frames.h"
#include "env/function1d.h"
#include "env/vehicle_pulse.h"
#include "sim/seating.h"
#include "model/input_error.h"
#include "muscle/muscle.h"

namespace atb::sim {

using SimTK::Vec3;

namespace {

Experiment withSeatedPosture(Experiment e) {
    e.posture = calcSeatedPosture(e);
    return e;
}

bool isVehicle(const std::string& segment) { return segment == "ground" || segment == "vehicle"; }

}  // namespace

ModelSystem::ModelSystem(const Experiment& experiment)
    : m_experiment(withSeatedPosture(experiment)),
      m_matter(m_system),
      m_forces(m_system),
      m_body(body::buildBody(m_matter, m_forces, m_experiment)) {
    SimTK::Force::Gravity(m_forces, m_matter,
                          body::toVec3(m_experiment.loading.gravity_G_m_per_s2));
    addMuscles();
    addEnvironment();
    addJointLocks();
    m_system.realizeTopology();
}

std::vector<Vec3> calcPosturePoints_G(const std::vector<PathPoint>& points,
                                      const body::BuiltBody& body) {
    std::vector<Vec3> p_G;
    for (const PathPoint& p : points) {
        const Vec3 p_S = body::toVec3(p.p_S_m);
        p_G.push_back(isVehicle(p.segment) ? p_S : body.getPosturePose(p.segment) * p_S);
    }
    return p_G;
}

std::vector<double> calcPostureSpanLengths(const std::vector<PathPoint>& points,
                                           const body::BuiltBody& body) {
    const std::vector<Vec3> p_G = calcPosturePoints_G(points, body);
    std::vector<double> lengths;
    for (std::size_t i = 0; i + 1 < p_G.size(); ++i)
        lengths.push_back((p_G[i + 1] - p_G[i]).norm());
    return lengths;
}

double calcRestLength(const MuscleSpec& spec, const body::BuiltBody& body) {
    if (spec.rest_length_m) return *spec.rest_length_m;
    double length = 0;
    for (double span : calcPostureSpanLengths(spec.path, body)) length += span;
    const double rest_m = length / (1 + spec.pre_strain.value_or(0));
    if (!(rest_m >= kMinRestLength_m)) {
        char value[32];
        std::snprintf(value, sizeof value, "%.3g", rest_m);
        throw InputError(
            "muscle " + spec.id + ": its rest length (its path length in the posture" +
            (spec.pre_strain ? " over 1 + pre_strain" : "") + ") is " + value +
            " m, below the minimum of 1 mm: the origin and insertion are (nearly) at one point");
    }
    return rest_m;
}

// Reciprocal inhibition (section IV.C): while a voluntary group recruits, the commands of its
// antagonists are 0. The muscle is inhibited from the earliest start of any agonist.
double ModelSystem::calcInhibitionTime(const MuscleSpec& spec) const {
    double from = std::numeric_limits<double>::infinity();
    for (const MuscleGroup& g : m_experiment.musculature.groups) {
        const bool voluntary = std::count(m_experiment.voluntary_groups.begin(),
                                          m_experiment.voluntary_groups.end(), g.name) > 0;
        const bool antagonist =
            std::count(g.antagonists.begin(), g.antagonists.end(), spec.group) > 0;
        if (!voluntary || !antagonist) continue;
        for (const MuscleSpec& agonist : m_experiment.musculature.muscles)
            if (agonist.group == g.name && agonist.motor_units.fmu_percent > 0)
                from = std::min(from, agonist.start_recruited ? 0.0 : agonist.motor_units.del_s);
    }
    return from;
}

muscle::MuscleForceConfig ModelSystem::makeMuscleConfig(const MuscleSpec& spec) {
    muscle::MuscleForceConfig config;
    config.id = spec.id;
    config.fscale_N = spec.fscale_N;
    for (const PathPoint& p : spec.path) config.path.push_back(findStation(p));
    config.variant = spec.variant;
    try {
        config.command = muscle::applyInputRules(spec.id, spec.motor_units, m_warnings);
    } catch (const std::invalid_argument& e) {
        throw InputError(m_experiment.source_file + ": " + e.what());
    }
    config.rest_length_m = calcRestLength(spec, m_body);
    config.start_recruited = spec.start_recruited;
    config.latch_release_s = spec.latch_release_s;
    config.state_params.clasp_knife_rate_per_s = spec.clasp_knife_rate_per_s;
    config.inhibited_from_s = calcInhibitionTime(spec);
    if (spec.start_recruited && spec.motor_units.del_s > 0)
        m_warnings.push_back(spec.id + ": starts recruited, so its delay DEL " +
                             std::to_string(spec.motor_units.del_s) + " s has no effect");
    return config;
}

void ModelSystem::addMuscles() {
    for (const MuscleSpec& spec : m_experiment.musculature.muscles) {
        const muscle::AddedMuscle added =
            muscle::addMuscle(m_system, m_forces, m_body.getKinematics(), makeMuscleConfig(spec));
        m_muscles.push_back(&added.force);
        m_reflexes.push_back(&added.reflex);
    }
}

void ModelSystem::addJointLocks() {
    for (const body::SimulatedJoint& j : m_body.getJoints()) {
        if (!j.frames.joint->lock || j.locked) continue;
        auto* event = new body::JointLockEvent(j);
        m_system.addEventHandler(event);  // the System owns it
        m_locks.push_back(event);
    }
}

body::PathStation ModelSystem::findStation(const PathPoint& point) const {
    const auto [mobod, p_B] = m_body.findStation(
        isVehicle(point.segment) ? "ground" : point.segment, body::toVec3(point.p_S_m));
    return {mobod, p_B};
}

void ModelSystem::addEnvironment() {
    const Environment& env = m_experiment.environment;
    if (env.pulse)
        SimTK::Force::Custom(
            m_forces, new env::VehiclePulseForce(m_forces, m_body.getKinematics(), *env.pulse));
    addContacts();
    addSegmentContacts();
    addBelts();
}

void ModelSystem::addContacts() {
    const Environment& env = m_experiment.environment;
    if (env.contacts.empty()) return;
    std::vector<env::ContactPair> pairs;
    for (const PlaneContact& c : env.contacts) {
        const Plane& plane = *std::find_if(env.planes.begin(), env.planes.end(),
                                           [&](const Plane& p) { return p.name == c.plane; });
        const Segment& segment = *m_experiment.body.findSegment(c.segment);
        env::ContactPair pair;
        pair.spec = &c;
        pair.plane = env::makePlaneGeometry(plane);
        const body::PathStation origin = findStation({plane.segment, {0, 0, 0}});
        pair.plane_body = origin.body;
        pair.X_B_P = isVehicle(plane.segment) || m_body.isSimulated(plane.segment)
                         ? SimTK::Transform()
                         : m_body.getPosturePose(plane.segment);
        pair.segment_body = m_body.getMobilizedBody(c.segment);
        pair.semi_axes = body::toVec3(segment.contact_ellipsoid.semi_axes_m);
        pair.p_S_center = body::toVec3(segment.contact_ellipsoid.p_S_center_m);
        pairs.push_back(pair);
    }
    auto* contacts = new env::PlaneContactForce(m_forces, m_body.getKinematics(), std::move(pairs));
    SimTK::Force::Custom(m_forces, contacts);
    m_contacts = contacts;
}

// A segment not simulated is fixed in Ground at its posture pose.
env::ContactEllipsoid ModelSystem::makeContactEllipsoid(const std::string& segment) const {
    const Ellipsoid& e = m_experiment.body.findSegment(segment)->contact_ellipsoid;
    const bool simulated = m_body.isSimulated(segment);
    return {simulated ? m_body.getMobilizedBody(segment) : m_matter.getGround(),
            simulated ? SimTK::Transform() : m_body.getPosturePose(segment),
            body::toVec3(e.semi_axes_m), body::toVec3(e.p_S_center_m)};
}

void ModelSystem::addSegmentContacts() {
    std::vector<env::SegmentContactPair> pairs;
    for (const SegmentContact& c : m_experiment.environment.segment_contacts)
        if (m_body.isSimulated(c.segment) || m_body.isSimulated(c.other_segment))
            pairs.push_back(
                {&c, makeContactEllipsoid(c.segment), makeContactEllipsoid(c.other_segment)});
    if (pairs.empty()) return;
    auto* contacts =
        new env::SegmentContactForce(m_forces, m_body.getKinematics(), std::move(pairs));
    SimTK::Force::Custom(m_forces, contacts);
    m_segment_contacts = contacts;
}

std::vector<PathPoint> resolveBeltPoints(const Belt& belt, const Body& body) {
    std::vector<PathPoint> points;
    for (const BeltPoint& p : belt.points) {
        if (!p.on_ellipsoid) {
            points.push_back(p);
            continue;
        }
        const Segment* segment = body.findSegment(p.segment);
        const std::optional<Vector3> p_S =
            segment ? calcPointOnEllipsoid(segment->contact_ellipsoid, p.p_S_m) : std::nullopt;
        if (!p_S)
            throw InputError("belt " + belt.name + ": a point on_ellipsoid needs a segment with " +
                             "an ellipsoid and a point other than its centre");
        points.push_back({p.segment, *p_S});
    }
    return points;
}

// The outward normals, in the segments' axes S, of the points the belt may leave.
std::vector<std::optional<Vec3>> calcBeltPointNormals_S(const Belt& belt,
                                                        const std::vector<PathPoint>& points,
                                                        const Body& body) {
    std::vector<std::optional<Vec3>> n_S(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (!belt.points[k].leaves_path) continue;
        const auto n = calcEllipsoidNormal(body.findSegment(points[k].segment)->contact_ellipsoid,
                                           points[k].p_S_m);
        if (n) n_S[k] = body::toVec3(*n);
    }
    return n_S;
}

env::BeltPath makeInitialBeltPath(const Belt& belt, const std::vector<PathPoint>& points,
                                  const std::vector<std::optional<Vec3>>& n_S,
                                  const body::BuiltBody& body) {
    const std::vector<Vec3> p_G = calcPosturePoints_G(points, body);
    std::vector<std::optional<Vec3>> n_G(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
        if (n_S[k]) n_G[k] = body.getPosturePose(points[k].segment).R() * *n_S[k];
    std::vector<std::size_t> stations(points.size());
    std::iota(stations.begin(), stations.end(), std::size_t{0});
    for (std::size_t pass = 0; pass < points.size(); ++pass) {
        const std::vector<std::size_t> next = env::calcWrappedStations(stations, p_G, n_G);
        if (next == stations) break;
        stations = next;
    }
    std::vector<PathPoint> on;
    for (std::size_t k : stations) on.push_back(points[k]);
    return {stations,
            env::calcBeltReferenceLengths(calcPostureSpanLengths(on, body), belt.slack_m)};
}

// The ellipsoid each belt point with lateral friction slides over, in its segment's axes (its
// body's, for a simulated segment with a normal; other points stay where they are).
std::vector<std::optional<env::BeltSurface>> makeBeltSurfaces(
    const Belt& belt, const std::vector<std::optional<Vec3>>& n_B, const Body& body,
    const body::BuiltBody& built) {
    std::vector<std::optional<env::BeltSurface>> surfaces(belt.points.size());
    for (std::size_t k = 0; k < belt.points.size(); ++k) {
        const BeltPoint& p = belt.points[k];
        if (!p.lateral_friction || !p.friction || !n_B[k] || !built.isSimulated(p.segment))
            continue;
        const Ellipsoid& e = body.findSegment(p.segment)->contact_ellipsoid;
        surfaces[k] = env::BeltSurface{body::toVec3(e.semi_axes_m), body::toVec3(e.p_S_center_m),
                                       env::evaluateFunction(p.lateral_friction->function, 0)};
    }
    return surfaces;
}

void ModelSystem::addBelts() {
    for (const Belt& belt : m_experiment.environment.belts) {
        const std::vector<PathPoint> points = resolveBeltPoints(belt, m_experiment.body);
        const std::vector<std::optional<Vec3>> n_S =
            calcBeltPointNormals_S(belt, points, m_experiment.body);
        std::vector<body::PathStation> path;
        std::vector<std::optional<Vec3>> n_B(points.size());
        for (std::size_t k = 0; k < points.size(); ++k) {
            path.push_back(findStation(points[k]));
            if (n_S[k])
                n_B[k] = m_body.isSimulated(points[k].segment)
                             ? *n_S[k]
                             : m_body.getPosturePose(points[k].segment).R() * *n_S[k];
        }
        auto* force = new env::BeltForce(m_forces, belt, std::move(path),
                                         makeInitialBeltPath(belt, points, n_S, m_body), n_B,
                                         makeBeltSurfaces(belt, n_B, m_experiment.body, m_body));
        SimTK::Force::Custom(m_forces, force);
        m_belts.push_back(force);
    }
}

SimTK::State ModelSystem::makeInitialState() const {
    SimTK::State s = m_system.getDefaultState();
    m_body.setPosture(s);
    m_body.setVelocities(s);
    for (const muscle::MuscleForceImpl* m : m_muscles) m->initializeState(s);
    for (const body::JointLockEvent* lock : m_locks) lock->initialize(s);
    m_system.realize(s, SimTK::Stage::Dynamics);
    return s;
}

std::vector<const ForceJacobianSource*> ModelSystem::getForceJacobianSources() const {
    std::vector<const ForceJacobianSource*> sources;
    if (m_body.getResistance()) sources.push_back(m_body.getResistance());
    if (m_contacts) sources.push_back(m_contacts);
    for (const muscle::MuscleForceImpl* m : m_muscles) sources.push_back(m);
    return sources;
}

SimTK::Vector ModelSystem::calcMuscleGeneralizedForces(const SimTK::State& s) const {
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(m_matter.getNumBodies(),
                                                 SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particleForces;
    SimTK::Vector mobilityForces(s.getNU(), 0.0);
    for (const muscle::MuscleForceImpl* m : m_muscles)
        m->calcForce(s, bodyForces, particleForces, mobilityForces);
    SimTK::Vector generalized;
    m_matter.multiplyBySystemJacobianTranspose(s, bodyForces, generalized);
    return generalized + mobilityForces;
}

}  // namespace atb::sim
