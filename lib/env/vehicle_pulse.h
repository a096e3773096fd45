#pragma once
// The vehicle's prescribed acceleration (ATB C cards, option 2) as an inertial load. The vehicle
// frame is Ground and does not rotate, so in it every body feels the d'Alembert force -m_i a(t) at
// its centre of mass and nothing else (docs/simbody-notes.md section 2);
// all kinematics are then relative to the vehicle.

#include <vector>

#include "simbody_headers.h"

#include "body/body_kinematics.h"
#include "model/environment.h"

namespace atb::env {

// The vehicle acceleration a(t) * unit(direction_G) in Ground, in m/s^2 (a from the pulse's
// function of time, held beyond its range). ATB's sign belongs to the data: a C.3 table A(t) in g
// along AX is the vehicle acceleration -G A(t) AX (C cards, option 2), so a(t) = -G A(t).
// Throws InputError if the direction is zero or not finite.
SimTK::Vec3 calcVehicleAcceleration(const VehiclePulse& pulse, double t_s);

class VehiclePulseForce : public SimTK::Force::Custom::Implementation {
public:
    // `forces` is the subsystem the element is added to (for its cache entry); the bodies' poses
    // are read from `kinematics` (both must outlive the force). Keeps a copy of the pulse.
    // Throws InputError if the pulse direction is zero or not finite.
    VehiclePulseForce(const SimTK::GeneralForceSubsystem& forces,
                      const body::BodyKinematicsCache& kinematics, VehiclePulse pulse);

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // An explicitly time-dependent field has no potential energy.
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    // The bodies' masses and mass centres: a cache entry of Stage::Instance (where Simbody keeps
    // them), filled once per Instance realization rather than looked up on every call.
    void realizeTopology(SimTK::State& s) const override;
    void realizeInstance(const SimTK::State& s) const override;

private:
    struct BodyMass {
        double mass_kg = 0;
        SimTK::Vec3 p_B_center{0};  // the mass centre in the body's frame [m]
    };
    const std::vector<BodyMass>& getMasses(const SimTK::State& s) const;

    const SimTK::GeneralForceSubsystem& m_forces;
    const body::BodyKinematicsCache& m_kinematics;
    VehiclePulse m_pulse;
    mutable SimTK::CacheEntryIndex m_masses;  // TOPOLOGY CACHE
};

}  // namespace atb::env
