#pragma once
// The spellings of a fit's `optimizer: {global: ..., local: ...}` methods (fit_loader.h): the
// loader reads them and its messages list them from here.

#include "fit/fit_problem.h"
#include "model/enum_names.h"

namespace atb::fit {

const EnumNames<GlobalMethod>& getGlobalMethodNames();
const EnumNames<LocalMethod>& getLocalMethodNames();

}  // namespace atb::fit
