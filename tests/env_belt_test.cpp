// The ATB F.8 belt: the reference-length rule, tension only under stretch, hand-computed span
// tensions and energy, equal and opposite forces, and energy conservation of a body hanging in
// an elastic belt.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "env/belt_force.h"
#include "env/function1d.h"
#include "model/input_error.h"

namespace atb::env {
namespace {

using atb::body::PathStation;
using SimTK::MobilizedBody;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

constexpr double kTight = 1e-12;

Function1D makeTable(std::vector<std::pair<double, double>> points) {
    Function1D f;
    f.kind = Function1D::Kind::Table;
    f.points = std::move(points);
    return f;
}

// A belt force table in N against strain: stiff from 0 to 5 %, stiffer beyond.
Function1D makeBeltTable() { return makeTable({{0, 0}, {0.05, 2000}, {0.3, 12000}}); }

Belt makeBelt(const Function1D& force, double slack_m) {
    Belt belt;
    belt.name = "test_belt";
    belt.force = {"belt_force", force};
    belt.slack_m = slack_m;
    return belt;
}

SimTK::Body::Rigid makeRigidBody(double mass_kg = 2.0) {
    const SimTK::Inertia I_com(0.02, 0.03, 0.04);
    return SimTK::Body::Rigid(SimTK::MassProperties(mass_kg, Vec3(0), I_com));
}

// A system of free bodies (no gravity unless asked). The bodies start where their mobilizers'
// default q put them (at their inboard frames), and that is the belt's initial configuration.
struct BeltRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    const BeltForce* belt = nullptr;

    // The handle refers to the body the matter subsystem owns.
    MobilizedBody::Free addBody(const Transform& X_GB) {
        return MobilizedBody::Free(matter.Ground(), X_GB, makeRigidBody(), Transform());
    }

    // Fixes the reference span lengths from the initial configuration (ATB F.8), then adds the
    // belt with every point on its path; adding a force after realizeTopology() only asks for a
    // new topology realization. A spec without points gets fixed ones, one per station; n_B are
    // the normals of the points the belt may leave (none: every point kept).
    const BeltForce& addBelt(Belt spec, const std::vector<PathStation>& path,
                             std::vector<std::optional<Vec3>> n_B = {}) {
        State initial = system.realizeTopology();
        system.realize(initial, SimTK::Stage::Position);
        const std::vector<double> reference =
            calcBeltReferenceLengths(calcBeltSpanLengths(initial, path), spec.slack_m);
        if (spec.points.empty()) spec.points.resize(path.size());
        std::vector<std::size_t> stations(path.size());
        std::iota(stations.begin(), stations.end(), std::size_t{0});
        auto* impl = new BeltForce(forces, spec, path, {stations, reference}, std::move(n_B));
        SimTK::Force::Custom(forces, impl);  // the force subsystem owns impl
        system.realizeTopology();
        belt = impl;
        return *impl;
    }

