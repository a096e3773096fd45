#pragma once
// Two E.7 joint functions (or their absence) compared for the round-trip comparisons: the kind,
// the number of azimuth rows and every number of every row, each mismatch naming its field.

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "model/body.h"

namespace atb::testing {

// `expectNumbers(a, b, field)` compares two numbers (to the caller's round-off).
template <class ExpectNumbers>
void expectJointFunctionsEqual(const std::optional<JointTorqueFunction>& a,
                               const std::optional<JointTorqueFunction>& b,
                               const std::string& field, ExpectNumbers expectNumbers) {
    ASSERT_EQ(a.has_value(), b.has_value()) << field;
    if (!a) return;
    EXPECT_EQ(a->kind, b->kind) << field;
    EXPECT_EQ(a->phi_rows, b->phi_rows) << field;
    ASSERT_EQ(a->rows.size(), b->rows.size()) << field;
    for (std::size_t i = 0; i < a->rows.size(); ++i) {
        ASSERT_EQ(a->rows[i].size(), b->rows[i].size()) << field << " row " << i;
        for (std::size_t k = 0; k < a->rows[i].size(); ++k)
            expectNumbers(a->rows[i][k], b->rows[i][k],
                          field + ".rows[" + std::to_string(i) + "][" + std::to_string(k) + "]");
    }
}

}  // namespace atb::testing
