#include "fit/fit_keys.h"

#include "study/study_keys.h"

namespace atb::fit {

const FitKeys& getFitKeys() {
    const study::StudyKeys& s = study::getStudyKeys();
    static const FitKeys keys{s.name,       s.description, s.base,  s.set,
                              "parameters", "targets",     "curve", "optimizer"};
    return keys;
}

const FitParameterKeys& getFitParameterKeys() {
    static const FitParameterKeys keys{"start"};
    return keys;
}

const TargetKeys& getTargetKeys() {
    static const TargetKeys keys{"metric", "value", "weight"};
    return keys;
}

const CurveKeys& getCurveKeys() {
    static const CurveKeys keys{"quantity", "file", "weight"};
    return keys;
}

const OptimizerKeys& getOptimizerKeys() {
    static const OptimizerKeys keys{
        "global", "global_evaluations", "local",       "local_evaluations",
        "seed",   "local_step",         "x_tolerance", "penalty"};
    return keys;
}

}  // namespace atb::fit
