#pragma once
// What a run records at each output time: muscle states and forces, joint angles and the
// muscles' torques about the pins, segment angles, angular velocities and
// accelerations, joint loads, energies. Column names are documented in
// docs/outputs.md.

#include <functional>
#include <string>
#include <vector>

#include "simbody_headers.h"

#include "sim/model_system.h"

namespace atb::sim {

// The reference of an output as a frame R fixed in a mobilized body B, with its origin at
// p_B_origin: the vehicle is Ground; a segment that is not simulated is Ground at the segment's
// posture pose.
struct ReferenceFrame {
    SimTK::MobilizedBody body;
    SimTK::Rotation R_BR;
    SimTK::Vec3 p_B_origin{0};
};

class OutputSampler {
public:
    explicit OutputSampler(const ModelSystem& model);

    const std::vector<std::string>& getColumns() const { return m_columns; }
    // The stage a State must be realized to for sample(): the highest its columns need,
    // Stage::Acceleration with a column of accelerations (segment and point accelerations,
    // accelerometers, angular accelerations, joint loads), otherwise Stage::Dynamics (the
    // muscles' and contacts' forces).
    SimTK::Stage getRequiredStage() const { return m_requiredStage; }
    // One row; the State must be realized to getRequiredStage().
    std::vector<double> sample(const SimTK::State& s) const;

private:
    using Probe = std::function<double(const SimTK::State&)>;
    // `stage`: the stage the probe needs (at most).
    void add(const std::string& column, Probe probe, SimTK::Stage stage = SimTK::Stage::Dynamics);
    void addAcceleration(const std::string& column, Probe probe);  // a column of accelerations
    void addMuscleColumns(const muscle::MuscleForceImpl& m);
    void addJointColumns(const body::SimulatedJoint& j);
    void addSegmentAngle(const SegmentAngleOutput& a);
    void addSegmentKinematics(const std::string& segment);
    void addYawPitchRollColumns(const std::string& prefix,
                                std::function<SimTK::Rotation(const SimTK::State&)> R_RS);
    void addPointKinematics(const PointOutput& point);
    void addAccelerometer(const AccelerometerOutput& accelerometer);
    void addAngularColumns(const AngularOutput& angular);
    void addJointLoadColumns(const JointLoadOutput& load);
    void addStationColumns(const std::string& prefix, const SimTK::MobilizedBody& body,
                           const SimTK::Vec3& p_B, const ReferenceFrame& ref);
    void addGroupColumns();
    void addEnergyColumns();
    void addContactColumns();
    void addSegmentContactColumns();
    void addBeltColumns();
    void addSum(const SumOutput& sum);

    const ModelSystem& m_model;
    std::vector<std::string> m_columns;
    std::vector<Probe> m_probes;
    std::vector<SimTK::Stage> m_stages;  // each probe's
    SimTK::Stage m_requiredStage = SimTK::Stage::Dynamics;
};

}  // namespace atb::sim