    SimTK::Vector_<SpatialVec> calcBodyForces(const State& s) const {
        SimTK::Vector_<SpatialVec> bodyForces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
        SimTK::Vector_<Vec3> particleForces;
        SimTK::Vector mobilityForces(s.getNU(), 0.0);
        belt->calcForce(s, bodyForces, particleForces, mobilityForces);
        return bodyForces;
    }
};

// ---- the reference-length rule BB_k = (1 + SLACK/L) l_k ---------------------------------------

// Verify the rule on hand values: l = 0.3, 0.5, 0.2 m (L = 1 m), SLACK = 0.05 m, so every span
// grows by 5 %: BB = 0.315, 0.525, 0.21 m.
TEST(BeltReferenceLengths, HandValues) {
    const std::vector<double> bb = calcBeltReferenceLengths({0.3, 0.5, 0.2}, 0.05);
    ASSERT_EQ(bb.size(), 3u);
    EXPECT_NEAR(bb[0], 0.315, kTight);
    EXPECT_NEAR(bb[1], 0.525, kTight);
    EXPECT_NEAR(bb[2], 0.21, kTight);
}

// Verify a negative slack is a pre-stretch: SLACK = -0.02 m on L = 1 m gives BB = 0.98 l and the
// same initial strain in every span, l/BB - 1 = 1/0.98 - 1 = -SLACK/(L + SLACK) = 0.0204082.
TEST(BeltReferenceLengths, NegativeSlackIsPreStretch) {
    const std::vector<double> l = {0.3, 0.5, 0.2};
    const std::vector<double> bb = calcBeltReferenceLengths(l, -0.02);
    for (std::size_t k = 0; k < l.size(); ++k) {
        EXPECT_NEAR(bb[k], 0.98 * l[k], kTight);
        EXPECT_NEAR(l[k] / bb[k] - 1, 0.02 / 0.98, kTight);
    }
}

// Verify the slack is shared in proportion to span length: the references add up to L + SLACK
// and each span gets the share l_k/L of the slack.
TEST(BeltReferenceLengths, SlackIsSharedInProportion) {
    const std::vector<double> l = {0.123, 0.456, 0.0789, 0.31};
    const double slack = 0.037;
    const double total = std::accumulate(l.begin(), l.end(), 0.0);
    const std::vector<double> bb = calcBeltReferenceLengths(l, slack);
    EXPECT_NEAR(std::accumulate(bb.begin(), bb.end(), 0.0), total + slack, kTight);
    for (std::size_t k = 0; k < l.size(); ++k)
        EXPECT_NEAR(bb[k] - l[k], slack * l[k] / total, kTight) << "span " << k;
}

TEST(BeltReferenceLengths, RejectsImpossibleInput) {
    EXPECT_THROW(calcBeltReferenceLengths({}, 0.0), InputError);
    EXPECT_THROW(calcBeltReferenceLengths({0.3, -0.1}, 0.0), InputError);
    EXPECT_THROW(calcBeltReferenceLengths({0.0, 0.0}, 0.0), InputError);
    EXPECT_THROW(calcBeltReferenceLengths({0.3, 0.2}, -0.5), InputError);  // SLACK = -L
    EXPECT_NO_THROW(calcBeltReferenceLengths({0.3, 0.2}, -0.49));
}

// ---- tension only under stretch ---------------------------------------------------------------

// A lap-belt-like rig: Ground anchors A = (-0.3, 0, 0) and B = (0.4, 0, 0), and one body point
// P, 2 cm below the origin of a free body whose origin starts at (0, -0.03, 0), so P starts at
// (0, -0.05, 0).
struct LapRig : BeltRig {
    const Vec3 p_G_A{-0.3, 0, 0};
    const Vec3 p_G_B{0.4, 0, 0};
    const Vec3 p_B_P{0, -0.02, 0};
    MobilizedBody::Free body;

    LapRig(const Function1D& force, double slack_m) : body(addBody(Transform(Vec3(0, -0.03, 0)))) {
        addBelt(makeBelt(force, slack_m),
                {{matter.Ground(), p_G_A}, {body, p_B_P}, {matter.Ground(), p_G_B}});
    }

    // The state with the body origin at p_G_O (no rotation), realized to Stage::Dynamics.
    State makeState(const Vec3& p_G_O) const {
        State s = system.getDefaultState();
        body.setQToFitTranslation(s, p_G_O - Vec3(0, -0.03, 0));
        system.realize(s, SimTK::Stage::Dynamics);
        return s;
    }
};

void expectAllForcesExactlyZero(const SimTK::Vector_<SpatialVec>& bodyForces) {
    for (int i = 0; i < bodyForces.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(bodyForces[i][0][k], 0.0) << "body " << i;
            EXPECT_EQ(bodyForces[i][1][k], 0.0) << "body " << i;
        }
}

// Verify a slack belt (SLACK = 5 cm, body in its initial place) carries and exerts exactly
// nothing, even with a force function that is 100 N at every strain.
TEST(BeltForce, SlackBeltExertsExactlyZero) {
    Function1D constant;
    constant.constant = 100;
    const LapRig rig(constant, 0.05);
    const State s = rig.makeState(Vec3(0, -0.03, 0));
    const BeltState state = rig.belt->calcBeltState(s);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_LT(state.span_strain[k], 0.0);
        EXPECT_EQ(state.span_tension_N[k], 0.0);
    }
    EXPECT_EQ(state.max_tension_N, 0.0);
    expectAllForcesExactlyZero(rig.calcBodyForces(s));
    EXPECT_EQ(rig.belt->calcPotentialEnergy(s), 0.0);
}

