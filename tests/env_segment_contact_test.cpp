// ATB segment-segment contact (F.3) as a force element: two spheres against hand values for the
// contact point and force, two tumbling free ellipsoids for action and reaction and the exact
// deflection rate, and a free sphere dropped on a welded one for energy conservation (elastic),
// monotonic loss (damped) and no force while apart.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "env/ellipsoid_contact_geometry.h"
#include "env/segment_contact_force.h"
#include "support/contact_test_helpers.h"

namespace atb::env {
namespace {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;
using testing::makeConstant;
using testing::makeTable;
using testing::simulate;

constexpr double kTight = 1e-12;
constexpr double kGravity = 9.81;   // m/s^2
constexpr double kStiffness = 1e5;  // N/m, F(d) = k d

// F(d) = k d up to 0.5 m, friction mu, optional viscous damping c ddot (both signs if
// symmetric, else while loading only as in the decks).
SegmentContact makeContact(double mu, double damping_Ns_per_m = 0, bool symmetric = false) {
    SegmentContact c;
    c.segment = "A";
    c.other_segment = "B";
    c.force = {"F", makeTable({{0, 0}, {0.5, 0.5 * kStiffness}})};
    c.friction = {"mu", makeConstant(mu)};
    if (damping_Ns_per_m > 0) {
        c.damping = NamedFunction{"C", makeConstant(damping_Ns_per_m)};
        c.rate_factor = NamedFunction{
            "h", symmetric ? makeTable({{-10, -10}, {10, 10}}) : makeTable({{0, 0}, {10, 10}})};
    }
    return c;
}

SimTK::Body::Rigid makeBody(double mass_kg, double radius_m) {
    return SimTK::Body::Rigid(
        SimTK::MassProperties(mass_kg, Vec3(0), SimTK::UnitInertia(0.4 * radius_m * radius_m)));
}

// A: a free body; B: free or welded to Ground at the origin. Optional gravity along -y.
struct Rig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SegmentContact spec;
    MobilizedBody::Free a;
    MobilizedBody b;
    const SegmentContactForce* contact = nullptr;

    Rig(SegmentContact contactSpec, const ContactEllipsoid& a_shape,
        const ContactEllipsoid& b_shape, bool b_welded, bool gravity)
        : spec(std::move(contactSpec)),
          a(matter.Ground(), makeBody(2, SimTK::max(a_shape.semi_axes))) {
        const SimTK::Body::Rigid bBody = makeBody(5, SimTK::max(b_shape.semi_axes));
        if (b_welded)
            b = MobilizedBody::Weld(matter.Ground(), bBody);
        else
            b = MobilizedBody::Free(matter.Ground(), bBody);
        SegmentContactPair pair{&spec, a_shape, b_shape};
        pair.a.body = a;
        pair.b.body = b;
        auto* impl = new SegmentContactForce(forces, atb::body::addBodyKinematics(forces), {pair});
        contact = impl;
        const SimTK::Force::Custom element(forces, impl);  // the subsystem owns impl
        if (gravity) SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, kGravity);
        system.realizeTopology();
    }

    ContactState calcState(const State& s) const { return contact->calcContactState(s, 0); }

    double calcEnergy(const State& s) const {
        system.realize(s, SimTK::Stage::Dynamics);
        return system.calcEnergy(s);
    }

    SimTK::Vector_<SpatialVec> calcBodyForces(const State& s) const {
        SimTK::Vector_<SpatialVec> bodyForces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
        SimTK::Vector_<Vec3> particleForces;
        SimTK::Vector mobilityForces(matter.getNumMobilities(), 0.0);
        contact->calcForce(s, bodyForces, particleForces, mobilityForces);
        return bodyForces;
    }
};

ContactEllipsoid makeEllipsoid(const Vec3& semi_axes_m, const Vec3& p_S_center_m) {
    return {MobilizedBody(), Transform(), semi_axes_m, p_S_center_m};
}

ContactEllipsoid makeSphere(double radius_m) { return makeEllipsoid(Vec3(radius_m), Vec3(0)); }

