#pragma once
// A plain 3-vector for the model structs, which stay free of Simbody types.

#include <array>

namespace atb {

using Vector3 = std::array<double, 3>;

}  // namespace atb