// Verify a belt at its reference length (SLACK = 0, initial place) exerts exactly zero: the
// strain is exactly 0 and the tension F(e) acts only for e > 0, whatever F(0) is. Moving the body
// down stretches both spans and the constant function's 100 N appears.
TEST(BeltForce, BeltAtReferenceLengthExertsZero) {
    Function1D constant;
    constant.constant = 100;
    const LapRig rig(constant, 0.0);
    const State s = rig.makeState(Vec3(0, -0.03, 0));
    const BeltState state = rig.belt->calcBeltState(s);
    EXPECT_EQ(state.span_strain, std::vector<double>({0.0, 0.0}));
    EXPECT_EQ(state.max_tension_N, 0.0);
    expectAllForcesExactlyZero(rig.calcBodyForces(s));

    const State stretched = rig.makeState(Vec3(0, -0.04, 0));
    EXPECT_EQ(rig.belt->calcBeltState(stretched).span_tension_N,
              std::vector<double>({100.0, 100.0}));
}

// ---- hand-computed tension --------------------------------------------------------------------

// The table's integral from 0 to e > 0, by hand: 20000 e^2 up to e = 0.05 (the triangle under
// F = 40000 e), then 50 N plus the trapezoid from 0.05 to e.
double integrateBeltTableByHand(double e) {
    if (e <= 0.05) return 20000 * e * e;
    const double f = 2000 + (e - 0.05) / 0.25 * 10000;
    return 50 + 0.5 * (2000 + f) * (e - 0.05);
}

// Verify the span strains, tensions, body force and energy for P moved to (0, -0.15, 0), with
// SLACK = 1 cm. Initial lengths: l1 = |P - A| = sqrt(0.09 + 0.0025) = 0.3041381 m,
// l2 = |B - P| = sqrt(0.16 + 0.0025) = 0.4031129 m, L = 0.7072510 m, so
// BB_k = (1 + 0.01/L) l_k = 0.3084384, 0.4088126 m. Now l1 = sqrt(0.09 + 0.0225) = 0.3354102 m
// and l2 = sqrt(0.16 + 0.0225) = 0.4272002 m: e1 = 0.087447, e2 = 0.044977, so
// T1 = 2000 + (e1 - 0.05)/0.25 * 10000 = 3497.9 N and T2 = e2/0.05 * 2000 = 1799.1 N.
TEST(BeltForce, HandComputedTwoSpanTension) {
    const LapRig rig(makeBeltTable(), 0.01);
    const double l1_0 = std::sqrt(0.09 + 0.0025), l2_0 = std::sqrt(0.16 + 0.0025);
    const double scale = 1 + 0.01 / (l1_0 + l2_0);
    const double bb1 = scale * l1_0, bb2 = scale * l2_0;
    EXPECT_NEAR(rig.belt->getInitialReferenceLengths()[0], bb1, kTight);
    EXPECT_NEAR(rig.belt->getInitialReferenceLengths()[1], bb2, kTight);

    const State s = rig.makeState(Vec3(0, -0.13, 0));  // P at (0, -0.15, 0)
    const double l1 = std::sqrt(0.09 + 0.0225), l2 = std::sqrt(0.16 + 0.0225);
    const double e1 = l1 / bb1 - 1, e2 = l2 / bb2 - 1;
    const double t1 = 2000 + (e1 - 0.05) / 0.25 * 10000, t2 = e2 / 0.05 * 2000;
    const BeltState state = rig.belt->calcBeltState(s);
    EXPECT_NEAR(state.span_strain[0], e1, kTight);
    EXPECT_NEAR(state.span_strain[1], e2, kTight);
    EXPECT_NEAR(state.span_tension_N[0], t1, 1e-8);
    EXPECT_NEAR(state.span_tension_N[1], t2, 1e-8);
    EXPECT_NEAR(t1, 3497.9, 0.1);  // the rounded hand values above
    EXPECT_NEAR(t2, 1799.1, 0.1);
    EXPECT_EQ(state.max_tension_N, state.span_tension_N[0]);

    // Both spans pull P towards their anchors; the moment about the body origin is r_OP x F.
    const Vec3 p_G_P(0, -0.15, 0);
    const Vec3 f_G = t1 * (rig.p_G_A - p_G_P) / l1 + t2 * (rig.p_G_B - p_G_P) / l2;
    const SpatialVec F_body = rig.calcBodyForces(s)[rig.body.getMobilizedBodyIndex()];
    EXPECT_LT((F_body[1] - f_G).norm(), 1e-8);
    EXPECT_LT((F_body[0] - rig.p_B_P % f_G).norm(), 1e-8);

    // Energy: BB_k times the integral of F from 0 to e_k.
    const double energy = bb1 * integrateBeltTableByHand(e1) + bb2 * integrateBeltTableByHand(e2);
    EXPECT_NEAR(rig.belt->calcPotentialEnergy(s), energy, 1e-9);
}

