#include "muscle/muscle_force.h"

#include <algorithm>
#include <cmath>

#include "muscle/fatigue.h"

namespace atb::muscle {

using SimTK::State;
using SimTK::Vec3;

namespace {
// A holding recruitment restarts when its command moves by more than this.
constexpr double kRecruitmentReached = 1e-9;
// At an event, a recruitment this close to its command is set onto it and holds.
constexpr double kRecruitmentSnap = 1e-6;
// A moving recruitment that has passed its command by at most this much of its ramp has reached
// it: the event's localization leaves it up to a window (accuracy x 10 ms, so at most 1 ms at
// the largest accuracy the loader accepts, 0.1) past the crossing. Turning it back instead made
// it chatter about its command, an event every window (hundreds at accuracy 5e-3 on
// lateral_2gy). A command that jumps past the recruitment (a delay's end, inhibition) moves it
// further than this, except in the ramp's first millisecond.
constexpr double kRecruitmentReachedWithin_s = 1e-3;

// The value of a discrete variable or cache entry whose type is known from its allocation, without
// the checked downcast (a dynamic_cast in the Debian Simbody build, which keeps its debug checks):
// about 90 instructions a call, and the muscles make some 300 such calls per realization.
template <class T>
const T& getKnownValue(const SimTK::AbstractValue& value) {
    return static_cast<const SimTK::Value<T>&>(value).get();
}
}  // namespace

MuscleForceImpl::MuscleForceImpl(const SimTK::GeneralForceSubsystem& forces,
                                 const body::BodyKinematicsCache& kinematics,
                                 MuscleForceConfig config)
    : m_forces(forces), m_kinematics(kinematics), m_config(std::move(config)) {}

void MuscleForceImpl::realizeTopology(State& s) const {
    const SimTK::SubsystemIndex sx = m_forces.getMySubsystemIndex();
    m_z0 = s.allocateZ(sx, SimTK::Vector(kNumZ, 0.0));
    m_recruitDirection =
        s.allocateDiscreteVariable(sx, SimTK::Stage::Dynamics, new SimTK::Value<int>(0));
    m_latched = s.allocateDiscreteVariable(sx, SimTK::Stage::Dynamics, new SimTK::Value<int>(0));
    m_latchTime =
        s.allocateDiscreteVariable(sx, SimTK::Stage::Dynamics, new SimTK::Value<double>(0.0));
    // Valid from Stage::Velocity on (so while the forces are calculated, the State being then at
    // Velocity), and invalidated by Simbody itself when a Z or the latch changes: an event handler
    // changing only those invalidates Dynamics, which a Velocity entry would not see. Computed by
    // Stage::Dynamics (calcForce computes it), so from then on Simbody's validity check is a stage
    // comparison, not the check of every prerequisite's version.
    m_dynamics = s.allocateCacheEntryWithPrerequisites(
        sx, SimTK::Stage::Velocity, SimTK::Stage::Dynamics, false, false, true,
        {SimTK::DiscreteVarKey(sx, m_latched)}, {}, new SimTK::Value<MuscleDynamics>());
}

double MuscleForceImpl::getZ(const State& s, ZSlot slot) const {
    return s.getZ(m_forces.getMySubsystemIndex())[m_z0 + slot];
}

int MuscleForceImpl::getRecruitmentDirection(const State& s) const {
    return getKnownValue<int>(
        s.getDiscreteVariable(m_forces.getMySubsystemIndex(), m_recruitDirection));
}

// Rises through zero when a moving recruitment reaches its command, or when the command of a
// holding one changes (the command is piecewise constant in time).
double MuscleForceImpl::calcRecruitmentWitness(const State& s) const {
    const double gap = calcCommand(s.getTime()) - getRawRecruitment(s);
    const int direction = getRecruitmentDirection(s);
    return direction == 0 ? std::abs(gap) - kRecruitmentReached : -direction * gap;
}

void MuscleForceImpl::updateRecruitmentDirection(State& s) const {
    const SimTK::SubsystemIndex sx = m_forces.getMySubsystemIndex();
    const double command = calcCommand(s.getTime());
    const double gap = command - getRawRecruitment(s);
    int& direction = SimTK::Value<int>::updDowncast(s.updDiscreteVariable(sx, m_recruitDirection));
    const bool passed = direction * gap <= 0 &&
                        std::abs(gap) * m_config.command.rectim_s <= kRecruitmentReachedWithin_s;
    if (std::abs(gap) <= kRecruitmentSnap || (direction != 0 && passed)) {
        s.updZ(sx)[m_z0 + kRecruitment] = command;
        direction = 0;
    } else {
        direction = gap > 0 ? 1 : -1;
    }
}

bool MuscleForceImpl::isLatched(const State& s) const {
    return getKnownValue<int>(s.getDiscreteVariable(m_forces.getMySubsystemIndex(), m_latched)) !=
           0;
}

double MuscleForceImpl::getLatchTime(const State& s) const {
    return getKnownValue<double>(
        s.getDiscreteVariable(m_forces.getMySubsystemIndex(), m_latchTime));
}

void MuscleForceImpl::setLatched(State& s, bool latched) const {
    const SimTK::SubsystemIndex sx = m_forces.getMySubsystemIndex();
    SimTK::Value<int>::updDowncast(s.updDiscreteVariable(sx, m_latched)) = latched ? 1 : 0;
    SimTK::Value<double>::updDowncast(s.updDiscreteVariable(sx, m_latchTime)) = s.getTime();
}

// The voluntary command n*: FMU after the delay DEL, 0 while an agonist inhibits the muscle.
double MuscleForceImpl::calcCommand(double time_s) const {
    if (m_config.start_recruited)
        return time_s < m_config.inhibited_from_s ? m_config.command.fmu : 0;
    if (time_s < m_config.command.del_s || time_s >= m_config.inhibited_from_s) return 0;
    return m_config.command.fmu;
}

// The relative stimulation rate v of eq. 26: 1 while the muscle is commanded (constant rate,
// section III.C), 0 otherwise.
double MuscleForceImpl::calcStimulation(double time_s) const {
    return calcCommand(time_s) > 0 ? 1.0 : 0.0;
}

double MuscleForceImpl::calcPathLength(const State& s) const {
    double length = 0;
    for (std::size_t i = 0; i + 1 < m_config.path.size(); ++i) {
        const body::PathStation& a = m_config.path[i];
        const body::PathStation& b = m_config.path[i + 1];
        length += (b.body.findStationLocationInGround(s, b.p_B) -
                   a.body.findStationLocationInGround(s, a.p_B))
                      .norm();
    }
    return length;
}

// Each station's offset and velocity from its body's pose and velocity in the realization's
// snapshot; a station shared by two segments is computed once.
void MuscleForceImpl::calcPathKinematics(const State& s, MuscleDynamics& d) const {
    d.length_m = 0;
    d.lengthening_speed_m_per_s = 0;
    d.segments.resize(m_config.path.size() - 1);
    const body::BodyKinematics kinematics = m_kinematics.getKinematics(s);
    const auto station = [&kinematics](const body::PathStation& p, Vec3& r_G, Vec3& v_G) {
        const SimTK::Transform& X_GB = kinematics.getBodyTransform(p.body);
        const SimTK::SpatialVec& V_GB = kinematics.getBodyVelocity(p.body);
        r_G = X_GB.R() * p.p_B;
        v_G = V_GB[1] + V_GB[0] % r_G;
        return X_GB.p() + r_G;
    };
    Vec3 r_G, v_A_G;
    Vec3 p_A_G = station(m_config.path.front(), r_G, v_A_G);
    for (std::size_t i = 0; i + 1 < m_config.path.size(); ++i) {
        PathSegmentGeometry& g = d.segments[i];
        g.r_A_G = r_G;
        Vec3 v_B_G;
        const Vec3 p_B_G = station(m_config.path[i + 1], g.r_B_G, v_B_G);
        const Vec3 p_AB_G = p_B_G - p_A_G;
        const double segmentLength = p_AB_G.norm();
        g.unit_G = segmentLength > 0 ? p_AB_G / segmentLength : Vec3(0);
        d.length_m += segmentLength;
        d.lengthening_speed_m_per_s += ~g.unit_G * (v_B_G - v_A_G);
        p_A_G = p_B_G;
        r_G = g.r_B_G;
        v_A_G = v_B_G;
    }
    const double l0 = m_config.rest_length_m;
    d.strain = (d.length_m - l0) / l0;  // eq. 3
    d.strain_rate_per_s = d.lengthening_speed_m_per_s / l0;
}

void MuscleForceImpl::calcDynamics(const State& s, MuscleDynamics& d) const {
    calcPathKinematics(s, d);
    const double t = s.getTime();
    d.command = calcCommand(t);
    d.stimulation = calcStimulation(t);
    const double* z = s.getZ(m_forces.getMySubsystemIndex()).getContiguousScalarData() + m_z0;
    d.n = std::clamp(z[kRecruitment], kRecruitmentFloor, 1.0);
    d.t_c_s = calcContractionTime(d.n, m_config.command.n1, m_config.variant);
    d.m_per_s = calcActivationRateConstant(d.t_c_s);
    d.strain_rate_max_per_s = calcMaxStrainRate(d.t_c_s);
    const double g = std::clamp(z[kActivation], 0.0, 1.0);
    d.terms = calcForceTerms(m_config.variant, d.strain, d.strain_rate_per_s,
                             d.strain_rate_max_per_s, g, d.n);
    d.f_unfatigued = combineForce(d.terms, m_config.variant);
    d.endurance_time_s = calcEnduranceTime(d.f_unfatigued);
    const double fatigued = applyFatigue(d.f_unfatigued, z[kTimePastEndurance]);
    d.f = isLatched(s) ? 0.0 : fatigued;
    d.force_N = m_config.fscale_N * d.f;
    d.force_rate_per_s = (d.f - z[kFilteredForce]) / m_config.state_params.force_filter_time_s;
}

// Computed once per realization, not once per caller (calcForce, realizeDynamics, the reflex's
// witness, outputs); the cache entry's prerequisites keep it current (realizeTopology()).
const MuscleDynamics& MuscleForceImpl::getDynamics(const State& s) const {
    const SimTK::SubsystemIndex sx = m_forces.getMySubsystemIndex();
    // updCacheEntry: the value without getCacheEntry's second validity check.
    MuscleDynamics& d =
        static_cast<SimTK::Value<MuscleDynamics>&>(s.updCacheEntry(sx, m_dynamics)).upd();
    if (!s.isCacheValueRealized(sx, m_dynamics)) {
        calcDynamics(s, d);
        s.markCacheValueRealized(sx, m_dynamics);
    }
    return d;
}

// GeneralForceSubsystem calls every force's calcForce before any force's realizeDynamics in the
// same realization, so calcForce's getDynamics has checked and computed the entry.
const MuscleDynamics& MuscleForceImpl::getRealizedDynamics(const State& s) const {
    return static_cast<SimTK::Value<MuscleDynamics>&>(
               s.updCacheEntry(m_forces.getMySubsystemIndex(), m_dynamics))
        .get();
}

// Each straight segment of the path pulls its two end points towards each other; segments whose
// ends lie on the same body exert no net force on it and are skipped.
void MuscleForceImpl::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    const MuscleDynamics& d = getDynamics(s);
    if (d.force_N != 0) applyTension(d, d.force_N, bodyForces);
}

