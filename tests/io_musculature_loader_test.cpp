// Muscle files: plain numbers are in the file's declared units, mirroring maps the left side.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include "io/body_loader.h"
#include "io/musculature_loader.h"

namespace atb::io {
namespace {

const char* kMuscleFile = R"(
region: test
units: {length: in, force: lbf, time: ms}
side: right
defaults: {rectim: 200, clasp_knife_rate: 0.04}
muscles:
  - muscle: brachialis
    fscale: 100
    rest_length: 10
    origin: {segment: RUA, point: [0.39, 1.0, -2.68]}
    insertion: {segment: RLA, point: [0.39, 0.5, -7.15]}
)";

Musculature loadBoth() {
    const Body body = loadBodyFile(std::string(ATB_SOURCE_DIR) + "/bodies/gebod_50th_male.yaml");
    const YamlNode selection = YamlNode::parse("{}", "selection");
    MuscleFileSelection both;
    both.sides = {Side::Right, Side::Left};
    return loadMuscleFile(YamlNode::parse(kMuscleFile, "test.yaml"), body, both, selection);
}

// Verify bare numbers take the file's units: 10 in, 200 ms, 0.04 per ms, 100 lbf.
TEST(MusculatureLoader, PlainNumbersUseTheFileUnits) {
    const Musculature m = loadBoth();
    ASSERT_EQ(m.muscles.size(), 2u);
    const MuscleSpec& r = m.muscles[0];
    EXPECT_EQ(r.id, "brachialis_r");
    EXPECT_NEAR(*r.rest_length_m, 0.254, 1e-12);
    EXPECT_NEAR(r.motor_units.rectim_s, 0.2, 1e-12);
    EXPECT_NEAR(r.clasp_knife_rate_per_s, 40.0, 1e-9);
    EXPECT_NEAR(r.fscale_N, 100 * 4.4482216152605, 1e-9);
}

// Verify the left copy: y mirrored, right segments mapped to their left counterparts.
TEST(MusculatureLoader, MirrorsTheLeftSide) {
    const Musculature m = loadBoth();
    const MuscleSpec& l = m.muscles[1];
    EXPECT_EQ(l.id, "brachialis_l");
    EXPECT_EQ(l.path.front().segment, "LUA");
    EXPECT_EQ(l.path.back().segment, "LLA");
    EXPECT_NEAR(l.path.front().p_S_m[1], -1.0 * 0.0254, 1e-12);
    EXPECT_NEAR(l.path.front().p_S_m[0], m.muscles[0].path.front().p_S_m[0], 1e-15);
}

}  // namespace
}  // namespace atb::io
