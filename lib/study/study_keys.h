#pragma once
// The keys of a study file (study_loader.h) and of its `outputs:`. The loader, its messages and
// io/input_kind.cpp's detection of a study take them from here, so a key is spelled once; a fit
// file (fit/fit_keys.h) shares name, description, base and set.

#include <string>

namespace atb::study {

struct StudyKeys {
    std::string name;
    std::string description;
    std::string base;
    std::string set;
    std::string design;
    std::string sensitivity;
    std::string metrics;
    std::string outputs;
};

struct StudyOutputKeys {
    std::string per_case;
    std::string columns;
};

const StudyKeys& getStudyKeys();
const StudyOutputKeys& getStudyOutputKeys();

}  // namespace atb::study
