#pragma once
// The fields of the body's selection (`body:` beside its `file:` or `inline:` source), one entry
// each in the order they are written: the simulated segments, the base, how the base is joined to
// the vehicle and the locked joints. The experiment loader, the resolved writer and both test
// comparisons go through this list, so a field is added here once; that the simulated segments
// form one tree through the base stays in the loader.

#include <string>
#include <variant>
#include <vector>

#include "io/field_keys.h"
#include "model/experiment.h"

namespace atb::io {

struct SelectionField {
    enum class Kind {
        Segments,      // distinct segments of the body; all of them unless given
        Base,          // one of the simulated segments
        BaseJoint,     // a name of getBaseJointNames (model/enum_names.h)
        LockedJoints,  // joints between two simulated segments; none unless given
    };
    std::string key;
    Kind kind;
    bool required;
    std::variant<std::vector<std::string> BodySelection::*, std::string BodySelection::*,
                 BaseJoint BodySelection::*>
        member;  // as the kind says
};

const std::vector<SelectionField>& getSelectionFields();

}  // namespace atb::io
