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
