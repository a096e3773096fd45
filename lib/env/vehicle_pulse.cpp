#include "env/vehicle_pulse.h"

#include <cmath>

#include "env/function1d.h"
#include "model/input_error.h"

namespace atb::env {

using SimTK::Vec3;

namespace {

Vec3 calcUnitDirection_G(const VehiclePulse& pulse) {
    const Vec3 d_G(pulse.direction_G[0], pulse.direction_G[1], pulse.direction_G[2]);
    const double length = d_G.norm();
    if (!(length > 0 && std::isfinite(length)))
        throw InputError("vehicle pulse '" + pulse.acceleration.name +
                         "': the direction must be a non-zero vector");
    return d_G / length;
}

}  // namespace

Vec3 calcVehicleAcceleration(const VehiclePulse& pulse, double t_s) {
    return evaluateFunction(pulse.acceleration.function, t_s) * calcUnitDirection_G(pulse);
}

VehiclePulseForce::VehiclePulseForce(const SimTK::GeneralForceSubsystem& forces,
                                     const body::BodyKinematicsCache& kinematics,
                                     VehiclePulse pulse)
    : m_forces(forces), m_kinematics(kinematics), m_pulse(std::move(pulse)) {
    calcUnitDirection_G(m_pulse);  // validates the direction once, at construction
}

void VehiclePulseForce::realizeTopology(SimTK::State& s) const {
    m_masses = s.allocateCacheEntry(m_forces.getMySubsystemIndex(), SimTK::Stage::Instance,
                                    new SimTK::Value<std::vector<BodyMass>>());
}

void VehiclePulseForce::realizeInstance(const SimTK::State& s) const {
    const SimTK::SimbodyMatterSubsystem& matter = m_kinematics.getMatter();
    std::vector<BodyMass>& masses = static_cast<SimTK::Value<std::vector<BodyMass>>&>(
                                        s.updCacheEntry(m_forces.getMySubsystemIndex(), m_masses))
                                        .upd();
    masses.resize(matter.getNumBodies());
    for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(i);
        masses[i] = {body.getBodyMass(s), body.getBodyMassCenterStation(s)};
    }
}

// The type is known from the allocation, so no checked downcast.
const std::vector<VehiclePulseForce::BodyMass>& VehiclePulseForce::getMasses(
    const SimTK::State& s) const {
    return static_cast<const SimTK::Value<std::vector<BodyMass>>&>(
               s.getCacheEntry(m_forces.getMySubsystemIndex(), m_masses))
        .get();
}

// Every mobilized body but Ground gets -m_i a(t) at its centre of mass: the inertial force of
// the vehicle frame's translation (no Coriolis or centrifugal terms: the vehicle does not rotate).
void VehiclePulseForce::calcForce(const SimTK::State& s,
                                  SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                  SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
    const Vec3 a_G = calcVehicleAcceleration(m_pulse, s.getTime());
    if (a_G == Vec3(0)) return;
    const SimTK::SimbodyMatterSubsystem& matter = m_kinematics.getMatter();
    const body::BodyKinematics kinematics = m_kinematics.getKinematics(s);
    const std::vector<BodyMass>& masses = getMasses(s);
    for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i)
        kinematics.applyForceToBodyPoint(matter.getMobilizedBody(i), masses[i].p_B_center,
                                         -masses[i].mass_kg * a_G, bodyForces);
}

}  // namespace atb::env
