#include "env/belt_force.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "env/belt_sliding.h"
#include "env/function1d.h"
#include "model/input_error.h"

namespace atb::env {

using atb::body::PathStation;
using SimTK::State;
using SimTK::Vec3;

namespace {

// The vector from station a to station b, in Ground.
Vec3 calcSpanVector_G(const State& s, const PathStation& a, const PathStation& b) {
    return b.body.findStationLocationInGround(s, b.p_B) -
           a.body.findStationLocationInGround(s, a.p_B);
}

// The stations' points in their bodies.
std::vector<Vec3> getStationPoints_B(const std::vector<PathStation>& stations) {
    std::vector<Vec3> p_B;
    for (const PathStation& p : stations) p_B.push_back(p.p_B);
    return p_B;
}

// A belt pulls and never pushes: a constant or a table with a negative value is refused. A
// polynomial is taken as given (its sign between its coefficients' roots is the input's concern).
bool isNonNegative(const Function1D& f) {
    if (f.kind == Function1D::Kind::Constant) return f.constant >= 0;
    return std::all_of(f.points.begin(), f.points.end(),
                       [](const std::pair<double, double>& p) { return p.second >= 0; });
}

// 0, 1, ..., n - 1.
std::vector<std::size_t> makeAllStations(std::size_t n) {
    std::vector<std::size_t> stations(n);
    std::iota(stations.begin(), stations.end(), std::size_t{0});
    return stations;
}

// The memory of the most loaded source span (largest D_ref), for a span of a changed path [U].
UnloadingMemory selectMemory(const std::vector<UnloadingMemory>& memory,
                             const std::vector<std::size_t>& sources) {
    return memory[*std::max_element(
        sources.begin(), sources.end(), [&](std::size_t a, std::size_t b) {
            return memory[a].unloading.d_ref < memory[b].unloading.d_ref;
        })];
}

}  // namespace

std::vector<double> calcBeltReferenceLengths(const std::vector<double>& initial_span_lengths,
                                             double slack_m) {
    if (initial_span_lengths.empty()) throw InputError("belt: the path has no span");
    for (double l : initial_span_lengths)
        if (!(std::isfinite(l) && l >= 0))
            throw InputError("belt: initial span length " + std::to_string(l) + " m is invalid");
    const double total =
        std::accumulate(initial_span_lengths.begin(), initial_span_lengths.end(), 0.0);
    if (!(total > 0 && slack_m > -total))
        throw InputError("belt: slack " + std::to_string(slack_m) + " m must exceed minus the " +
                         "initial belt length " + std::to_string(total) + " m");
    // ATB F.8: BB_k = (1 + SLACK/L) l_k.
    const double scale = 1 + slack_m / total;
    std::vector<double> reference(initial_span_lengths.size());
    std::transform(initial_span_lengths.begin(), initial_span_lengths.end(), reference.begin(),
                   [scale](double l) { return scale * l; });
    return reference;
}

std::vector<double> calcBeltSpanLengths(const State& s, const std::vector<PathStation>& path) {
    std::vector<double> lengths;
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
        lengths.push_back(calcSpanVector_G(s, path[k], path[k + 1]).norm());
    return lengths;
}

BeltForce::BeltForce(const SimTK::GeneralForceSubsystem& forces, const Belt& belt,
                     std::vector<PathStation> path, BeltPath initial,
                     std::vector<std::optional<Vec3>> n_B,
                     std::vector<std::optional<BeltSurface>> surfaces)
    : m_force(belt.force.function),
      m_unloading(belt.unloading),
      m_memory(forces),
      m_path(forces),
      m_slip{belt.max_iterations, belt.tolerance_m},
      m_stations(std::move(path)),
      m_normals_B(std::move(n_B)),
      m_surfaces(std::move(surfaces)),
      m_points_B(forces),
      m_initial(std::move(initial)) {
    const std::string where = "belt '" + belt.name + "': ";
    if (m_stations.size() < 2) throw InputError(where + "needs at least two points");
    if (m_normals_B.empty()) m_normals_B.resize(m_stations.size());
    if (m_surfaces.empty()) m_surfaces.resize(m_stations.size());
    if (m_surfaces.size() != m_stations.size())
        throw InputError(where + std::to_string(m_surfaces.size()) + " sliding surfaces for " +
                         std::to_string(m_stations.size()) + " points");
    const std::vector<std::size_t>& on = m_initial.stations;
    if (m_initial.reference_m.size() + 1 != on.size() || belt.points.size() != m_stations.size() ||
        m_normals_B.size() != m_stations.size())
        throw InputError(where + std::to_string(m_stations.size()) + " stations, " +
                         std::to_string(belt.points.size()) + " points, " +
                         std::to_string(m_normals_B.size()) + " normals and " +
                         std::to_string(m_initial.reference_m.size()) + " reference span lengths");
    if (on.front() != 0 || on.back() + 1 != m_stations.size() ||
        std::adjacent_find(on.begin(), on.end(), std::greater_equal<>()) != on.end())
        throw InputError(where + "the initial path must run from the first point to the last");
    for (double bb : m_initial.reference_m)
        if (!(bb > 0 && std::isfinite(bb)))
            throw InputError(where + "reference span length " + std::to_string(bb) +
                             " m must be positive");
    if (m_normals_B.front() || m_normals_B.back())
        throw InputError(where + "an end point anchors the belt and cannot leave its path");
    if (!isNonNegative(m_force))
        throw InputError(where + "force function '" + belt.force.name + "' has a negative value");
    if (!(m_slip.max_iterations >= 1 && m_slip.tolerance_m > 0))
        throw InputError(where + "max_iterations must be >= 1 and tolerance > 0");
    for (std::size_t k = 0; k < belt.points.size(); ++k) {
        if (!belt.points[k].friction) continue;
        if (k == 0 || k + 1 == belt.points.size())
            throw InputError(where + "an end point is an anchor and cannot slip (friction)");
        const double mu = evaluateFunction(belt.points[k].friction->function, 0);
        if (!(mu >= 0 && std::isfinite(mu)))
            throw InputError(where + "friction mu(0) = " + std::to_string(mu) + " must be >= 0");
        m_rings.push_back({k, mu});
    }
    for (std::size_t k = 0; k < m_surfaces.size(); ++k)
        if (m_surfaces[k] &&
            (!belt.points[k].friction || !m_normals_B[k] || !(m_surfaces[k]->mu_across >= 0)))
            throw InputError(where + "point " + std::to_string(k + 1) + " slides across the " +
                             "belt only with friction along it, a normal and mu_across >= 0");
}

BeltForce::BeltForce(const SimTK::GeneralForceSubsystem& forces, const Belt& belt,
                     std::vector<PathStation> path, std::vector<double> reference_lengths_m)
    : BeltForce(forces, belt, path, {makeAllStations(path.size()), std::move(reference_lengths_m)},
                {}) {}

const BeltPath& BeltForce::getPath(const State& s) const { return m_path.get(s); }

const std::vector<double>& BeltForce::getReferenceLengths(const State& s) const {
    return m_path.get(s).reference_m;
}

const std::vector<Vec3>& BeltForce::getPoints_B(const State& s) const { return m_points_B.get(s); }

void BeltForce::realizeTopology(State& s) const {
    m_memory.allocate(s, std::vector<UnloadingMemory>(m_initial.reference_m.size(),
                                                      makeUnloadingMemory(m_force, m_unloading)));
    m_path.allocate(s, m_initial);
    m_points_B.allocate(s, getStationPoints_B(m_stations));
}

// The points on the path as the slip solve takes them (env/harness_slip_solve.h): a point with
// friction slides along the belt, over its ellipsoid across it when it has a sliding surface, its
// normal that of the surface or the given one; the spans' tensions follow the F.9 memory.
HarnessSlip BeltForce::calcSlipUpdate(const State& s) const {
    const BeltPath& path = m_path.get(s);
    const std::vector<Vec3> p_G = calcPoints_G(s);
    std::vector<HarnessSlipPoint> points;
    for (std::size_t k : path.stations) {
        HarnessSlipPoint point;
        point.p_G = p_G[k];
        const auto ring = std::find_if(m_rings.begin(), m_rings.end(),
                                       [k](const Ring& r) { return r.point == k; });
        if (ring != m_rings.end()) {
            point.mu_along = ring->friction;
            if (const std::optional<BeltSurface>& e = m_surfaces[k]) {
                const SimTK::Transform& X_GB = m_stations[k].body.getBodyTransform(s);
                point.surface = SlipSurface{X_GB.R(), X_GB * e->p_B_center_m, e->semi_axes_m};
                point.mu_across = e->mu_across;
            } else if (m_normals_B[k]) {
                point.n_G = calcNormal_G(s, k);
            }
        }
        points.push_back(point);
    }
    const std::vector<UnloadingMemory>& memory = m_memory.get(s);
    const SpanStrainTension tension = [&](std::size_t k, double strain) {
        return calcUnloadingForce(m_force, m_unloading, memory[k], strain);
    };
    return calcHarnessSlip(m_slip, points, tension, path.reference_m);
}

std::vector<Vec3> BeltForce::calcPoints_G(const State& s) const {
    const std::vector<Vec3>& p_B = m_points_B.get(s);
    std::vector<Vec3> p_G;
    for (std::size_t k = 0; k < m_stations.size(); ++k)
        p_G.push_back(m_stations[k].body.findStationLocationInGround(s, p_B[k]));
    return p_G;
}

// The outward unit normal at a point the belt may leave or that slides, in Ground: of its
// ellipsoid where it is now for a sliding point, the given one otherwise.
Vec3 BeltForce::calcNormal_G(const State& s, std::size_t point) const {
    const SimTK::MobilizedBody& body = m_stations[point].body;
    if (const std::optional<BeltSurface>& e = m_surfaces[point])
        return body.expressVectorInGroundFrame(
            s, calcEllipsoidNormal(e->semi_axes_m, e->p_B_center_m, m_points_B.get(s)[point]));
    return body.expressVectorInGroundFrame(s, *m_normals_B[point]);
}

// The next step's path from the belt points' current positions (env/belt_path.h); unchanged
// stations keep their spans as they are.
void BeltForce::updatePath(const State& s, BeltPath& path,
                           std::vector<UnloadingMemory>& memory) const {
    if (std::none_of(m_normals_B.begin(), m_normals_B.end(),
                     [](const std::optional<Vec3>& n) { return n.has_value(); }))
        return;
    const std::vector<Vec3> p_G = calcPoints_G(s);
    std::vector<std::optional<Vec3>> n_G(m_stations.size());
    for (std::size_t k = 0; k < m_stations.size(); ++k)
        if (m_normals_B[k]) n_G[k] = calcNormal_G(s, k);
    const std::vector<std::size_t> stations = calcWrappedStations(path.stations, p_G, n_G);
    if (stations == path.stations) return;
    const BeltPathChange change = calcBeltPathChange(path, stations, p_G);
    std::vector<UnloadingMemory> next;
    for (const std::vector<std::size_t>& sources : change.sources)
        next.push_back(selectMemory(memory, sources));
    path = change.path;
    memory = std::move(next);
}

void BeltForce::realizePosition(const State& s) const {
    const std::vector<Span> spans = calcSpans(s);
    const HarnessSlip slip = calcSlipUpdate(s);
    BeltPath path{m_path.get(s).stations, slip.reference_m};
    std::vector<Vec3> p_B = m_points_B.get(s);
    for (std::size_t j = 0; j < path.stations.size(); ++j)
        if (m_surfaces[path.stations[j]])
            p_B[path.stations[j]] =
                m_stations[path.stations[j]].body.getBodyTransform(s).shiftBaseStationToFrame(
                    slip.p_G[j]);
    m_points_B.setUpdate(s, std::move(p_B));
    std::vector<UnloadingMemory> next = m_memory.get(s);
    if (needsUnloadingMemory(m_unloading))
        for (std::size_t k = 0; k < next.size(); ++k)
            next[k] = updateUnloadingMemory(m_force, m_unloading, next[k],
                                            spans[k].length_m / path.reference_m[k] - 1);
    updatePath(s, path, next);
    m_memory.setUpdate(s, std::move(next));
    m_path.setUpdate(s, std::move(path));
}

std::vector<BeltForce::Span> BeltForce::calcSpans(const State& s) const {
    const std::vector<UnloadingMemory>& memory = m_memory.get(s);
    const BeltPath& path = m_path.get(s);
    const std::vector<Vec3> p_G = calcPoints_G(s);
    std::vector<Span> spans(path.reference_m.size());
    for (std::size_t k = 0; k < spans.size(); ++k) {
        const Vec3 p_AB_G = p_G[path.stations[k + 1]] - p_G[path.stations[k]];
        const double length = p_AB_G.norm();
        spans[k].length_m = length;
        spans[k].strain = length / path.reference_m[k] - 1;  // ATB F.8: e_k = l_k/BB_k - 1
        // ATB F.8: only a stretched span (e > 0) carries a force, by the F.9 rule.
        spans[k].tension_N = calcUnloadingForce(m_force, m_unloading, memory[k], spans[k].strain);
        if (length > 0) spans[k].u_G = p_AB_G / length;
    }
    return spans;
}

BeltState BeltForce::calcBeltState(const State& s) const {
    BeltState state;
    for (const Span& span : calcSpans(s)) {
        state.span_strain.push_back(span.strain);
        state.span_tension_N.push_back(span.tension_N);
        state.max_tension_N = std::max(state.max_tension_N, span.tension_N);
    }
    return state;
}

// The force on each station of the path: its spans' pulls, T u towards each neighbour, and at a
// slip ring with a normal that pull with its parts across and along the belt clipped to
// mu_across and mu along times its normal part (env/belt_sliding.h; no limit across without a
// sliding surface).
std::vector<Vec3> BeltForce::calcForces_G(const State& s, const std::vector<Span>& spans) const {
    const std::vector<std::size_t>& on = m_path.get(s).stations;
    std::vector<Vec3> f_G(on.size(), Vec3(0));
    for (std::size_t k = 0; k < spans.size(); ++k) {
        f_G[k] += spans[k].tension_N * spans[k].u_G;
        f_G[k + 1] -= spans[k].tension_N * spans[k].u_G;
    }
    for (const Ring& ring : m_rings) {
        const auto it = std::lower_bound(on.begin(), on.end(), ring.point);
        if (it == on.end() || *it != ring.point) continue;
        if (!m_normals_B[ring.point] && !m_surfaces[ring.point]) continue;
        const std::size_t j = static_cast<std::size_t>(it - on.begin());
        const std::optional<BeltPointFrame> frame =
            calcBeltPointFrame(-spans[j - 1].u_G, spans[j].u_G, calcNormal_G(s, ring.point));
        if (!frame) continue;
        const std::optional<BeltSurface>& e = m_surfaces[ring.point];
        f_G[j] = calcLimitedBeltPointForce(f_G[j], *frame, e ? e->mu_across : SimTK::Infinity,
                                           ring.friction);
    }
    return f_G;
}

void BeltForce::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                          SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    const std::vector<Span> spans = calcSpans(s);
    const std::vector<std::size_t>& on = m_path.get(s).stations;
    const std::vector<Vec3> f_G = calcForces_G(s, spans);
    const std::vector<Vec3>& p_B = m_points_B.get(s);
    for (std::size_t j = 0; j < on.size(); ++j)
        if (f_G[j].norm() > 0)
            m_stations[on[j]].body.applyForceToBodyPoint(s, p_B[on[j]], f_G[j], bodyForces);
}

SimTK::Real BeltForce::calcPotentialEnergy(const State& s) const {
    const std::vector<Span> spans = calcSpans(s);
    const std::vector<double>& reference = m_path.get(s).reference_m;
    double energy = 0;
    for (std::size_t k = 0; k < spans.size(); ++k)
        if (spans[k].strain > 0)
            energy += reference[k] * integrateFunction(m_force, 0, spans[k].strain);
    return energy;
}

}  // namespace atb::env