// A 0.05 m sphere with its centre 0.14 above a 0.1 m sphere: d = 0.01, n = -y (A to B), A's
// deepest point 0.09 up, B's 0.10 up; the force on A is k d = 1000 N up.
TEST(SegmentContactForce, ContactPointAndForceOfTwoSpheres) {
    Rig rig(makeContact(0), makeSphere(0.05), makeSphere(0.1), true, false);
    State s = rig.system.getDefaultState();
    rig.a.setQToFitTransform(s, Transform(Vec3(0, 0.14, 0)));
    rig.system.realize(s, SimTK::Stage::Velocity);
    ContactState c = rig.calcState(s);
    EXPECT_NEAR(c.deflection_m, 0.01, kTight);
    EXPECT_NEAR(c.normal_force_N, 1000, 1e-8);
    EXPECT_LT((c.force_G - Vec3(0, 1000, 0)).norm(), 1e-8);
    EXPECT_LT((c.point_G - Vec3(0, 0.1, 0)).norm(), kTight);  // fraction 1: B's deepest point
    rig.spec.contact_point_fraction = 0;
    EXPECT_LT((rig.calcState(s).point_G - Vec3(0, 0.09, 0)).norm(), kTight);
    rig.spec.contact_point_fraction = 0.5;
    EXPECT_LT((rig.calcState(s).point_G - Vec3(0, 0.095, 0)).norm(), kTight);
    EXPECT_NEAR(rig.contact->calcPotentialEnergy(s), 0.5 * kStiffness * 0.01 * 0.01, 1e-9);
}

TEST(SegmentContactForce, NoForceWhileApart) {
    Rig rig(makeContact(0.5), makeSphere(0.05), makeSphere(0.1), true, false);
    State s = rig.system.getDefaultState();
    rig.a.setQToFitTransform(s, Transform(Vec3(0.03, 0.2, 0)));
    rig.a.setUToFitVelocity(s, SpatialVec(Vec3(1, 2, 3), Vec3(0.5, -4, 0.1)));
    rig.system.realize(s, SimTK::Stage::Velocity);
    const ContactState c = rig.calcState(s);
    EXPECT_NEAR(c.deflection_m, 0.15 - Vec3(0.03, 0.2, 0).norm(), kTight);  // minus the gap
    EXPECT_EQ(c.normal_force_N, 0);
    EXPECT_EQ(c.force_G.norm(), 0);
    const SimTK::Vector_<SpatialVec> bodyForces = rig.calcBodyForces(s);
    for (int i = 0; i < bodyForces.size(); ++i)
        EXPECT_EQ(bodyForces[i][0].norm() + bodyForces[i][1].norm(), 0);
    EXPECT_EQ(rig.contact->calcPotentialEnergy(s), 0);
}

// Verify a failed penetration solve (a non-finite placement) is an error naming the pair, raised
// where the configuration is realized (the penetrations are solved once per configuration).
TEST(SegmentContactForce, SolverFailureNamesThePair) {
    Rig rig(makeContact(0), makeSphere(0.05), makeSphere(0.1), true, false);
    State s = rig.system.getDefaultState();
    rig.a.setQToFitTransform(s, Transform(Vec3(0, SimTK::NaN, 0)));
    try {
        rig.system.realize(s, SimTK::Stage::Velocity);
        FAIL() << "a non-finite placement was realized";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("segment contact 'A'/'B'"), std::string::npos)
            << e.what();
    }
}

TEST(SegmentContactForce, RejectsInvalidPairs) {
    const SegmentContact spec = makeContact(0);
    SimTK::MultibodySystem system;
    const SimTK::GeneralForceSubsystem forces(system);
    const atb::body::BodyKinematicsCache kinematics(forces);
    SegmentContactPair pair{&spec, makeSphere(0.1), makeSphere(0.1)};
    EXPECT_NO_THROW(SegmentContactForce(forces, kinematics, {pair}));
    pair.b.semi_axes = Vec3(0.1, 0, 0.1);
    EXPECT_THROW(SegmentContactForce(forces, kinematics, {pair}), std::invalid_argument);
    pair.b = makeSphere(0.1);
    SegmentContact slow = spec;
    slow.friction_velocity_m_per_s = 0;
    pair.spec = &slow;
    EXPECT_THROW(SegmentContactForce(forces, kinematics, {pair}), std::invalid_argument);
    SegmentContact beyond = spec;
    beyond.contact_point_fraction = -0.1;
    pair.spec = &beyond;
    EXPECT_THROW(SegmentContactForce(forces, kinematics, {pair}), std::invalid_argument);
    pair.spec = nullptr;
    EXPECT_THROW(SegmentContactForce(forces, kinematics, {pair}), std::invalid_argument);
}