// Verify the force on the body is minus the gradient of the belt energy (central differences
// of the energy over the body's translation), so calcPotentialEnergy is the force's potential.
TEST(BeltForce, ForceIsMinusEnergyGradient) {
    const LapRig rig(makeBeltTable(), -0.005);
    const Vec3 p_G_O(0.03, -0.09, 0.02);
    const Vec3 f_G = rig.calcBodyForces(rig.makeState(p_G_O))[rig.body.getMobilizedBodyIndex()][1];
    constexpr double h = 1e-7;
    for (int k = 0; k < 3; ++k) {
        Vec3 step(0);
        step[k] = h;
        const double dE = rig.belt->calcPotentialEnergy(rig.makeState(p_G_O + step)) -
                          rig.belt->calcPotentialEnergy(rig.makeState(p_G_O - step));
        EXPECT_NEAR(-dE / (2 * h), f_G[k], 1e-5 * f_G.norm()) << "axis " << k;
    }
}

// ---- equal and opposite -----------------------------------------------------------------------

// Verify the belt is internal to the system: over every body, Ground included, the forces and
// the moments about the Ground origin add up to zero. The belt runs from a Ground anchor over two
// points on body a (a span within one body, skipped), then over bodies b and c to a second Ground
// anchor, pre-stretched so every span pulls.
TEST(BeltForce, ForcesAreEqualAndOpposite) {
    BeltRig rig;
    using SimTK::Rotation;
    const MobilizedBody a =
        rig.addBody(Transform(Rotation(0.3, SimTK::ZAxis), Vec3(0.1, -0.2, 0.05)));
    const MobilizedBody b =
        rig.addBody(Transform(Rotation(-0.7, SimTK::XAxis), Vec3(0.35, -0.25, -0.1)));
    const MobilizedBody c =
        rig.addBody(Transform(Rotation(1.1, SimTK::YAxis), Vec3(0.6, -0.15, 0.08)));
    const MobilizedBody& ground = rig.matter.Ground();
    const std::vector<PathStation> path = {
        {ground, Vec3(-0.1, 0, 0)}, {a, Vec3(0.02, 0.01, 0)},  {a, Vec3(-0.01, 0.03, 0.02)},
        {b, Vec3(0, -0.02, 0.01)},  {c, Vec3(0.03, 0, -0.02)}, {ground, Vec3(0.8, 0.05, 0)}};
    rig.addBelt(makeBelt(makeBeltTable(), -0.02), path);
    State s = rig.system.getDefaultState();
    rig.system.realize(s, SimTK::Stage::Dynamics);
    const BeltState state = rig.belt->calcBeltState(s);
    for (std::size_t k = 0; k < state.span_tension_N.size(); ++k)
        EXPECT_GT(state.span_tension_N[k], 100.0) << "span " << k;

    const SimTK::Vector_<SpatialVec> bodyForces = rig.calcBodyForces(s);
    Vec3 force(0), moment(0);
    for (SimTK::MobilizedBodyIndex i(0); i < rig.matter.getNumBodies(); ++i) {
        const MobilizedBody& mb = rig.matter.getMobilizedBody(i);
        force += bodyForces[i][1];
        // bodyForces hold the moment about the body origin; shift it to the Ground origin.
        moment += bodyForces[i][0] + mb.getBodyOriginLocation(s) % bodyForces[i][1];
    }
    EXPECT_LT(force.norm(), 1e-9);
    EXPECT_LT(moment.norm(), 1e-9);
}

// ---- energy conservation ----------------------------------------------------------------------

