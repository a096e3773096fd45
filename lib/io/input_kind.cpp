#include "io/input_kind.h"

#include <algorithm>

#include "fit/fit_keys.h"
#include "io/experiment_schema.h"
#include "io/input_error.h"
#include "study/study_keys.h"

namespace atb::io {

namespace {

struct KindDescription {
    std::string what;     // "a study (it has 'base' and 'design')"
    std::string command;  // the command that runs it
};

// "(it has 'base' and 'design')"
std::string describeKeys(const std::string& first, const std::string& second) {
    return "(it has '" + first + (second.empty() ? "" : "' and '" + second) + "')";
}

KindDescription describe(InputKind kind) {
    const study::StudyKeys& study = study::getStudyKeys();
    switch (kind) {
        case InputKind::Experiment:
            return {"an experiment " + describeKeys(getExperimentKeys().body, ""), "atb run"};
        case InputKind::Design:
            return {"a study " + describeKeys(study.base, study.design), "atb sweep"};
        case InputKind::Sensitivity:
            return {"a sensitivity study " + describeKeys(study.base, study.sensitivity),
                    "atb sensitivity"};
        case InputKind::Fit:
            return {"a fit " + describeKeys(fit::getFitKeys().base, fit::getFitKeys().parameters),
                    "atb fit"};
        case InputKind::Unknown:
            break;
    }
    return {"", ""};
}

}  // namespace

InputKind findInputKind(const YamlNode& root) {
    if (!root.isMap()) return InputKind::Unknown;
    const study::StudyKeys& study = study::getStudyKeys();
    const fit::FitKeys& fit = fit::getFitKeys();
    if (root.has(study.base)) {
        if (root.has(study.design)) return InputKind::Design;
        if (root.has(study.sensitivity)) return InputKind::Sensitivity;
    }
    if (root.has(fit.base) && root.has(fit.parameters)) return InputKind::Fit;
    if (root.has(getExperimentKeys().body)) return InputKind::Experiment;
    return InputKind::Unknown;
}

void checkInputKind(const YamlNode& root, std::initializer_list<InputKind> accepted,
                    const std::string& expected) {
    const InputKind kind = findInputKind(root);
    if (kind == InputKind::Unknown ||
        std::find(accepted.begin(), accepted.end(), kind) != accepted.end())
        return;
    const KindDescription d = describe(kind);
    throw InputError(root.file() + " is " + d.what + ", not " + expected + ": run it with " +
                     d.command + " " + root.file());
}

}  // namespace atb::io
