#pragma once
// The keys of a study's `design:` (design_loader.h) and of its factors. The loader and its
// messages take them from here; a fit's free parameter (fit/fit_keys.h) is a factor with a start.

#include <string>

namespace atb::study {

// A sampled design's kind, samples, seed and factors; an ablation's kind, by and only.
struct DesignKeys {
    std::string kind;
    std::string samples;
    std::string seed;
    std::string factors;
    std::string by;
    std::string only;
};

struct FactorKeys {
    std::string name;
    std::string path;
    std::string parameter;
    std::string muscles;
    std::string values;
    std::string min;
    std::string max;
};

const DesignKeys& getDesignKeys();
const FactorKeys& getFactorKeys();

}  // namespace atb::study