void MuscleForceImpl::applyTension(const MuscleDynamics& d, double tension_N,
                                   SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
    for (std::size_t i = 0; i + 1 < m_config.path.size(); ++i) {
        const SimTK::MobilizedBodyIndex a = m_config.path[i].body.getMobilizedBodyIndex();
        const SimTK::MobilizedBodyIndex b = m_config.path[i + 1].body.getMobilizedBodyIndex();
        if (a == b) continue;
        const PathSegmentGeometry& g = d.segments[i];
        const Vec3 f_A_G = tension_N * g.unit_G;
        bodyForces[a] += SimTK::SpatialVec(g.r_A_G % f_A_G, f_A_G);
        bodyForces[b] -= SimTK::SpatialVec(g.r_B_G % f_A_G, f_A_G);
    }
}

// dF/dldot (f_v, f_DE) and dF/dl (f_l, f_PE) at the current strain and rate, by central
// differences of the laws (everything else held), with the path's segments (their station
// Jacobians).
void MuscleForceImpl::addForceJacobian(const State& s, sim::ForceJacobian& jacobian) const {
    const MuscleDynamics& d = getDynamics(s);
    if (d.force_N == 0) return;
    const double g = std::clamp(getActivation(s), 0.0, 1.0);
    const double pastEndurance = getTimePastEndurance(s);
    const auto force = [&](double strain, double rate) {
        const ForceTerms terms =
            calcForceTerms(m_config.variant, strain, rate, d.strain_rate_max_per_s, g, d.n);
        return m_config.fscale_N *
               applyFatigue(combineForce(terms, m_config.variant), pastEndurance);
    };
    const double dF_dRate = sim::calcSlope([&](double r) { return force(d.strain, r); },
                                           d.strain_rate_per_s, 1e-4 * d.strain_rate_max_per_s);
    const double dF_dStrain =
        sim::calcSlope([&](double e) { return force(e, d.strain_rate_per_s); }, d.strain, 1e-6);
    std::vector<sim::ForceJacobian::PathSegment> segments;
    for (std::size_t i = 0; i + 1 < m_config.path.size(); ++i) {
        const SimTK::MobilizedBodyIndex a = m_config.path[i].body.getMobilizedBodyIndex();
        const SimTK::MobilizedBodyIndex b = m_config.path[i + 1].body.getMobilizedBodyIndex();
        const PathSegmentGeometry& geometry = d.segments[i];
        if (a != b) segments.push_back({a, b, geometry.r_A_G, geometry.r_B_G, geometry.unit_G});
    }
    const double l0 = m_config.rest_length_m;
    jacobian.addPathBlock(segments, dF_dRate / l0, dF_dStrain / l0);
}

