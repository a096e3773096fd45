#pragma once

#include "model/input_error.h"

namespace atb::io {

using atb::InputError;

}  // namespace atb::io
