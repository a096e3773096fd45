#include "io/input_kind.h"

#include <algorithm>

#include "io/experiment_schema.h"
#include "io/input_error.h"

namespace atb::io {

namespace {

struct KindDescription {
    const char* what;     // "a study (it has 'base' and 'design')"
    const char* command;  // the command that runs it
};

KindDescription describe(InputKind kind) {
    switch (kind) {
        case InputKind::Experiment:
            return {"an experiment (it has 'body')", "atb run"};
        case InputKind::Design:
            return {"a study (it has 'base' and 'design')", "atb sweep"};
        case InputKind::Sensitivity:
            return {"a sensitivity study (it has 'base' and 'sensitivity')", "atb sensitivity"};
        case InputKind::Fit:
            return {"a fit (it has 'base' and 'parameters')", "atb fit"};
        case InputKind::Unknown:
            break;
    }
    return {"", ""};
}

}  // namespace

InputKind findInputKind(const YamlNode& root) {
    if (!root.isMap()) return InputKind::Unknown;
    if (root.has("base")) {
        if (root.has("design")) return InputKind::Design;
        if (root.has("sensitivity")) return InputKind::Sensitivity;
        if (root.has("parameters")) return InputKind::Fit;
    }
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