void MuscleForceImpl::realizeDynamics(const State& s) const {
    const MuscleDynamics& d = getRealizedDynamics(s);
    const SimTK::SubsystemIndex sx = m_forces.getMySubsystemIndex();
    // The muscle's slots of the subsystem's contiguous Z and ZDot blocks, through plain pointers:
    // Vector's element access is an out-of-line call in the Debian build.
    const double* z = s.getZ(sx).getContiguousScalarData() + m_z0;
    double* zdot = s.updZDot(sx).updContiguousScalarData() + m_z0;
    // Recruitment rises and falls at 1/RECTIM (100 % in RECTIM, as the listing's FN = TIME/RECTIM).
    zdot[kRecruitment] = getRecruitmentDirection(s) / m_config.command.rectim_s;
    // Normalised Ca++ (eq. 26 divided by C): gdot = m (v - g), m from the current n (eq. 51).
    zdot[kActivation] = d.m_per_s * (d.stimulation - z[kActivation]);
    // Endurance (eq. 55) is reached when the dose of 1/T_end(f) accumulated above 15 % reaches 1.
    zdot[kFatigueDose] = std::isfinite(d.endurance_time_s) ? 1.0 / d.endurance_time_s : 0.0;
    zdot[kTimePastEndurance] = z[kFatigueDose] >= 1.0 ? 1.0 : 0.0;
    zdot[kFilteredForce] = d.force_rate_per_s;
    // The work done by the muscle on the bodies, -F ldot (the listing's ELOSS bookkeeping).
    zdot[kWork] = -d.force_N * d.lengthening_speed_m_per_s;
}

