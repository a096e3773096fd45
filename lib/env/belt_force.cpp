#include "env/belt_force.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "env/function1d.h"
#include "model/input_error.h"

namespace atb::env {

using atb::muscle::PathStation;
using SimTK::State;
using SimTK::Vec3;

namespace {

// The vector from station a to station b, in Ground.
Vec3 calcSpanVector_G(const State& s, const PathStation& a, const PathStation& b) {
    return b.body.findStationLocationInGround(s, b.p_B) -
           a.body.findStationLocationInGround(s, a.p_B);
}

// A belt pulls and never pushes: a constant or a table with a negative value is refused. A
// polynomial is taken as given (its sign between its coefficients' roots is the input's concern).
bool isNonNegative(const Function1D& f) {
    if (f.kind == Function1D::Kind::Constant) return f.constant >= 0;
    return std::all_of(f.points.begin(), f.points.end(),
                       [](const std::pair<double, double>& p) { return p.second >= 0; });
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
                     std::vector<PathStation> path, std::vector<double> reference_lengths_m)
    : m_force(belt.force.function), m_unloading(belt.unloading), m_memory(forces),
      m_path(std::move(path)), m_referenceLengths(std::move(reference_lengths_m)) {
    const std::string where = "belt '" + belt.name + "': ";
    if (m_path.size() < 2) throw InputError(where + "needs at least two points");
    if (m_referenceLengths.size() + 1 != m_path.size())
        throw InputError(where + std::to_string(m_path.size()) + " points but " +
                         std::to_string(m_referenceLengths.size()) + " reference span lengths");
    for (double bb : m_referenceLengths)
        if (!(bb > 0 && std::isfinite(bb)))
            throw InputError(where + "reference span length " + std::to_string(bb) +
                             " m must be positive");
    if (!isNonNegative(m_force))
        throw InputError(where + "force function '" + belt.force.name + "' has a negative value");
}

void BeltForce::realizeTopology(State& s) const {
    m_memory.allocate(s, std::vector<UnloadingMemory>(m_referenceLengths.size(),
                                                      makeUnloadingMemory(m_force, m_unloading)));
}

void BeltForce::realizePosition(const State& s) const {
    std::vector<UnloadingMemory> next = m_memory.get(s);
    if (needsUnloadingMemory(m_unloading)) {
        const std::vector<double> lengths = calcBeltSpanLengths(s, m_path);
        for (std::size_t k = 0; k < next.size(); ++k)
            next[k] = updateUnloadingMemory(m_force, m_unloading, next[k],
                                            lengths[k] / m_referenceLengths[k] - 1);
    }
    m_memory.setUpdate(s, std::move(next));
}

bool BeltForce::isWithinOneBody(std::size_t span) const {
    return m_path[span].body.getMobilizedBodyIndex() ==
           m_path[span + 1].body.getMobilizedBodyIndex();
}

std::vector<BeltForce::Span> BeltForce::calcSpans(const State& s) const {
    const std::vector<UnloadingMemory>& memory = m_memory.get(s);
    std::vector<Span> spans(m_referenceLengths.size());
    for (std::size_t k = 0; k < spans.size(); ++k) {
        const Vec3 p_AB_G = calcSpanVector_G(s, m_path[k], m_path[k + 1]);
        const double length = p_AB_G.norm();
        spans[k].strain = length / m_referenceLengths[k] - 1;  // ATB F.8: e_k = l_k/BB_k - 1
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

// Each stretched span pulls its first station along +u and its second along -u. A span whose two
// ends lie on one body exerts no net force or moment on it and is skipped.
void BeltForce::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                          SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    const std::vector<Span> spans = calcSpans(s);
    for (std::size_t k = 0; k < spans.size(); ++k) {
        if (spans[k].tension_N == 0 || isWithinOneBody(k)) continue;
        const Vec3 f_A_G = spans[k].tension_N * spans[k].u_G;
        const PathStation& a = m_path[k];
        const PathStation& b = m_path[k + 1];
        a.body.applyForceToBodyPoint(s, a.p_B, f_A_G, bodyForces);
        b.body.applyForceToBodyPoint(s, b.p_B, -f_A_G, bodyForces);
    }
}

SimTK::Real BeltForce::calcPotentialEnergy(const State& s) const {
    const std::vector<Span> spans = calcSpans(s);
    double energy = 0;
    for (std::size_t k = 0; k < spans.size(); ++k)
        if (spans[k].strain > 0)
            energy += m_referenceLengths[k] * integrateFunction(m_force, 0, spans[k].strain);
    return energy;
}

}  // namespace atb::env
