#include "fit/optimizer_method_names.h"

namespace atb::fit {

const EnumNames<GlobalMethod>& getGlobalMethodNames() {
    static const EnumNames<GlobalMethod> names{{GlobalMethod::Crs2, "crs2"},
                                               {GlobalMethod::Isres, "isres"},
                                               {GlobalMethod::MlslLds, "mlsl_lds"},
                                               {GlobalMethod::None, "none"}};
    return names;
}

const EnumNames<LocalMethod>& getLocalMethodNames() {
    static const EnumNames<LocalMethod> names{{LocalMethod::Bobyqa, "bobyqa"},
                                              {LocalMethod::Sbplx, "sbplx"},
                                              {LocalMethod::None, "none"}};
    return names;
}

}  // namespace atb::fit
