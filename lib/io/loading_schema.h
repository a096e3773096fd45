#pragma once
// The fields of `loading:`, one entry each in the order they are written: the gravity (an
// acceleration with its unit per axis, checked as a physical gravity; Ground z points down by
// default) and the added masses (each of getAddedMassFields). The experiment loader, the resolved
// writer, both test comparisons and the deck annotator go through this list, so a field is added
// here once.

#include <string>
#include <variant>
#include <vector>

#include "io/added_mass_schema.h"
#include "io/field_keys.h"
#include "model/experiment.h"

namespace atb::io {

struct LoadingField {
    enum class Kind { Gravity, AddedMasses };
    std::string key;
    Kind kind;
    std::variant<Vector3 Loading::*, std::vector<AddedMass> Loading::*> member;
};

const std::vector<LoadingField>& getLoadingFields();

// The key of the loading field that holds `member`.
template <class Member>
const std::string& getLoadingKey(Member Loading::*member) {
    return getMemberKey(getLoadingFields(), member);
}

}  // namespace atb::io
