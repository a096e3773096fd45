// lib/io/column_units.h: a column's unit from its name, the one table of the summary's metric
// units and the plots' axis labels.

#include <gtest/gtest.h>

#include "io/column_units.h"

namespace atb::io {
namespace {

TEST(ColumnUnits, KnownLeavesCarryTheirUnit) {
    EXPECT_EQ(findColumnUnit("muscle.brachialis_r.force"), "N");
    EXPECT_EQ(findColumnUnit("joint_load.RE.UT.mx"), "N m");
    EXPECT_EQ(findColumnUnit("angular.RUA.UT.alx"), "rad/s^2");
    EXPECT_EQ(findColumnUnit("point.wrist.z"), "m");
    EXPECT_EQ(findColumnUnit("time"), "s");
}

// The leaf, not an earlier part, says the unit: "x_m.strain" has none.
TEST(ColumnUnits, SuffixesOfTheLastPartCarryTheirUnit) {
    EXPECT_EQ(findColumnUnit("segment.UT.roll_deg"), "deg");
    EXPECT_EQ(findColumnUnit("accel.head.resultant_g"), "g");
    EXPECT_EQ(findColumnUnit("peak_velocity_m_per_s"), "m/s");
    EXPECT_EQ(findColumnUnit("drop_mm"), "mm");
    EXPECT_EQ(findColumnUnit("percent_mvc"), "%");
    EXPECT_EQ(findColumnUnit("x_m.strain"), "");
    EXPECT_EQ(findColumnUnit("muscle.biceps_r.recruitment"), "");
}

TEST(ColumnUnits, StrippingRemovesWhatTheUnitWasReadFrom) {
    EXPECT_EQ(stripColumnUnitSuffix("roll_deg"), "roll");
    EXPECT_EQ(stripColumnUnitSuffix("peak_velocity_m_per_s"), "peak_velocity");
    EXPECT_EQ(stripColumnUnitSuffix("percent_mvc"), "mvc");
    EXPECT_EQ(stripColumnUnitSuffix("strain"), "strain");
}

}  // namespace
}  // namespace atb::io
