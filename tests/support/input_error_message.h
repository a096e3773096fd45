#pragma once
// The message of the atb::InputError a callable throws, or "" if it throws none.

#include <string>

#include "model/input_error.h"

namespace atb::testing {

template <class F>
std::string getInputErrorMessage(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace atb::testing
