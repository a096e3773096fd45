#pragma once
// The spellings of a design's `kind:` (design_loader.h): the loader reads them and its message
// lists them from here.

#include "model/enum_names.h"
#include "study/study.h"

namespace atb::study {

const EnumNames<DesignKind>& getDesignKindNames();

}  // namespace atb::study