// Verify a 2 kg body hanging under gravity in an elastic belt (Ground anchor, two points on the
// body, Ground anchor) keeps KE + PE_gravity + belt energy constant to 1e-6 of the peak kinetic
// energy while it bounces, swings and spins, with spans going slack and taut again (measured
// drift: about 4e-9 J against a peak kinetic energy of 2.4 J).
TEST(BeltForce, ConservesEnergyOfMassOnElasticBelt) {
    BeltRig rig;
    SimTK::Force::Gravity(rig.forces, rig.matter, Vec3(0, -9.81, 0));
    const MobilizedBody::Free body = rig.addBody(Transform(Vec3(0, -0.1, 0)));
    const MobilizedBody& ground = rig.matter.Ground();
    rig.addBelt(makeBelt(makeTable({{0, 0}, {0.02, 300}, {0.2, 6000}}), -0.002),
                {{ground, Vec3(-0.3, 0, 0)},
                 {body, Vec3(-0.05, 0.02, 0.01)},
                 {body, Vec3(0.06, 0.015, -0.01)},
                 {ground, Vec3(0.3, 0, 0)}});
    State s0 = rig.system.getDefaultState();
    body.setUToFitVelocity(s0, SpatialVec(Vec3(0.5, -0.3, 1.0), Vec3(0.2, 1.5, 0.3)));
    rig.system.realize(s0, SimTK::Stage::Dynamics);
    const double e0 = rig.system.calcEnergy(s0);

    SimTK::RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-10);
    SimTK::TimeStepper ts(rig.system, integ);
    ts.initialize(s0);
    double peakKinetic = 0, worstDrift = 0, peakBeltEnergy = 0;
    bool wentSlack = false;
    for (int k = 1; k <= 500; ++k) {
        ts.stepTo(0.002 * k);
        const State& s = integ.getState();
        rig.system.realize(s, SimTK::Stage::Dynamics);
        peakKinetic = std::max(peakKinetic, rig.system.calcKineticEnergy(s));
        peakBeltEnergy = std::max(peakBeltEnergy, rig.belt->calcPotentialEnergy(s));
        worstDrift = std::max(worstDrift, std::abs(rig.system.calcEnergy(s) - e0));
        const BeltState state = rig.belt->calcBeltState(s);
        wentSlack =
            wentSlack || state.span_tension_N.front() == 0 || state.span_tension_N.back() == 0;
    }
    EXPECT_LT(worstDrift, 1e-6 * peakKinetic);
    EXPECT_GT(peakBeltEnergy, 0.5);  // the belt stored real energy, so the check has teeth
    EXPECT_TRUE(wentSlack);          // an end span went slack (the span within the body never does)
}

// A 2 kg mass on a vertical slider hanging from a 0.5 m belt span (BB = 0.5 m, F = 20000 N per
// unit strain) under gravity, dropped at the reference length at 2 m/s: it bounces, flying free
// while the span is slack (strain < 0), when the energy E = kinetic + gravity is constant. Returns
// E of each free flight, in order, and the largest strain of the first bounce.
struct Bounces {
    std::vector<double> free_flight_energy_J;
    double first_max_strain = 0;
};

Bounces bounceOnBelt(const Unloading& unloading) {
    BeltRig rig;
    SimTK::Force::Gravity(rig.forces, rig.matter, Vec3(0, -9.81, 0));
    const Transform X_y(SimTK::Rotation(SimTK::Pi / 2, SimTK::ZAxis), Vec3(0, -0.5, 0));
    const MobilizedBody::Slider body(rig.matter.Ground(), X_y, makeRigidBody(2.0),
                                     Transform(X_y.R()));  // slides along Ground y
    Belt spec = makeBelt(makeTable({{0, 0}, {1, 20000}}), 0);
    spec.unloading = unloading;
    rig.addBelt(spec, {{rig.matter.Ground(), Vec3(0)}, {body, Vec3(0)}});
    State s0 = rig.system.getDefaultState();
    body.setOneU(s0, 0, -2.0);
    SimTK::RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-8);
    integ.setMaximumStepSize(1e-4);
    SimTK::TimeStepper ts(rig.system, integ);
    ts.initialize(s0);
    Bounces b;
    bool flying = false, firstBounce = true;
    for (int k = 1; k <= 20000; ++k) {
        ts.stepTo(1e-4 * k);
        const State& s = integ.getState();
        rig.system.realize(s, SimTK::Stage::Dynamics);
        const double strain = rig.belt->calcBeltState(s).span_strain.front();
        if (firstBounce) b.first_max_strain = std::max(b.first_max_strain, strain);
        if (strain < 0 && !flying) b.free_flight_energy_J.push_back(rig.system.calcEnergy(s));
        if (strain < 0) firstBounce = false;
        flying = strain < 0;
    }
    return b;
}

Unloading makeUnloading(double r, double g) {
    Unloading u;
    u.r_factor = NamedFunction{"", makeTable({{0, r}, {1, r}})};
    u.permanent_set = NamedFunction{"", makeTable({{0, g}, {1, g}})};
    return u;
}

// Verify R = 1 returns all the loading work, bounce after bounce (elastic, energy conserved).
TEST(BeltForce, BounceWithROfOneConservesEnergy) {
    const Bounces b = bounceOnBelt(makeUnloading(1, 0.2));
    ASSERT_GE(b.free_flight_energy_J.size(), 3u);
    for (double e : b.free_flight_energy_J) EXPECT_NEAR(e, b.free_flight_energy_J.front(), 1e-5);
}

