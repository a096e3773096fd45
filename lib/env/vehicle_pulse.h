#pragma once
// The vehicle's prescribed acceleration (ATB C cards, option 2) as an inertial load. The vehicle
// frame is Ground and does not rotate, so in it every body feels the d'Alembert force -m_i a(t) at
// its centre of mass and nothing else (docs/simbody-notes.md section 4);
// all kinematics are then relative to the vehicle.

#include "simbody_headers.h"

#include "model/environment.h"

namespace atb::env {

// The vehicle acceleration a(t) * unit(direction_G) in Ground, in m/s^2 (a from the pulse's
// function of time, held beyond its range). ATB's sign belongs to the data: a C.3 table A(t) in g
// along AX is the vehicle acceleration -G A(t) AX (C cards, option 2), so a(t) = -G A(t).
// Throws InputError if the direction is zero or not finite.
SimTK::Vec3 calcVehicleAcceleration(const VehiclePulse& pulse, double t_s);

class VehiclePulseForce : public SimTK::Force::Custom::Implementation {
public:
    // Keeps a reference to `matter` (it must outlive the force) and a copy of the pulse.
    // Throws InputError if the pulse direction is zero or not finite.
    VehiclePulseForce(const SimTK::SimbodyMatterSubsystem& matter, VehiclePulse pulse);

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // An explicitly time-dependent field has no potential energy.
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

private:
    const SimTK::SimbodyMatterSubsystem& m_matter;
    VehiclePulse m_pulse;
};

}  // namespace atb::env
