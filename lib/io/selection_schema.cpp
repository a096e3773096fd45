#include "io/selection_schema.h"

namespace atb::io {

const std::vector<SelectionField>& getSelectionFields() {
    using K = SelectionField::Kind;
    using S = BodySelection;
    static const std::vector<SelectionField> fields{
        {"segments", K::Segments, false, &S::segments},
        {"base", K::Base, true, &S::base},
        {"base_joint", K::BaseJoint, false, &S::base_joint},
        {"locked_joints", K::LockedJoints, false, &S::locked_joints},
    };
    return fields;
}

}  // namespace atb::io