// Verify R = 0.6, G = 0.2 (no clipping: R is within [0.533, 0.8] for a linear F) loses
// (1 - R) of the first loading work BB k e_max^2 / 2, and loses energy on every later bounce.
TEST(BeltForce, BounceWithRBelowOneLosesEnergyEachCycle) {
    const Bounces elastic = bounceOnBelt(Unloading{});
    const Bounces b = bounceOnBelt(makeUnloading(0.6, 0.2));
    ASSERT_GE(b.free_flight_energy_J.size(), 3u);
    const double e0 = elastic.free_flight_energy_J.front();  // what the drop brought in
    const double loadingWork = 0.5 * 20000 * b.first_max_strain * b.first_max_strain * 0.5;
    EXPECT_NEAR(e0 - b.free_flight_energy_J[0], (1 - 0.6) * loadingWork, 0.01 * loadingWork);
    for (std::size_t i = 1; i < b.free_flight_energy_J.size(); ++i)
        EXPECT_LT(b.free_flight_energy_J[i], b.free_flight_energy_J[i - 1] - 1e-3)
            << "bounce " << i;
}

// ---- belt sliding through slip rings (F.8 [U], the project's rule) ---------------------------

double calcSum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// A 2 kg mass on a vertical slider (Ground y) hanging, under gravity, in a belt from Ground
// anchors at x = -0.3 and 0.5 m through a slip ring at the mass, pre-stretched by 1 cm, dropped at
// 1 m/s. Returns the largest growth of KE + PE_gravity + belt energy over 0.3 s, the largest
// change of the belt's material, how far material slid and the largest T_max/T_min - 1 once the
// spans are taut.
struct SlipRun {
    double energy_growth_J = 0;
    double energy_loss_J = 0;
    double material_change_m = 0;
    double largest_slip_m = 0;  // of the first span's material
    double worst_ratio = 0;
};

SlipRun runSlipRig(double mu) {
    BeltRig rig;
    SimTK::Force::Gravity(rig.forces, rig.matter, Vec3(0, -9.81, 0));
    const Transform X_y(SimTK::Rotation(SimTK::Pi / 2, SimTK::ZAxis), Vec3(0, -0.2, 0));
    const MobilizedBody::Slider body(rig.matter.Ground(), X_y, makeRigidBody(2.0),
                                     Transform(X_y.R()));
    Belt spec = makeBelt(makeTable({{0, 0}, {1, 20000}}), -0.01);
    spec.points.resize(3);
    spec.points[1].friction = NamedFunction{"", makeTable({{0, mu}, {1, mu}})};
    rig.addBelt(spec, {{rig.matter.Ground(), Vec3(-0.3, 0, 0)},
                       {body, Vec3(0)},
                       {rig.matter.Ground(), Vec3(0.5, 0, 0)}});
    State s0 = rig.system.getDefaultState();
    body.setOneU(s0, 0, -1.0);
    rig.system.realize(s0, SimTK::Stage::Dynamics);
    const double e0 = rig.system.calcEnergy(s0);
    const std::vector<double> reference0 = rig.belt->getReferenceLengths(s0);
    SimTK::RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-9);
    integ.setMaximumStepSize(1e-4);
    SimTK::TimeStepper ts(rig.system, integ);
    ts.initialize(s0);
    SlipRun run;
    for (int k = 1; k <= 3000; ++k) {
        ts.stepTo(1e-4 * k);
        const State& s = integ.getState();
        rig.system.realize(s, SimTK::Stage::Dynamics);
        const double e = rig.system.calcEnergy(s);
        run.energy_growth_J = std::max(run.energy_growth_J, e - e0);
        run.energy_loss_J = std::max(run.energy_loss_J, e0 - e);
        const std::vector<double>& reference = rig.belt->getReferenceLengths(s);
        run.material_change_m =
            std::max(run.material_change_m, std::abs(calcSum(reference) - calcSum(reference0)));
        run.largest_slip_m = std::max(run.largest_slip_m, std::abs(reference[0] - reference0[0]));
        const std::vector<double> T = rig.belt->calcBeltState(s).span_tension_N;
        if (T[0] > 10 && T[1] > 10)
            run.worst_ratio = std::max(run.worst_ratio, std::max(T[0] / T[1], T[1] / T[0]) - 1);
    }
    return run;
}

