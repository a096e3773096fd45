#pragma once
// A body of `mass_kg` on a slider along Ground's x axis (unit inertia), with its matter and force
// subsystems: the one-mobility rig of the integrator tests.

#include "simbody_headers.h"

namespace atb::testing {

struct FreeSlider {
    explicit FreeSlider(double mass_kg)
        : slider(matter.Ground(), SimTK::Transform(),
                 SimTK::Body::Rigid(
                     SimTK::MassProperties(mass_kg, SimTK::Vec3(0), SimTK::UnitInertia(1))),
                 SimTK::Transform()) {}

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider slider;
};

}  // namespace atb::testing
