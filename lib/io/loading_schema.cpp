#include "io/loading_schema.h"

namespace atb::io {

const std::vector<LoadingField>& getLoadingFields() {
    using K = LoadingField::Kind;
    static const std::vector<LoadingField> fields{
        {"gravity", K::Gravity, &Loading::gravity_G_m_per_s2},
        {"added_masses", K::AddedMasses, &Loading::added_masses},
    };
    return fields;
}

}  // namespace atb::io
