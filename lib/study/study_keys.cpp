#include "study/study_keys.h"

namespace atb::study {

const StudyKeys& getStudyKeys() {
    static const StudyKeys keys{"name",   "description", "base",    "set",
                                "design", "sensitivity", "metrics", "outputs"};
    return keys;
}

const StudyOutputKeys& getStudyOutputKeys() {
    static const StudyOutputKeys keys{"per_case", "columns"};
    return keys;
}

}  // namespace atb::study