void MuscleForceImpl::initializeState(State& s) const {
    SimTK::Vector& z = s.updZ(m_forces.getMySubsystemIndex());
    const double command = m_config.start_recruited ? m_config.command.fmu : 0.0;
    z[m_z0 + kRecruitment] = command;
    z[m_z0 + kActivation] = m_config.start_recruited && command > 0 ? 1.0 : 0.0;
    z[m_z0 + kFatigueDose] = 0;
    z[m_z0 + kTimePastEndurance] = 0;
    z[m_z0 + kWork] = 0;
    z[m_z0 + kFilteredForce] = 0;
    setLatched(s, false);
    updateRecruitmentDirection(s);
    resetFilteredForce(s);
}

void MuscleForceImpl::restartAfterRelease(State& s) const {
    SimTK::Vector& z = s.updZ(m_forces.getMySubsystemIndex());
    z[m_z0 + kRecruitment] = 0;
    z[m_z0 + kActivation] = 0;
    updateRecruitmentDirection(s);
    resetFilteredForce(s);
}

void MuscleForceImpl::resetFilteredForce(State& s) const {
    m_forces.getSystem().realize(s, SimTK::Stage::Dynamics);
    const double f = getDynamics(s).f;
    s.updZ(m_forces.getMySubsystemIndex())[m_z0 + kFilteredForce] = f;
}

}  // namespace atb::muscle
