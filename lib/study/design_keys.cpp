#include "study/design_keys.h"

namespace atb::study {

const DesignKeys& getDesignKeys() {
    static const DesignKeys keys{"kind", "samples", "seed", "factors", "by", "only"};
    return keys;
}

const FactorKeys& getFactorKeys() {
    static const FactorKeys keys{"name", "path", "parameter", "muscles", "values", "min", "max"};
    return keys;
}

}  // namespace atb::study
