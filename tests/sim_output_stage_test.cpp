// The stage the outputs need (OutputSampler::getRequiredStage): Stage::Acceleration only with a
// column of accelerations, otherwise Stage::Dynamics; every column below the accelerations reads
// a State realized to Stage::Dynamics (Simbody's stage checks throw on anything of a higher stage)
// as it reads the same State realized to Stage::Acceleration.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <string>
#include <vector>

#include "io/experiment_loader.h"
#include "sim/model_system.h"
#include "sim/output_sampler.h"

namespace atb::sim {
namespace {

using SimTK::Stage;

const std::string kExperiments = std::string(ATB_SOURCE_DIR) + "/experiments/";

Experiment load(const std::string& file) {
    return io::loadExperimentPlan(kExperiments + file, {}).main;
}

Stage findRequiredStage(const Experiment& e) {
    const ModelSystem model(e);
    return OutputSampler(model).getRequiredStage();
}

// Verify the elbow (muscles, a pin's muscle and passive torques, a segment angle, a sum of muscle
// forces) needs Stage::Dynamics, and each kind of acceleration column, or a sum of one, raises it
// to Stage::Acceleration.
TEST(OutputStage, AccelerationOnlyWithAColumnOfAccelerations) {
    const Experiment elbow = load("elbow_isometric.yaml");
    EXPECT_EQ(findRequiredStage(elbow), Stage::Dynamics);
    std::vector<Experiment> variants(6, elbow);
    variants[0].segment_outputs = {"RLA"};  // segment.RLA.ax|ay|az
    variants[1].point_outputs = {{"wrist", "RLA", {0.25, 0, 0}}};
    variants[2].accelerometers = {{"wrist", "RLA", {0.25, 0, 0}, true, "RLA"}};
    variants[3].angular_outputs = {{"RLA"}};  // angular.RLA.vehicle.alx|aly|alz
    variants[4].joint_loads = {{"RE"}};       // reactions of the locked elbow
    variants[5].joint_loads = {{"RE"}};
    variants[5].sums = {
        {"load_and_force", {"joint_load.RE.vehicle.fz", "muscle.brachialis_r.force"}}};
    for (std::size_t i = 0; i < variants.size(); ++i)
        EXPECT_EQ(findRequiredStage(variants[i]), Stage::Acceleration) << "variant " << i;
}

// Verify every column of the 2 g body below the accelerations (34 muscles and their groups,
// joint angles and passive torques, plane contacts with friction, the lap belt, energies, the
// neck's muscle moments, a segment angle, a sum of a contact and a belt column) reads the same
// from a moving State realized to Stage::Dynamics as from it realized to Stage::Acceleration.
TEST(OutputStage, EveryColumnBelowTheAccelerationsReadsAStateAtDynamics) {
    Experiment e = load("lateral_2gy.yaml");
    e.segment_outputs.clear();  // segment accelerations
    e.muscle_moment_joints = {"NP"};
    e.segment_angles = {{"ut_h_deg", "UT", "H", 2, false}};
    e.sums = {{"seat_and_belt", {"contact.seat_cushion.LT.force", "belt.lap_belt.max_force"}}};
    const ModelSystem model(e);
    const OutputSampler sampler(model);
    ASSERT_EQ(sampler.getRequiredStage(), Stage::Dynamics);
    SimTK::State s = model.makeInitialState();
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = 0.1 * (i % 3 - 1);  // rate-dependent forces
    model.getSystem().realize(s, Stage::Dynamics);
    const std::vector<double> atDynamics = sampler.sample(s);
    model.getSystem().realize(s, Stage::Acceleration);
    EXPECT_EQ(sampler.sample(s), atDynamics);
}

}  // namespace
}  // namespace atb::sim
