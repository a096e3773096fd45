#pragma once
// Shared by the contact tests: ATB functions in a line, and a sampled simulation.

#include <utility>
#include <vector>

#include "simbody_headers.h"

#include "model/environment.h"

namespace atb::testing {

inline Function1D makeConstant(double value) {
    Function1D f;
    f.constant = value;
    return f;
}

inline Function1D makeTable(std::vector<std::pair<double, double>> points) {
    Function1D f;
    f.kind = Function1D::Kind::Table;
    f.points = std::move(points);
    return f;
}

// Samples a simulation every `interval` up to `t_end`, calling visit(state) at each sample
// (realized to Stage::Dynamics).
template <class Visit>
void simulate(const SimTK::MultibodySystem& system, const SimTK::State& initial, double t_end,
              double interval, double accuracy, Visit visit) {
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(initial);
    for (double t = interval; t <= t_end + 0.5 * interval; t += interval) {
        ts.stepTo(t);
        system.realize(integ.getState(), SimTK::Stage::Dynamics);
        visit(integ.getState());
    }
}

}  // namespace atb::testing