// Verify the frictionless ring in a moving rig: about 2 mm of material slides, the belt's total
// is conserved, the two spans' tensions stay equal up to the once-per-step lag (measured: within
// 0.75 %), and the total energy never grows: slip at fixed geometry lowers the belt energy (equal
// strains are its minimum), so sliding can only dissipate (measured: 1.4e-4 J lost, no gain).
TEST(BeltSlip, FrictionlessRingConservesMaterialAndDoesNotGainEnergy) {
    const SlipRun run = runSlipRig(0);
    EXPECT_GT(run.largest_slip_m, 1e-3);
    EXPECT_LT(run.material_change_m, 1e-12);
    EXPECT_LT(run.worst_ratio, 0.02);
    EXPECT_LT(run.energy_growth_J, 1e-6);
}

// Verify a ring with mu = 0.5 holds unequal tensions up to its friction limit (the V turns the
// belt through about 56 degrees at the start; with the belt's bisector as the ring's normal the
// limit |T1 - T2| sin a <= mu (T1 + T2) cos a, a = (180 - 56)/2 deg the half-angle between the
// spans, allows T_max/T_min = (1 + mu cot a)/(1 - mu cot a) = 1.72), slides as far, conserves
// material and never gains energy.
TEST(BeltSlip, FrictionRingHoldsUnequalTensionsWithoutGainingEnergy) {
    const SlipRun run = runSlipRig(0.5);
    EXPECT_GT(run.largest_slip_m, 1e-3);
    EXPECT_LT(run.material_change_m, 1e-12);
    EXPECT_GT(run.worst_ratio, 0.5);
    EXPECT_LT(run.worst_ratio, 0.75);
    EXPECT_GT(run.energy_loss_J, 0.01);
    EXPECT_LT(run.energy_growth_J, 1e-6);
}

// Verify the constructor refuses a path and references that do not fit, and a pushing force.
TEST(BeltForce, RejectsInconsistentConstruction) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    const SimTK::GeneralForceSubsystem forces(system);
    const std::vector<PathStation> path = {{matter.Ground(), Vec3(0)},
                                           {matter.Ground(), Vec3(1, 0, 0)}};
    Belt belt = makeBelt(makeBeltTable(), 0);
    belt.points.resize(2);
    EXPECT_THROW(BeltForce(forces, belt, path, {1.0, 1.0}), InputError);
    EXPECT_THROW(BeltForce(forces, belt, {path[0]}, {}), InputError);
    EXPECT_THROW(BeltForce(forces, belt, path, {0.0}), InputError);
    Belt pushing = makeBelt(makeTable({{0, 0}, {0.1, -5}}), 0);
    pushing.points.resize(2);
    EXPECT_THROW(BeltForce(forces, pushing, path, {1.0}), InputError);
    Belt threePoints = belt;
    threePoints.points.resize(3);
    EXPECT_THROW(BeltForce(forces, threePoints, path, {1.0}), InputError);  // 3 points, 2 stations
    EXPECT_NO_THROW(BeltForce(forces, belt, path, {1.0}));
    const std::vector<std::optional<Vec3>> endNormal{Vec3(0, 0, 1), std::nullopt};
    EXPECT_THROW(BeltForce(forces, belt, path, {{0, 1}, {1.0}}, endNormal), InputError);
    EXPECT_THROW(BeltForce(forces, belt, path, {{1, 0}, {1.0}}, {}), InputError);
    EXPECT_THROW(BeltForce(forces, belt, path, {{0, 0, 1}, {1.0, 1.0}}, {}), InputError);
}

// A belt from Ground anchors at x = -1 and 1 m over a point on a body that slides along Ground z,
// starting at z = 0.2 m: the belt wraps on the point (normal up) and pulls it down. Pre-stretched
// by 1 cm, the two spans of sqrt(1.04) m each have BB = sqrt(1.04) - 0.005 m.
struct DomeRig {
    BeltRig rig;
    MobilizedBody::Slider body;
    DomeRig()
        : body(rig.matter.Ground(), Transform(kXToZ, Vec3(0, 0, 0.2)), makeRigidBody(),
               Transform(kXToZ)) {
        rig.addBelt(makeBelt(makeTable({{0, 0}, {1, 20000}}), -0.01),
                    {{rig.matter.Ground(), Vec3(-1, 0, 0)},
                     {body, Vec3(0)},
                     {rig.matter.Ground(), Vec3(1, 0, 0)}},
                    {std::nullopt, Vec3(0, 0, 1), std::nullopt});
    }
    // The State one step on with the body at height z: the path the belt update chose there.
    State stepTo(State s, double z) const {
        body.setOneQ(s, 0, z - 0.2);
        rig.system.realize(s, SimTK::Stage::Position);
        s.autoUpdateDiscreteVariables();
        rig.system.realize(s, SimTK::Stage::Position);
        return s;
    }
    static inline const SimTK::Rotation kXToZ{-SimTK::Pi / 2, SimTK::YAxis};
};