// Two tumbling, overlapping ellipsoids off their bodies' origins, with friction and damping.
const Vec3 kSemiAxesA(0.12, 0.08, 0.06), kCenterA(0.02, -0.01, 0.03);
const Vec3 kSemiAxesB(0.1, 0.07, 0.09), kCenterB(-0.01, 0.02, 0);

struct TumblingPair {
    Rig rig;
    State state;

    explicit TumblingPair(double mu)
        : rig(makeContact(mu, 800), makeEllipsoid(kSemiAxesA, kCenterA),
              makeEllipsoid(kSemiAxesB, kCenterB), false, false) {
        rig.spec.contact_point_fraction = 0.4;
        state = rig.system.getDefaultState();
        const Rotation R_GA(SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, 0.5, SimTK::YAxis, -0.2,
                            SimTK::ZAxis);
        rig.a.setQToFitTransform(state, Transform(R_GA, Vec3(0.05, 0.12, -0.02)));
        rig.a.setUToFitVelocity(state, SpatialVec(Vec3(2, -1, 3), Vec3(0.5, -0.3, 0.8)));
        rig.b.setQToFitTransform(state,
                                 Transform(Rotation(-0.7, SimTK::ZAxis), Vec3(0, -0.03, 0.01)));
        rig.b.setUToFitVelocity(state, SpatialVec(Vec3(0.5, -1, 0.3), Vec3(0.2, 0.4, -0.1)));
        rig.system.realize(state, SimTK::Stage::Velocity);
    }
};

TEST(SegmentContactForce, EqualAndOppositeForcesAndMoments) {
    TumblingPair pair(0.6);
    const Rig& rig = pair.rig;
    const ContactState c = rig.calcState(pair.state);
    ASSERT_GT(c.normal_force_N, 0);
    const SimTK::Vector_<SpatialVec> bodyForces = rig.calcBodyForces(pair.state);
    EXPECT_LT((bodyForces[rig.a.getMobilizedBodyIndex()][1] - c.force_G).norm(), 1e-9);
    Vec3 force(0), moment_G(0);  // moments about the Ground origin
    for (SimTK::MobodIndex i(0); i < rig.matter.getNumBodies(); ++i) {
        const Vec3 p_G_origin = rig.matter.getMobilizedBody(i).getBodyOriginLocation(pair.state);
        force += bodyForces[i][1];
        moment_G += bodyForces[i][0] + p_G_origin % bodyForces[i][1];
    }
    EXPECT_LT(force.norm(), 1e-9 * c.force_G.norm());
    EXPECT_LT(moment_G.norm(), 1e-9 * c.force_G.norm());
    EXPECT_GT(c.force_G.norm(), c.normal_force_N);  // friction acts too
    // The moment on A about the contact point is zero: the force acts there.
    const SpatialVec& onA = bodyForces[rig.a.getMobilizedBodyIndex()];
    const Vec3 p_G_a = rig.a.getBodyOriginLocation(pair.state);
    EXPECT_LT((onA[0] + (p_G_a - c.point_G) % onA[1]).norm(), 1e-9 * c.force_G.norm());
}

// The normal part is -F_n along the solver's n, the rest is tangential.
TEST(SegmentContactForce, NormalForceAlongThePenetrationNormal) {
    TumblingPair pair(0.6);
    const Rig& rig = pair.rig;
    const ContactState c = rig.calcState(pair.state);
    const auto place = [&](const MobilizedBody& body, const Vec3& a, const Vec3& center) {
        const Transform& X_GB = body.getBodyTransform(pair.state);
        return EllipsoidPlacement{a, X_GB.R(), X_GB * center};
    };
    const EllipsoidPenetration p = calcEllipsoidPenetration(place(rig.a, kSemiAxesA, kCenterA),
                                                            place(rig.b, kSemiAxesB, kCenterB));
    EXPECT_NEAR(c.deflection_m, p.deflection_m, kTight);
    EXPECT_NEAR(~c.force_G * p.normal_G, -c.normal_force_N, 1e-9 * c.normal_force_N);
    EXPECT_GT(c.deflection_rate_m_per_s, 0.1);  // loading: the damping adds
    EXPECT_NEAR(c.normal_force_N, kStiffness * c.deflection_m + 800 * c.deflection_rate_m_per_s,
                1e-9 * c.normal_force_N);
}

