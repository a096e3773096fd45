#include "io/segment_schema.h"

#include "io/physical_limits.h"

namespace atb::io {

const std::string& getBodySourceKey() {
    static const std::string key = "source";
    return key;
}

const std::vector<LabelField<Body>>& getBodyLabelFields() {
    static const std::vector<LabelField<Body>> fields{
        {"name", true, &Body::name},
        {"description", false, &Body::description},
        {getBodySourceKey(), false, std::monostate{}},
    };
    return fields;
}

const std::vector<LabelField<Segment>>& getSegmentLabelFields() {
    static const std::vector<LabelField<Segment>> fields{
        {"name", true, &Segment::name},
        {"number", true, &Segment::number},
        {"description", false, &Segment::description},
        {"mirror", false, &Segment::mirror, true},
    };
    return fields;
}

const BodyListKeys& getBodyListKeys() {
    static const BodyListKeys keys{"segments", "joints"};
    return keys;
}

const SegmentMassField& getSegmentMassField() {
    static const SegmentMassField field{"mass", "weight", &Segment::mass_kg};
    return field;
}

const std::vector<SegmentVectorField>& getSegmentVectorFields() {
    using K = SegmentVectorField::Kind;
    using S = Segment;
    static const std::vector<SegmentVectorField> fields{
        {"principal_inertia", K::Inertia, false, true, true,
         [](const S& s) -> const Vector3& { return s.principal_inertia_kgm2; },
         [](S& s) -> Vector3& { return s.principal_inertia_kgm2; }},
        {"principal_axes_ypr", K::Angles, false, false, false,
         [](const S& s) -> const Vector3& { return s.principal_axes_ypr_rad; },
         [](S& s) -> Vector3& { return s.principal_axes_ypr_rad; }},
        {"semi_axes", K::Length, true, true, true,
         [](const S& s) -> const Vector3& { return s.contact_ellipsoid.semi_axes_m; },
         [](S& s) -> Vector3& { return s.contact_ellipsoid.semi_axes_m; }},
        {"center", K::Length, true, true, false,
         [](const S& s) -> const Vector3& { return s.contact_ellipsoid.p_S_center_m; },
         [](S& s) -> Vector3& { return s.contact_ellipsoid.p_S_center_m; }},
    };
    return fields;
}

const std::string& getSegmentEllipsoidKey() {
    static const std::string key = "contact_ellipsoid";
    return key;
}

double getSegmentVectorFactor(SegmentVectorField::Kind k, const UnitSystem& u) {
    switch (k) {
        case SegmentVectorField::Kind::Inertia:
            return u.inertia();
        case SegmentVectorField::Kind::Angles:
            return u.angle_rad;
        case SegmentVectorField::Kind::Length:
            return u.length_m;
    }
    return 1;
}

std::optional<std::string> findSegmentVectorProblem(const SegmentVectorField& f, const Vector3& v) {
    switch (f.kind) {
        case SegmentVectorField::Kind::Inertia:
            return findPrincipalInertiaProblem(v);
        case SegmentVectorField::Kind::Length:
            return findBodyLengthProblem(v);
        case SegmentVectorField::Kind::Angles:
            return std::nullopt;
    }
    return std::nullopt;
}

}  // namespace atb::io
