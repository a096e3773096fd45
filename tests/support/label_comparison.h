#pragma once
// The labels of a record (io/label_field.h) compared, for the round-trip comparisons: every one
// kept equal, each mismatch naming its field.

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "io/label_field.h"

namespace atb::testing {

template <class T>
void expectLabelsEqual(const std::vector<io::LabelField<T>>& fields, const T& a, const T& b,
                       const std::string& what) {
    for (const io::LabelField<T>& f : fields) {
        if (auto text = std::get_if<std::string T::*>(&f.member))
            EXPECT_EQ(a.*(*text), b.*(*text)) << what << "." << f.key;
        else if (auto number = std::get_if<int T::*>(&f.member))
            EXPECT_EQ(a.*(*number), b.*(*number)) << what << "." << f.key;
        else if (auto names = std::get_if<std::vector<std::string> T::*>(&f.member))
            EXPECT_EQ(a.*(*names), b.*(*names)) << what << "." << f.key;
    }
}

}  // namespace atb::testing
