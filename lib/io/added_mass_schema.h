#pragma once
// The fields of an added mass (loading.added_masses), one entry each: the key, what it holds
// (which says how the loader reads and checks it) and where it lives. The experiment loader, the
// resolved writer and both test comparisons go through this list, so a field is added here once.

#include <string>
#include <variant>
#include <vector>

#include "io/field_keys.h"
#include "model/experiment.h"

namespace atb::io {

// Every field is required.
struct AddedMassField {
    enum class Kind {
        Name,
        Segment,  // a segment of the body (simulated or not)
        Point,    // in the segment's axes, a length with its unit per axis, within a body's size
        Mass,     // > 0 and a physical mass
    };
    std::string key;
    Kind kind;
    std::variant<std::string AddedMass::*, Vector3 AddedMass::*, double AddedMass::*> member;
};

const std::vector<AddedMassField>& getAddedMassFields();

}  // namespace atb::io
