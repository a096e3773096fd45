// The muscle parameter fscale_factor: a multiplier on FSCALE that layers like the others
// (all < groups < muscles) and is folded into FSCALE, so a resolved file reads back the same.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <string>

#include "io/experiment_loader.h"
#include "io/experiment_writer.h"
#include "io/yaml_node.h"
#include "model/input_error.h"

namespace atb {
namespace {

const std::string kElbow = std::string(ATB_SOURCE_DIR) + "/experiments/elbow_isometric.yaml";

double getFscale(const Experiment& e, const std::string& id) {
    for (const MuscleSpec& m : e.musculature.muscles)
        if (m.id == id) return m.fscale_N;
    ADD_FAILURE() << "no muscle " << id;
    return 0;
}

TEST(FscaleFactor, ScalesFscaleWithTheMuscleLayerWinning) {
    const Experiment published = io::loadExperimentFile(kElbow);
    const Experiment scaled = io::loadExperimentFile(
        kElbow, {"muscle_parameters.all.fscale_factor=1.5",
                 "muscle_parameters.muscles.brachialis_r.fscale_factor=0.5"});
    EXPECT_DOUBLE_EQ(getFscale(scaled, "brachialis_r"), 0.5 * getFscale(published, "brachialis_r"));
    EXPECT_DOUBLE_EQ(getFscale(scaled, "brachioradialis_r"),
                     1.5 * getFscale(published, "brachioradialis_r"));
    for (const MuscleSpec& m : scaled.musculature.muscles) EXPECT_EQ(m.fscale_factor, 1);
    const Experiment reloaded =
        io::loadExperiment(io::YamlNode::parse(io::writeResolvedExperiment(scaled), "resolved"));
    EXPECT_DOUBLE_EQ(getFscale(reloaded, "brachialis_r"), getFscale(scaled, "brachialis_r"));
}

TEST(FscaleFactor, NegativeFactorIsAnError) {
    EXPECT_THROW(io::loadExperimentFile(kElbow, {"muscle_parameters.all.fscale_factor=-1"}),
                 InputError);
}

}  // namespace
}  // namespace atb
