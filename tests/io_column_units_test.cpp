// lib/io/column_units.h: a column's unit from its name, the one table of the summary's metric
// units and the plots' axis labels.

#include <gtest/gtest.h>

#include <utility>

#include "io/column_units.h"

namespace atb::io {
namespace {

// Known leaves carry their unit, suffixes of the last part theirs; an earlier part says nothing
// ("x_m.strain" has no unit).
TEST(ColumnUnits, TheLeafOrItsSuffixCarriesTheUnit) {
    const std::pair<const char*, const char*> cases[] = {
        {"muscle.brachialis_r.force", "N"},
        {"joint_load.RE.UT.mx", "N m"},
        {"angular.RUA.UT.alx", "rad/s^2"},
        {"point.wrist.z", "m"},
        {"time", "s"},
        {"segment.UT.roll_deg", "deg"},
        {"accel.head.resultant_g", "g"},
        {"peak_velocity_m_per_s", "m/s"},
        {"drop_mm", "mm"},
        {"percent_mvc", "%"},
        {"x_m.strain", ""},
        {"muscle.biceps_r.recruitment", ""},
    };
    for (const auto& [column, unit] : cases) EXPECT_EQ(findColumnUnit(column), unit) << column;
}

TEST(ColumnUnits, StrippingRemovesWhatTheUnitWasReadFrom) {
    EXPECT_EQ(stripColumnUnitSuffix("roll_deg"), "roll");
    EXPECT_EQ(stripColumnUnitSuffix("peak_velocity_m_per_s"), "peak_velocity");
    EXPECT_EQ(stripColumnUnitSuffix("percent_mvc"), "mvc");
    EXPECT_EQ(stripColumnUnitSuffix("strain"), "strain");
}

}  // namespace
}  // namespace atb::io
