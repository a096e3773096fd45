#pragma once
// The fields of the experiment's posture (`posture:` and a posture file), its segments'
// orientations and its seating, one entry each: the key, what it holds (its unit rule,
// docs/units.md) and where it lives. The experiment loader, the resolved writer, both test
// comparisons and the deck annotator go through these lists, so a field is added here once; the
// checks against the rest of the experiment (a base velocity needs a free base, the seating planes
// exist) stay in the loader.

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "io/field_keys.h"
#include "io/quantity.h"
#include "model/experiment.h"

namespace atb::io {

// In the order they are written.
struct PostureField {
    enum class Kind {
        Vector,        // a vector quantity of `dimension`
        Segment,       // a segment of the body; written if given
        Orientations,  // by segment name, each of getOrientationFields
        Seating,       // getSeatingFields; written if given
    };
    std::string key;
    Kind kind;
    Dimension dimension;  // Vector
    bool omit_zero;       // Vector: written only when not zero (its default)
    std::variant<Vector3 Posture::*, std::string Posture::*,
                 std::map<std::string, SegmentOrientation> Posture::*,
                 std::optional<Seating> Posture::*>
        member;
};

// One component of a vector (yaw, pitch, roll), always written, or the whole vector, written only
// when not zero.
struct OrientationField {
    static constexpr int kWhole = -1;
    std::string key;
    Dimension dimension;
    Vector3 SegmentOrientation::*member;
    int component;  // 0, 1, 2 or kWhole
};

struct SeatingField {
    enum class Kind {
        Planes,  // one or two names of environment planes
        Length,
    };
    std::string key;
    Kind kind;
    bool required;
    std::variant<std::vector<std::string> Seating::*, double Seating::*> member;
};

const std::vector<PostureField>& getPostureFields();
const std::vector<OrientationField>& getOrientationFields();
const std::vector<SeatingField>& getSeatingFields();

// The key of the posture field that holds `member`.
template <class Member>
const std::string& getPostureKey(Member Posture::*member) {
    return getMemberKey(getPostureFields(), member);
}

}  // namespace atb::io