// Verify the belt leaves the point when the body drops below the anchors' line (z = -0.2 m): one
// span from anchor to anchor with all the material (2 sqrt(1.04) - 0.01 = 2.0196 m > 2 m, so the
// belt is slack and pulls nothing), and comes back on it when it rises again, the material split
// by the spans' lengths, so the tension is the initial one again (symmetric geometry).
TEST(BeltPath, PointLeavesTheBeltAndComesBack) {
    DomeRig dome;
    const State s0 = dome.rig.system.getDefaultState();
    dome.rig.system.realize(s0, SimTK::Stage::Position);
    const double bb = std::sqrt(1.04) - 0.005;
    EXPECT_EQ(dome.rig.belt->getPath(s0).stations, (std::vector<std::size_t>{0, 1, 2}));
    const double t0 = dome.rig.belt->calcBeltState(s0).span_tension_N[0];
    EXPECT_GT(t0, 0.0);

    const State below = dome.stepTo(s0, -0.2);
    const BeltPath& off = dome.rig.belt->getPath(below);
    EXPECT_EQ(off.stations, (std::vector<std::size_t>{0, 2}));
    ASSERT_EQ(off.reference_m.size(), 1u);
    EXPECT_NEAR(off.reference_m[0], 2 * bb, kTight);
    EXPECT_EQ(dome.rig.belt->calcBeltState(below).max_tension_N, 0.0);
    expectAllForcesExactlyZero(dome.rig.calcBodyForces(below));

    const State back = dome.stepTo(below, 0.2);
    const BeltPath& on = dome.rig.belt->getPath(back);
    EXPECT_EQ(on.stations, (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_NEAR(on.reference_m[0], bb, kTight);
    EXPECT_NEAR(on.reference_m[1], bb, kTight);
    EXPECT_NEAR(dome.rig.belt->calcBeltState(back).span_tension_N[0], t0, 1e-8);
}

// Verify a body that leaves the belt and rejoins it never gains energy: thrown down at 6 m/s from
// z = 0.2 m against a 50 m/s^2 field pulling it up (+z), it passes the anchors' line, leaves the
// belt, turns, rises through the line and is caught again; with no sliding the material is
// conserved throughout.
TEST(BeltPath, LeavingThePathConservesMaterialAndDoesNotGainEnergy) {
    DomeRig dome;
    SimTK::Force::Gravity(dome.rig.forces, dome.rig.matter, Vec3(0, 0, 50));
    dome.rig.system.realizeTopology();
    State s0 = dome.rig.system.getDefaultState();
    dome.body.setOneU(s0, 0, -6.0);
    dome.rig.system.realize(s0, SimTK::Stage::Dynamics);
    const double e0 = dome.rig.system.calcEnergy(s0);
    const double material0 = calcSum(dome.rig.belt->getReferenceLengths(s0));
    SimTK::RungeKuttaMersonIntegrator integ(dome.rig.system);
    integ.setAccuracy(1e-9);
    integ.setMaximumStepSize(1e-4);
    SimTK::TimeStepper ts(dome.rig.system, integ);
    ts.initialize(s0);
    double growth = 0, materialChange = 0;
    bool left = false, returned = false;
    for (int k = 1; k <= 3000; ++k) {
        ts.stepTo(1e-4 * k);
        const State& s = integ.getState();
        dome.rig.system.realize(s, SimTK::Stage::Dynamics);
        growth = std::max(growth, dome.rig.system.calcEnergy(s) - e0);
        const std::size_t n = dome.rig.belt->getPath(s).stations.size();
        left = left || n == 2;
        returned = returned || (left && n == 3);
        materialChange = std::max(
            materialChange, std::abs(calcSum(dome.rig.belt->getReferenceLengths(s)) - material0));
    }
    EXPECT_TRUE(left);
    EXPECT_TRUE(returned);
    EXPECT_LT(materialChange, 1e-12);
    EXPECT_LT(growth, 1e-6);
}

}  // namespace
}  // namespace atb::env
