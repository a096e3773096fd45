// The rule for which belt points the belt lies on (env/belt_path.h): the wrap test, the choice of
// stations, and the conservation of belt material when the path changes.

#include <gtest/gtest.h>

#include <numeric>

#include "env/belt_path.h"

namespace atb::env {
namespace {

using SimTK::Vec3;

constexpr double kTight = 1e-14;
const Vec3 kUp(0, 0, 1);

double calcSum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// Verify the wrap test by hand: with the normal up, neighbours below the point's tangent plane
// press it into the surface (wrapped), neighbours above lift the belt off it, a belt bending
// sideways in the tangent plane does not wrap, and a neighbour at the point itself counts as
// wrapped.
TEST(BeltWrap, HandCases) {
    EXPECT_TRUE(isBeltWrapped(Vec3(-1, 0, -0.1), Vec3(0), kUp, Vec3(1, 0, -0.1)));
    EXPECT_FALSE(isBeltWrapped(Vec3(-1, 0, 0.1), Vec3(0), kUp, Vec3(1, 0, 0.1)));
    EXPECT_FALSE(isBeltWrapped(Vec3(-1, 0.5, 0), Vec3(0), kUp, Vec3(1, 0.5, 0)));
    // One neighbour below, one above: n . (u1 + u2) = -0.6/|.| + 0.2/|.| < 0, wrapped.
    EXPECT_TRUE(isBeltWrapped(Vec3(-1, 0, -0.6), Vec3(0), kUp, Vec3(1, 0, 0.2)));
    EXPECT_TRUE(isBeltWrapped(Vec3(0), Vec3(0), kUp, Vec3(1, 0, 1)));
}

// Five points across a dome: anchors at x = -2, 2 (z = 0), points at x = -1, 0, 1 with the
// normal up. The middle one sits at z = 0.2 below the line from its neighbours at z = 0.5, so the
// belt leaves it; the outer two carry the belt down to the anchors and stay. The middle point
// comes back when it rises above that line, and a point without a normal is always kept.
struct Dome {
    std::vector<Vec3> p_G{Vec3(-2, 0, 0), Vec3(-1, 0, 0.5), Vec3(0, 0, 0.2), Vec3(1, 0, 0.5),
                          Vec3(2, 0, 0)};
    std::vector<std::optional<Vec3>> n_G{std::nullopt, kUp, kUp, kUp, std::nullopt};
    const std::vector<std::size_t> all{0, 1, 2, 3, 4};
};

TEST(BeltStations, DropsThePointTheBeltNoLongerWraps) {
    const Dome dome;
    EXPECT_EQ(calcWrappedStations(dome.all, dome.p_G, dome.n_G),
              (std::vector<std::size_t>{0, 1, 3, 4}));
}

TEST(BeltStations, PointComesBackWhenTheBeltWrapsItAgain) {
    Dome dome;
    dome.p_G[2][2] = 0.8;
    EXPECT_EQ(calcWrappedStations({0, 1, 3, 4}, dome.p_G, dome.n_G), dome.all);
    dome.p_G[2][2] = 0.4;  // still below the line z = 0.5 from its neighbours: stays off
    EXPECT_EQ(calcWrappedStations({0, 1, 3, 4}, dome.p_G, dome.n_G),
              (std::vector<std::size_t>{0, 1, 3, 4}));
}

TEST(BeltStations, KeptPointStays) {
    Dome dome;
    dome.n_G[2].reset();
    EXPECT_EQ(calcWrappedStations(dome.all, dome.p_G, dome.n_G), dome.all);
}

// Collinear points at x = 0, 1, 3, 6: pieces of length 1, 2, 3.
const std::vector<Vec3> kLine{Vec3(0), Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(6, 0, 0)};

// Verify merging adds the two spans' material: spans 1.1, 2.2, 3.3 without point 1 become
// 3.3, 3.3, the first from old spans 0 and 1.
TEST(BeltPathChange, MergeAddsMaterial) {
    const BeltPathChange c = calcBeltPathChange({{0, 1, 2, 3}, {1.1, 2.2, 3.3}}, {0, 2, 3}, kLine);
    EXPECT_EQ(c.path.stations, (std::vector<std::size_t>{0, 2, 3}));
    ASSERT_EQ(c.path.reference_m.size(), 2u);
    EXPECT_NEAR(c.path.reference_m[0], 3.3, kTight);
    EXPECT_NEAR(c.path.reference_m[1], 3.3, kTight);
    EXPECT_EQ(c.sources, (std::vector<std::vector<std::size_t>>{{0, 1}, {2}}));
}

// Verify splitting shares the material in proportion to the new spans' lengths (1 : 2), so both
// halves have the same strain: 3.0 over pieces 1 and 2 gives 1.0 and 2.0.
TEST(BeltPathChange, SplitSharesByLength) {
    const BeltPathChange c = calcBeltPathChange({{0, 2, 3}, {3.0, 3.3}}, {0, 1, 2, 3}, kLine);
    ASSERT_EQ(c.path.reference_m.size(), 3u);
    EXPECT_NEAR(c.path.reference_m[0], 1.0, kTight);
    EXPECT_NEAR(c.path.reference_m[1], 2.0, kTight);
    EXPECT_NEAR(c.path.reference_m[2], 3.3, kTight);
    EXPECT_EQ(c.sources, (std::vector<std::vector<std::size_t>>{{0}, {0}, {1}}));
}

// Verify one point leaving while the next comes back: old spans 1.1 (piece 0) and 5.5 (pieces 1
// and 2, so 2.2 and 3.3) become 1.1 + 2.2 = 3.3 and 3.3; the total is conserved.
TEST(BeltPathChange, SwapConservesTheTotal) {
    const BeltPath old{{0, 1, 3}, {1.1, 5.5}};
    const BeltPathChange c = calcBeltPathChange(old, {0, 2, 3}, kLine);
    ASSERT_EQ(c.path.reference_m.size(), 2u);
    EXPECT_NEAR(c.path.reference_m[0], 3.3, kTight);
    EXPECT_NEAR(c.path.reference_m[1], 3.3, kTight);
    EXPECT_NEAR(calcSum(c.path.reference_m), calcSum(old.reference_m), kTight);
    EXPECT_EQ(c.sources, (std::vector<std::vector<std::size_t>>{{0, 1}, {1}}));
}

// Verify a span whose pieces all have zero length shares its material equally.
TEST(BeltPathChange, ZeroLengthPiecesShareEqually) {
    const std::vector<Vec3> p_G{Vec3(0), Vec3(0), Vec3(0)};
    const BeltPathChange c = calcBeltPathChange({{0, 2}, {0.4}}, {0, 1, 2}, p_G);
    ASSERT_EQ(c.path.reference_m.size(), 2u);
    EXPECT_NEAR(c.path.reference_m[0], 0.2, kTight);
    EXPECT_NEAR(c.path.reference_m[1], 0.2, kTight);
}

}  // namespace
}  // namespace atb::env
