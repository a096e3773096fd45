#pragma once
// The keys of a study's `sensitivity:` (sensitivity_loader.h), of its cases and of its
// `reference:`. The loader and its messages take them from here.

#include <string>

namespace atb::study {

struct SensitivityKeys {
    std::string joint;
    std::string muscles;
    std::string direction;
    std::string angle;
    std::string control;
    std::string angle_range;
    std::string cases;
    std::string reference;
};

struct SensitivityCaseKeys {
    std::string id;
    std::string origin;
    std::string insertion;
};

struct SensitivityReferenceKeys {
    std::string average_percent;
    std::string max_percent;
    std::string note;
};

const SensitivityKeys& getSensitivityKeys();
const SensitivityCaseKeys& getSensitivityCaseKeys();
const SensitivityReferenceKeys& getSensitivityReferenceKeys();

}  // namespace atb::study
