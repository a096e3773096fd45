#include "study/sensitivity_keys.h"

namespace atb::study {

const SensitivityKeys& getSensitivityKeys() {
    static const SensitivityKeys keys{"joint",   "muscles",     "direction", "angle",
                                      "control", "angle_range", "cases",     "reference"};
    return keys;
}

const SensitivityCaseKeys& getSensitivityCaseKeys() {
    static const SensitivityCaseKeys keys{"id", "origin", "insertion"};
    return keys;
}

const SensitivityReferenceKeys& getSensitivityReferenceKeys() {
    static const SensitivityReferenceKeys keys{"average_percent", "max_percent", "note"};
    return keys;
}

}  // namespace atb::study
