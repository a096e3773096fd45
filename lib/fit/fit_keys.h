#pragma once
// The keys of a fit file (fit_loader.h): its top level, a free parameter's, a target's, the
// curve's and the optimizer's. The loader, its messages and io/input_kind.cpp's detection of a fit
// take them from here; name, description, base and set are a study's (study/study_keys.h) and a
// free parameter's keys besides `start` are a design factor's (study/design_keys.h).

#include <string>

namespace atb::fit {

struct FitKeys {
    std::string name;
    std::string description;
    std::string base;
    std::string set;
    std::string parameters;
    std::string targets;
    std::string curve;
    std::string optimizer;
};

// The start of a free parameter; its other keys are study::FactorKeys'.
struct FitParameterKeys {
    std::string start;
};

struct TargetKeys {
    std::string metric;
    std::string value;
    std::string weight;
};

struct CurveKeys {
    std::string quantity;
    std::string file;
    std::string weight;
};

struct OptimizerKeys {
    std::string global;
    std::string global_evaluations;
    std::string local;
    std::string local_evaluations;
    std::string seed;
    std::string local_step;
    std::string x_tolerance;
    std::string penalty;
};

const FitKeys& getFitKeys();
const FitParameterKeys& getFitParameterKeys();
const TargetKeys& getTargetKeys();
const CurveKeys& getCurveKeys();
const OptimizerKeys& getOptimizerKeys();

}  // namespace atb::fit
