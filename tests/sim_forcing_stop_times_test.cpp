// The corners of the forcing in time (sim/forcing_stop_times.h) by hand, and the implicit-damping
// integrator's steps ending at them: a slider pushed by a force ramp that starts at t_c.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/forcing_stop_times.h"
#include "sim/implicit_damping_integrator.h"

namespace atb::sim {
namespace {

Function1D makeTable(Function1D::Kind kind, std::vector<std::pair<double, double>> points) {
    Function1D f;
    f.kind = kind;
    f.points = std::move(points);
    return f;
}

TEST(ForcingStopTimes, ATablesNodesInsideTheRun) {
    const Function1D f =
        makeTable(Function1D::Kind::Table, {{0, 0}, {0.01, 19.6}, {0.2, 19.6}, {0.5, 0}});
    EXPECT_EQ(calcCornerTimes(f, 0.3), (std::vector<double>{0.01, 0.2}));
}

TEST(ForcingStopTimes, AQuadraticTablesJoinsOnly) {
    // Triples (0, 1, 2) and (2, 3, 4): smooth at the nodes 1 and 3.
    const Function1D f = makeTable(Function1D::Kind::QuadraticTable,
                                   {{0, 0}, {0.01, 5}, {0.02, 8}, {0.03, 9}, {0.04, 9}});
    EXPECT_EQ(calcCornerTimes(f, 1), (std::vector<double>{0.02, 0.04}));
}

TEST(ForcingStopTimes, RangeEndsOfAPolynomialAndAHalfSine) {
    Function1D p;
    p.kind = Function1D::Kind::Polynomial;
    p.x_min = 0.05;
    p.x_max = 0.15;
    EXPECT_EQ(calcCornerTimes(p, 1), (std::vector<double>{0.05, 0.15}));
    Function1D h;
    h.kind = Function1D::Kind::HalfSine;
    h.x_max = 0.08;
    EXPECT_EQ(calcCornerTimes(h, 1), (std::vector<double>{0.08}));
    EXPECT_TRUE(calcCornerTimes(Function1D{}, 1).empty());  // a constant
    Environment none;
    EXPECT_TRUE(calcForcingStopTimes(none, 1).empty());
}

// F = c (t - t_c) for t > t_c on a free 1 kg slider at rest: x = c (t - t_c)^3 / 6 after t_c.
class RampForce : public SimTK::Force::Custom::Implementation {
public:
    RampForce(SimTK::MobilizedBody body, double c, double t_c) : m_body(body), m_c(c), m_tc(t_c) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        m_body.applyOneMobilityForce(s, 0, m_c * std::max(0.0, s.getTime() - m_tc), mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    SimTK::MobilizedBody m_body;
    double m_c, m_tc;
};

// A slider with the ramp, integrated to t_c and then to 0.2 s, with or without the stop at t_c.
struct RampRun {
    double atCorner = 0, atEnd = 0;
};

RampRun runRamp(double c, double t_c, bool stopAtTheCorner) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::MobilizedBody::Slider slider(
        matter.Ground(), SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1))),
        SimTK::Transform());
    SimTK::Force::Custom(forces, new RampForce(slider, c, t_c));
    ImplicitDampingIntegrator integ(system, {}, 1e-6, 0);
    if (stopAtTheCorner) integ.setStopTimes({t_c});
    integ.initialize(system.realizeTopology());
    RampRun run;
    integ.stepTo(t_c);
    run.atCorner = slider.getOneQ(integ.getState(), 0);
    integ.stepTo(0.2);
    run.atEnd = slider.getOneQ(integ.getState(), 0);
    return run;
}

TEST(ForcingStopTimes, TheIntegratorsStepsEndAtThem) {
    const double c = 100, t_c = 0.0437, d = 0.2 - t_c;
    const RampRun stopped = runRamp(c, t_c, true);
    EXPECT_EQ(stopped.atCorner, 0);  // at rest up to the corner, exactly: no step crossed it
    EXPECT_NEAR(stopped.atEnd, c * d * d * d / 6, 1e-6);
    // Without the stop the growing first steps (0.01 s, then 5x) cross t_c, and the state there
    // is an interpolant of a step that felt the ramp.
    EXPECT_NE(runRamp(c, t_c, false).atCorner, 0);
}

}  // namespace
}  // namespace atb::sim
