#pragma once
// The pose X_GB and spatial velocity V_GB of every mobilized body, copied out of Simbody once per
// realization for the force elements that read them many times in one (contacts, joint
// resistance, muscles, the vehicle pulse). Each MobilizedBody::getBodyTransform or
// getBodyVelocity goes through Simbody's checked cache access, about 240 instructions in the
// Debian build (which keeps its debug checks), and the force elements made some 450 such look-ups
// per realization. The station functions below are Simbody's inline MobilizedBody formulas,
// operation for operation, so what the elements compute is bit-identical.
//
// The snapshot is a cache entry of the force subsystem valid from Stage::Velocity, filled by this
// element's realizeVelocity(): every force's calcForce() runs at Stage::Dynamics, after it. Code
// that runs at Stage::Position (the contacts' unloading memories) keeps Simbody's own look-ups.

#include <vector>

#include "simbody_headers.h"

namespace atb::body {

struct BodySnapshot {
    std::vector<SimTK::Transform> X_GB;   // indexed by MobilizedBodyIndex, Ground first
    std::vector<SimTK::SpatialVec> V_GB;  // {w_GB, v_GB}
};

// One State's body kinematics, read from its snapshot (a view: the State must outlive it).
class BodyKinematics {
public:
    explicit BodyKinematics(const BodySnapshot& snapshot) : m_snapshot(&snapshot) {}

    const SimTK::Transform& getBodyTransform(const SimTK::MobilizedBody& b) const {
        return m_snapshot->X_GB[b.getMobilizedBodyIndex()];
    }
    const SimTK::Rotation& getBodyRotation(const SimTK::MobilizedBody& b) const {
        return getBodyTransform(b).R();
    }
    const SimTK::SpatialVec& getBodyVelocity(const SimTK::MobilizedBody& b) const {
        return m_snapshot->V_GB[b.getMobilizedBodyIndex()];
    }
    const SimTK::Vec3& getBodyAngularVelocity(const SimTK::MobilizedBody& b) const {
        return getBodyVelocity(b)[0];
    }
    // X_GB p_B, as MobilizedBody::findStationLocationInGround.
    SimTK::Vec3 findStationLocationInGround(const SimTK::MobilizedBody& b,
                                            const SimTK::Vec3& p_B) const {
        return getBodyTransform(b) * p_B;
    }
    // ~X_GB p_G, as MobilizedBody::findStationAtGroundPoint.
    SimTK::Vec3 findStationAtGroundPoint(const SimTK::MobilizedBody& b,
                                         const SimTK::Vec3& p_G) const {
        return ~getBodyTransform(b) * p_G;
    }
    // v_GB + w_GB x (R_GB p_B), as MobilizedBody::findStationVelocityInGround.
    SimTK::Vec3 findStationVelocityInGround(const SimTK::MobilizedBody& b,
                                            const SimTK::Vec3& p_B) const {
        const SimTK::SpatialVec& V_GB = getBodyVelocity(b);
        const SimTK::Vec3 r_G = getBodyRotation(b) * p_B;
        return V_GB[1] + V_GB[0] % r_G;
    }
    // As MobilizedBody::applyForceToBodyPoint: the force F_G at the station p_B, added.
    void applyForceToBodyPoint(const SimTK::MobilizedBody& b, const SimTK::Vec3& p_B,
                               const SimTK::Vec3& force_G,
                               SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
        bodyForces[b.getMobilizedBodyIndex()] +=
            SimTK::SpatialVec((getBodyRotation(b) * p_B) % force_G, force_G);
    }

private:
    const BodySnapshot* m_snapshot;
};

class BodyKinematicsCache : public SimTK::Force::Custom::Implementation {
public:
    // Keeps a reference to `forces` (it must outlive the element).
    explicit BodyKinematicsCache(const SimTK::GeneralForceSubsystem& forces) : m_forces(forces) {}

    const SimTK::SimbodyMatterSubsystem& getMatter() const {
        return m_forces.getMultibodySystem().getMatterSubsystem();
    }
    // The State must be realized to Stage::Velocity.
    BodyKinematics getKinematics(const SimTK::State& s) const;

    // Force::Custom::Implementation: no force of its own.
    void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {}
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;
    void realizeVelocity(const SimTK::State& s) const override;

private:
    const SimTK::GeneralForceSubsystem& m_forces;
    mutable SimTK::CacheEntryIndex m_snapshot;  // TOPOLOGY CACHE
};

// Adds the snapshot element to `forces` (which owns it) and returns it.
const BodyKinematicsCache& addBodyKinematics(SimTK::GeneralForceSubsystem& forces);

}  // namespace atb::body
