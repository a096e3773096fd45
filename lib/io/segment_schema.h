#pragma once
// The fields of a body (its name and description) and of its segments (ATB B.2): a segment's
// names and number, its mass, its principal inertia and axes and its contact ellipsoid's semi-axes
// and centre, one entry each: the key, the kind of quantity (its factor from the body file's units
// and its check) and where it lives. The body loader, the resolved writer and the tests'
// comparisons go through these lists, so a field is added here once; the checks across segments
// (names unique, mirrors that exist) stay in the loader.

#include <optional>
#include <string>
#include <vector>

#include "io/label_field.h"
#include "io/quantity.h"
#include "model/body.h"

namespace atb::io {

struct SegmentVectorField {
    enum class Kind {
        Inertia,  // principal moments, each > 0 and a physical inertia
        Angles,   // yaw, pitch, roll
        Length,   // checked as a body length; each component > 0 if `positive`
    };
    std::string key;
    Kind kind;
    bool in_ellipsoid;  // under `contact_ellipsoid:`
    bool required;      // else zero unless given
    bool positive;
    const Vector3& (*get)(const Segment&);
    Vector3& (*upd)(Segment&);
};

// The mass: `key` with its unit, or instead `weight_key` in the file's force unit (mass = weight /
// g0, as ATB's cards give it). The resolved writer writes the mass, which reads back exactly.
struct SegmentMassField {
    std::string key;
    std::string weight_key;
    double Segment::*member;
};

// The body's own name and description; `source` (the file a resolved body came from) is accepted
// and not kept: a loaded body's source is the file it is read from.
const std::vector<LabelField<Body>>& getBodyLabelFields();
// The key of that source, which the resolved writer writes.
const std::string& getBodySourceKey();
const std::vector<LabelField<Segment>>& getSegmentLabelFields();
// The keys of the body's lists of segments and of joints.
struct BodyListKeys {
    std::string segments;
    std::string joints;
};
const BodyListKeys& getBodyListKeys();
const SegmentMassField& getSegmentMassField();
const std::vector<SegmentVectorField>& getSegmentVectorFields();
// The block that holds the in_ellipsoid vectors.
const std::string& getSegmentEllipsoidKey();

// The factor from a body file's units to SI for a vector of kind k.
double getSegmentVectorFactor(SegmentVectorField::Kind k, const UnitSystem& u);

// What is wrong with the SI value `v` of field f (physical_limits.h), if anything.
std::optional<std::string> findSegmentVectorProblem(const SegmentVectorField& f, const Vector3& v);

}  // namespace atb::io
