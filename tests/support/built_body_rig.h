#pragma once
// A body built by atb::body::buildBody from an Experiment filled in code, with Simbody gravity
// in the same force subsystem: the rig of the body tests.

#include <string>

#include "body/body_builder.h"
#include "body/frames.h"

namespace atb::test {

inline Segment makeSegment(const std::string& name, double mass_kg, const Vector3& inertia_kgm2) {
    Segment s;
    s.name = name;
    s.mass_kg = mass_kg;
    s.principal_inertia_kgm2 = inertia_kgm2;
    return s;
}

// A joint from `proximal` to `distal` with its centre at p_P_J in the proximal and p_D_J in the
// distal segment frame, joint axes along the segment axes, no springs.
inline Joint makeJoint(const std::string& name, const std::string& proximal,
                       const std::string& distal, JointType type, const Vector3& p_P_J_m,
                       const Vector3& p_D_J_m) {
    Joint j;
    j.name = name;
    j.proximal = proximal;
    j.distal = distal;
    j.type = type;
    j.p_P_J_m = p_P_J_m;
    j.p_D_J_m = p_D_J_m;
    return j;
}

struct BuiltBodyRig {
    Experiment experiment;  // the built body points into its joints
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    body::BuiltBody built;

    explicit BuiltBodyRig(Experiment e)
        : experiment(std::move(e)), built(body::buildBody(matter, forces, experiment)) {
        SimTK::Force::Gravity(forces, matter, body::toVec3(experiment.loading.gravity_G_m_per_s2));
    }
};

}  // namespace atb::test
