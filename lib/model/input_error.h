#pragma once

#include <stdexcept>
#include <string>

namespace atb {

// Bad user input: the message names the file, line, field and value. The CLI exits with code 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace atb
