#pragma once
// The Freivalds/Hatze muscle as a Simbody force element: a path of straight segments through
// points fixed on bodies, pulling them together with F = FSCALE f, where the normalised force f
// comes from the pure laws in this folder. Recruitment, activation, fatigue, a filtered force
// for the reflex and the muscle's work are Z variables in the State; the clasp-knife latch is a
// discrete variable set by an event (docs/muscle-model.md section 4).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "simbody_headers.h"

#include "body/body_kinematics.h"
#include "body/path_station.h"
#include "model/muscle_variant.h"
#include "muscle/force_terms.h"
#include "muscle/motor_units.h"
#include "sim/force_jacobian.h"
#include "sim/law_corners.h"

namespace atb::muscle {

// How the reflex state evolves; the defaults are the report's.
struct MuscleStateParams {
    double force_filter_time_s = 0.005;  // tau_f of the filtered force phi
    double clasp_knife_rate_per_s = 50;  // FMAX/s rise that trips the Golgi reflex (IV.C)
};

struct MuscleForceConfig {
    std::string id;
    double fscale_N = 0;
    std::vector<body::PathStation> path;
    MuscleVariant variant = MuscleVariant::Freivalds;
    RecruitmentCommand command;
    double rest_length_m = 0;  // l0
    bool start_recruited = false;
    std::optional<double> latch_release_s;
    // Reciprocal inhibition: the command is 0 from this time on (an agonist is recruiting).
    double inhibited_from_s = std::numeric_limits<double>::infinity();
    MuscleStateParams state_params;
};

// One straight piece of the path at one instant: the stations' offsets from their bodies'
// origins and the unit vector from the first station to the second, all in Ground.
struct PathSegmentGeometry {
    SimTK::Vec3 r_A_G{0};
    SimTK::Vec3 r_B_G{0};
    SimTK::Vec3 unit_G{0};  // 0 for a segment of zero length
};

// Everything the muscle computes at one instant, realized once per State at Stage::Dynamics.
struct MuscleDynamics {
    std::vector<PathSegmentGeometry> segments;
    double length_m = 0;
    double lengthening_speed_m_per_s = 0;
    double strain = 0;
    double strain_rate_per_s = 0;
    double command = 0;  // n*: the recruitment the muscle is driven towards
    double n = 0;        // recruited fraction after the floor
    double stimulation = 0;
    double t_c_s = 0;
    double m_per_s = 0;
    double strain_rate_max_per_s = 0;
    ForceTerms terms;
    double f_unfatigued = 0;
    double endurance_time_s = 0;
    double f = 0;  // after fatigue and the latch
    double force_N = 0;
    double force_rate_per_s = 0;  // (f - phi)/tau_f, the reflex's rate estimate
};

class MuscleForceImpl : public SimTK::Force::Custom::Implementation,
                        public sim::ForceJacobianSource,
                        public sim::LawCornerSource {
public:
    // The bodies' kinematics are read from `kinematics` (it must outlive the force).
    MuscleForceImpl(const SimTK::GeneralForceSubsystem& forces,
                    const body::BodyKinematicsCache& kinematics, MuscleForceConfig config);

    const MuscleForceConfig& getConfig() const { return m_config; }

    // State access (Z variables and the latch).
    double getRawRecruitment(const SimTK::State& s) const { return getZ(s, kRecruitment); }
    double getActivation(const SimTK::State& s) const { return getZ(s, kActivation); }
    double getFatigueDose(const SimTK::State& s) const { return getZ(s, kFatigueDose); }
    double getTimePastEndurance(const SimTK::State& s) const { return getZ(s, kTimePastEndurance); }
    double getFilteredForce(const SimTK::State& s) const { return getZ(s, kFilteredForce); }
    double getWork(const SimTK::State& s) const { return getZ(s, kWork); }
    // Recruitment moves at exactly 1/RECTIM towards its command (+1 up, -1 down) or holds (0);
    // RecruitmentEvent switches the direction when the command is reached or changes, so the
    // ramp is the report's straight line with no smoothing and no stiffness.
    int getRecruitmentDirection(const SimTK::State& s) const;
    double calcRecruitmentWitness(const SimTK::State& s) const;
    void updateRecruitmentDirection(SimTK::State& s) const;
    bool isLatched(const SimTK::State& s) const;
    double getLatchTime(const SimTK::State& s) const;
    void setLatched(SimTK::State& s, bool latched) const;

    // Sets the initial Z values (at rest or at the steady state of the command); call after the
    // posture is assembled, since the filtered force starts at the initial force.
    void initializeState(SimTK::State& s) const;

    // After a clasp-knife release: the motor units re-recruit from rest, and the filtered force
    // restarts at the force of that instant so the release itself cannot trip the reflex again.
    void restartAfterRelease(SimTK::State& s) const;

    // Needs the State realized to Stage::Velocity at least; computed once per realization.
    const MuscleDynamics& getDynamics(const SimTK::State& s) const;
    // The same, computed afresh into `d` (no cache): path kinematics and every law.
    void calcDynamics(const SimTK::State& s, MuscleDynamics& d) const;

    double calcPathLength(const SimTK::State& s) const;

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& s) const override;
    void realizeDynamics(const SimTK::State& s) const override;
    // A path block: dF/dldot of f_v and f_DE, dF/dl of f_l and f_PE (sim/force_jacobian.h).
    void addForceJacobian(const SimTK::State& s, sim::ForceJacobian& jacobian) const override;
    // f_DE's corner at zero lengthening speed and f_PE's at zero strain (sim/law_corners.h).
    void appendLawArguments(const SimTK::State& s,
                            std::vector<sim::LawArgument>& out) const override;

private:
    enum ZSlot {
        kRecruitment,
        kActivation,
        kFatigueDose,
        kTimePastEndurance,
        kFilteredForce,
        kWork,
        kNumZ
    };

    double getZ(const SimTK::State& s, ZSlot slot) const;
    double calcCommand(double time_s) const;
    double calcStimulation(double time_s) const;
    void resetFilteredForce(SimTK::State& s) const;
    void calcPathKinematics(const SimTK::State& s, MuscleDynamics& d) const;
    // The path's forces for a tension, added to bodyForces.
    void applyTension(const MuscleDynamics& d, double tension_N,
                      SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const;

    // The entry calcForce has brought up to date in this realization, without a validity check.
    const MuscleDynamics& getRealizedDynamics(const SimTK::State& s) const;

    const SimTK::GeneralForceSubsystem& m_forces;
    const body::BodyKinematicsCache& m_kinematics;
    MuscleForceConfig m_config;

    // TOPOLOGY CACHE: indices allocated in realizeTopology().
    mutable SimTK::ZIndex m_z0;
    mutable SimTK::DiscreteVariableIndex m_recruitDirection;
    mutable SimTK::DiscreteVariableIndex m_latched;
    mutable SimTK::DiscreteVariableIndex m_latchTime;
    mutable SimTK::CacheEntryIndex m_dynamics;
};

}  // namespace atb::muscle
