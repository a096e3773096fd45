#include "study/design_kind_names.h"

namespace atb::study {

const EnumNames<DesignKind>& getDesignKindNames() {
    static const EnumNames<DesignKind> names{{DesignKind::Grid, "grid"},
                                             {DesignKind::LatinHypercube, "latin_hypercube"},
                                             {DesignKind::Random, "random"},
                                             {DesignKind::Ablation, "ablation"}};
    return names;
}

}  // namespace atb::study
