#include "io/added_mass_schema.h"

namespace atb::io {

const std::vector<AddedMassField>& getAddedMassFields() {
    using K = AddedMassField::Kind;
    using A = AddedMass;
    static const std::vector<AddedMassField> fields{
        {"name", K::Name, &A::name},
        {"segment", K::Segment, &A::segment},
        {"point", K::Point, &A::p_S_m},
        {"mass", K::Mass, &A::mass_kg},
    };
    return fields;
}

}  // namespace atb::io