// ddot from velocities (envelope theorem) against a central difference of d along the motion.
TEST(SegmentContactForce, DeflectionRateMatchesFiniteDifference) {
    TumblingPair pair(0.6);
    const Rig& rig = pair.rig;
    const double rate = rig.calcState(pair.state).deflection_rate_m_per_s;
    const double h = 1e-6;
    auto deflectionAt = [&](double dt) {
        State s = pair.state;
        s.updQ() = pair.state.getQ() + dt * pair.state.getQDot();
        rig.system.realize(s, SimTK::Stage::Velocity);
        return rig.calcState(s).deflection_m;
    };
    const double finiteDifference = (deflectionAt(h) - deflectionAt(-h)) / (2 * h);
    EXPECT_GT(std::abs(rate), 0.1);
    EXPECT_NEAR(rate, finiteDifference, 1e-7);
}

// A 2 kg, 0.05 m sphere dropped from 0.1 m above a welded 0.1 m sphere, 1 cm off-centre.
struct DropRig : Rig {
    State initial;

    explicit DropRig(SegmentContact spec)
        : Rig(std::move(spec), makeSphere(0.05), makeSphere(0.1), true, true) {
        initial = system.getDefaultState();
        a.setQToFitTransform(initial, Transform(Vec3(0.01, 0.25, 0)));
        system.realize(initial, SimTK::Stage::Velocity);
    }
};

TEST(SegmentContactForce, ElasticDropConservesEnergyAndBouncesBack) {
    DropRig rig(makeContact(0));
    const double initial = rig.calcEnergy(rig.initial);
    double maxError = 0, maxForce = 0, finalSpeedUp = 0, finalDeflection = 0;
    simulate(rig.system, rig.initial, 0.25, 1e-3, 1e-8, [&](const State& s) {
        maxError = std::max(maxError, std::abs(rig.calcEnergy(s) - initial));
        const ContactState c = rig.calcState(s);
        maxForce = std::max(maxForce, c.normal_force_N);
        finalSpeedUp = rig.a.getBodyOriginVelocity(s)[1];
        finalDeflection = c.deflection_m;
    });
    EXPECT_GT(maxForce, 500);  // it hit hard: about sqrt(2 g 0.1 m k) = 1400 N
    EXPECT_LT(maxError, 1e-6 * std::abs(initial));
    // Fell for 0.14 s, bounced, and is rising away at 0.25 s.
    EXPECT_GT(finalSpeedUp, 0.1);
    EXPECT_LT(finalDeflection, 0);
}

TEST(SegmentContactForce, DampedDropLosesEnergyMonotonically) {
    DropRig rig(makeContact(0.3, 200, true));
    const double initial = rig.calcEnergy(rig.initial);
    double previous = initial, maxRise = 0;
    simulate(rig.system, rig.initial, 0.4, 1e-3, 1e-8, [&](const State& s) {
        const double energy = rig.calcEnergy(s);
        maxRise = std::max(maxRise, energy - previous);
        previous = energy;
    });
    EXPECT_LT(maxRise, 1e-7 * std::abs(initial));
    EXPECT_LT(previous, initial - 0.1);  // the impact energy is m g 0.1 m = 1.96 J
}

// Verify the F.9 R factor on a segment pair: with R = 0.8 the bounce returns 80 % of the energy
// stored in the contact, so the ball leaves at about sqrt(0.8) of the elastic speed (gravity's
// work over the short compression is small). For a linear F(d), R below 2/3 would clip a1 at 0
// and return 2/3 (ATB card F.9), so R = 0.8 tests the area rule itself.
TEST(SegmentContactForce, RFactorReturnsItsShareOfTheImpactEnergy) {
    SegmentContact dissipative = makeContact(0);
    dissipative.unloading.r_factor = NamedFunction{"r", Function1D{}};
    dissipative.unloading.r_factor->function.constant = 0.8;
    double elasticSpeed = 0, dissipativeSpeed = 0;
    for (auto [spec, speed] :
         {std::pair{makeContact(0), &elasticSpeed}, std::pair{dissipative, &dissipativeSpeed}}) {
        DropRig rig(spec);
        simulate(rig.system, rig.initial, 0.25, 1e-3, 1e-8, [&](const State& s) {
            *speed =
                std::max(*speed, rig.a.getBodyOriginVelocity(s)[1]);  // upward after the bounce
        });
    }
    EXPECT_GT(elasticSpeed, 1.0);
    EXPECT_NEAR(dissipativeSpeed / elasticSpeed, std::sqrt(0.8), 0.01);
}

}  // namespace
}  // namespace atb::env
