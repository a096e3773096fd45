// lib/study/case_result_codec.h: a case result survives the trip between MPI ranks bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "study/case_result_codec.h"

namespace atb::study {
namespace {

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Verify every field, NaN and the last bit of a double included, and that damage is detected.
TEST(StudyCodec, RoundTripIsBitwiseExact) {
    CaseResult r;
    r.index = 41;
    r.status = CaseStatus::Invalid;
    r.error = "grid.yaml:3:5: field 'x' = 'a,\"b\"'\nsecond line";
    r.metrics = {0.1 + 0.2, std::numeric_limits<double>::quiet_NaN(), -0.0, 1e-310};
    r.wall_s = 1.25;
    r.curve.columns = {"time", "elbow_included_angle_deg"};
    r.curve.rows = {{0, 90}, {0.001, std::nextafter(90.0, 91.0)}};
    const std::string bytes = encodeCaseResult(r);
    const CaseResult back = decodeCaseResult(bytes);
    EXPECT_EQ(back.index, r.index);
    EXPECT_EQ(back.status, r.status);
    EXPECT_EQ(back.error, r.error);
    EXPECT_TRUE(sameBits(back.metrics, r.metrics));
    EXPECT_EQ(back.wall_s, r.wall_s);
    EXPECT_EQ(back.curve.columns, r.curve.columns);
    ASSERT_EQ(back.curve.rows.size(), 2u);
    EXPECT_TRUE(sameBits(back.curve.rows[1], r.curve.rows[1]));
    EXPECT_THROW(decodeCaseResult(bytes.substr(0, bytes.size() - 3)), std::runtime_error);
    EXPECT_THROW(decodeCaseResult(bytes + "x"), std::runtime_error);
}

}  // namespace
}  // namespace atb::study
