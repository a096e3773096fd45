// The seated whole body of experiments/lateral_2gy.yaml: it settles stably under gravity, keeps
// its energy when every element is elastic, loses it when dissipation is on, and the 2 g study
// runs both cases to the end with finite metrics.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <cmath>
#include <utility>

#include "io/experiment_loader.h"
#include "sim/comparisons.h"
#include "sim/model_system.h"
#include "sim/simulation.h"

namespace atb::sim {
namespace {

const std::string kLateral = std::string(ATB_SOURCE_DIR) + "/experiments/lateral_2gy.yaml";

// The seated body without muscles and without the pulse, gravity only.
Experiment loadSeatedPassiveBody(const std::string& duration) {
    return io::loadExperimentPlan(kLateral,
                                  {"musculature=[]", "simulation.duration=" + duration,
                                   "environment.functions.lateral_2g.table=[[0, 0], [1, 0]]"})
        .main;
}

// Every element elastic: no joint damping, ED = 1, no contact damping or friction.
void makeElastic(Experiment& e) {
    for (Joint& j : e.body.joints) {
        j.damping = JointDamping{};
        j.flexure.energy_dissipation = 1;
        j.torsion.energy_dissipation = 1;
    }
    for (PlaneContact& c : e.environment.contacts) {
        c.damping.reset();
        c.rate_factor.reset();
        c.friction.function = Function1D{};  // constant 0
    }
}

// Energy (KE + gravity + elastic potentials) at each output time, and the largest KE.
std::vector<double> runAndRecordEnergy(const Experiment& e, double accuracy, double interval,
                                       double& maxKinetic) {
    Experiment run = e;
    run.simulation.accuracy = accuracy;
    run.simulation.output_interval_s = interval;
    const ModelSystem model(run);
    const SimulationResult r = runSimulation(model);
    EXPECT_TRUE(r.completed) << r.error;
    const int ke = r.series.findColumn("energy.kinetic"),
              pe = r.series.findColumn("energy.potential");
    std::vector<double> energy;
    maxKinetic = 0;
    for (const std::vector<double>& row : r.series.rows) {
        energy.push_back(row[ke] + row[pe]);
        maxKinetic = std::max(maxKinetic, row[ke]);
    }
    return energy;
}

// Verify the seated body settles under 1 g: after 0.5 s the pelvis has moved less than 3 cm, the
// seat pan carries it, and the mechanical energy never rose above its start.
TEST(WholeBody, SettlesStablyInTheSeat) {
    const Experiment e = loadSeatedPassiveBody("0.5 s");
    const ModelSystem model(e);
    const SimulationResult r = runSimulation(model);
    ASSERT_TRUE(r.completed) << r.error;
    const auto& first = r.series.rows.front();
    const auto& last = r.series.rows.back();
    double moved2 = 0;
    for (const char* axis : {"segment.LT.x", "segment.LT.y", "segment.LT.z"}) {
        const int c = r.series.findColumn(axis);
        moved2 += std::pow(last[c] - first[c], 2);
    }
    EXPECT_LT(std::sqrt(moved2), 0.03);
    EXPECT_GT(last[r.series.findColumn("contact.seat_cushion.LT.force")], 50.0);
    // The cushion's friction (mu = 2 at every deflection) stays within mu N.
    const int normal = r.series.findColumn("contact.seat_cushion.LT.force"),
              fx = r.series.findColumn("contact.seat_cushion.LT.friction.x");
    ASSERT_GE(fx, 0);
    for (const std::vector<double>& row : r.series.rows)
        EXPECT_LE(std::hypot(row[fx], row[fx + 1], row[fx + 2]), 2 * row[normal] + 1e-9)
            << "t = " << row[0];
    // At rest on the tilted cushion it is what holds the pelvis from sliding down it.
    EXPECT_GT(std::hypot(last[fx], last[fx + 1], last[fx + 2]), 10.0);
    const int ke = r.series.findColumn("energy.kinetic"),
              pe = r.series.findColumn("energy.potential");
    const double e0 = first[ke] + first[pe];
    const double weight = 78.72 * 9.80665;  // N; energies compared at the scale of 1 mm of drop
    for (const std::vector<double>& row : r.series.rows)
        EXPECT_LE(row[ke] + row[pe], e0 + 1e-3 * weight * 1e-3) << "t = " << row[0];
}

// Verify that with every element elastic (joints, contacts, belt; feet welded) the energy is
// conserved while the body drops into the seat and bounces.
TEST(WholeBody, ConservesEnergyWhenEveryElementIsElastic) {
    Experiment e = loadSeatedPassiveBody("0.15 s");
    makeElastic(e);
    double maxKinetic = 0;
    const std::vector<double> energy = runAndRecordEnergy(e, 1e-8, 0.005, maxKinetic);
    double maxDeviation = 0;
    for (double v : energy) maxDeviation = std::max(maxDeviation, std::abs(v - energy.front()));
    EXPECT_GT(maxKinetic, 0.5) << "the body must really move for the check to mean anything";
    EXPECT_LT(maxDeviation, 1e-4 * maxKinetic) << "energy drift in J";
}

// The thighs against each other and the forearms against the thighs (human.lin's F.3 table 3,
// 0-5 in up to 1580 lb), without friction.
void addElasticSegmentContacts(Experiment& e) {
    constexpr double kInch = 0.0254, kPound = 0.45359237 * 9.80665;
    SegmentContact c;
    c.force.name = "segment_fd";
    c.force.function.kind = Function1D::Kind::Table;
    for (const auto& [d_in, f_lb] : {std::pair{0.0, 0.0},
                                     {1.0, 470.0},
                                     {2.0, 890.0},
                                     {3.0, 1220.0},
                                     {4.0, 1470.0},
                                     {5.0, 1580.0}})
        c.force.function.points.emplace_back(d_in * kInch, f_lb * kPound);
    c.friction.name = "no_friction";
    for (const auto& [a, b] : {std::pair{"RUL", "LUL"}, {"RUL", "RLA"}, {"LUL", "LLA"}}) {
        c.segment = a;
        c.other_segment = b;
        e.environment.segment_contacts.push_back(c);
    }
}

// Verify body ellipsoids collide only when listed, and that listed elastic segment contacts keep
// the energy of the elastic body (their F(d) is part of the potential energy) while they carry
// load: under gravity the forearms settle on the thighs.
TEST(WholeBody, ConservesEnergyWithElasticSegmentContacts) {
    Experiment e = loadSeatedPassiveBody("0.15 s");
    makeElastic(e);
    EXPECT_EQ(ModelSystem(e).getSegmentContacts(), nullptr);
    addElasticSegmentContacts(e);
    e.simulation.accuracy = 1e-8;
    e.simulation.output_interval_s = 0.005;
    const ModelSystem model(e);
    ASSERT_NE(model.getSegmentContacts(), nullptr);
    EXPECT_EQ(model.getSegmentContacts()->getPairs().size(), 3u);
    const SimulationResult r = runSimulation(model);
    ASSERT_TRUE(r.completed) << r.error;
    const int ke = r.series.findColumn("energy.kinetic"),
              pe = r.series.findColumn("energy.potential");
    const int arm = r.series.findColumn("segment_contact.RUL.RLA.force");
    ASSERT_GE(arm, 0);
    ASSERT_GE(r.series.findColumn("segment_contact.RUL.LUL.deflection"), 0);
    double maxDeviation = 0, maxKinetic = 0, maxArmForce = 0;
    const double initial = r.series.rows.front()[ke] + r.series.rows.front()[pe];
    for (const std::vector<double>& row : r.series.rows) {
        maxDeviation = std::max(maxDeviation, std::abs(row[ke] + row[pe] - initial));
        maxKinetic = std::max(maxKinetic, row[ke]);
        maxArmForce = std::max(maxArmForce, row[arm]);
    }
    EXPECT_GT(maxArmForce, 20)
        << "the forearm must rest on the thigh for the check to mean anything";
    EXPECT_GT(maxKinetic, 0.5);
    EXPECT_LT(maxDeviation, 1e-4 * maxKinetic) << "energy drift in J";
}

// Verify the study's joint tree rooted at the welded right foot (joints up the right leg reversed,
// the left foot welded by a constraint) moves exactly like a free pelvis with both feet welded.
TEST(WholeBody, FootRootedTreeEqualsFreePelvisWithWeldedFeet) {
    // The two trees take different steps, which cross the outputs: at accuracy 1e-4 both are
    // 3e-3 N off a 1e-8 reference on the 1 N trapezius force at 1 ms and differ by 2e-4 N, the
    // comparison's size; at 1e-5 both are 2e-4 N off and agree well within it.
    const std::vector<std::string> shortRun{"simulation.duration=0.1 s", "simulation.accuracy=1e-5",
                                            "outputs.segments=[LT, UT, H]"};
    const Experiment footRooted = io::loadExperimentPlan(kLateral, shortRun).main;
    std::vector<std::string> freePelvis = shortRun;
    for (const char* o :
         {"body.base=LT", "body.base_joint=free", "environment.fixed_segments=[RF, LF]"})
        freePelvis.push_back(o);
    const Experiment pelvisRooted = io::loadExperimentPlan(kLateral, freePelvis).main;
    const SimulationResult a = runSimulation(ModelSystem(footRooted));
    const SimulationResult b = runSimulation(ModelSystem(pelvisRooted));
    ASSERT_TRUE(a.completed && b.completed);
    for (const char* column :
         {"segment.UT.roll_deg", "segment.H.y", "segment.LT.z", "muscle.trapezius_r.force"}) {
        const std::vector<double> x = a.series.getColumn(a.series.findColumn(column));
        const std::vector<double> y = b.series.getColumn(b.series.findColumn(column));
        ASSERT_EQ(x.size(), y.size());
        for (std::size_t i = 0; i < x.size(); ++i)
            EXPECT_NEAR(x[i], y[i], 1e-4 * (1 + std::abs(y[i]))) << column << " at row " << i;
    }
}

// Verify the 2 g study and its control run to the end, with finite metrics and comparisons.
TEST(WholeBody, LateralStudyRunsBothCasesWithFiniteMetrics) {
    const ExperimentPlan plan = io::loadExperimentPlan(kLateral);
    ASSERT_TRUE(plan.control.has_value());
    const SimulationResult main = runSimulation(ModelSystem(plan.main));
    const SimulationResult control = runSimulation(ModelSystem(*plan.control));
    ASSERT_TRUE(main.completed) << main.error;
    ASSERT_TRUE(control.completed) << control.error;
    EXPECT_EQ(plan.main.musculature.muscles.size(), 34u);
    EXPECT_TRUE(plan.control->musculature.muscles.empty());
    for (const SimulationResult* r : {&main, &control}) {
        ASSERT_EQ(r->metrics.size(), 11u);
        for (const MetricValue& m : r->metrics) EXPECT_TRUE(std::isfinite(m.value)) << m.name;
    }
    const std::vector<MetricValue> comparisons = evaluateComparisons(
        plan.comparisons, main.metrics, control.metrics, main.series, control.series);
    ASSERT_EQ(comparisons.size(), 3u);
    for (const MetricValue& c : comparisons) EXPECT_TRUE(std::isfinite(c.value)) << c.name;
}

}  // namespace
}  // namespace atb::sim
