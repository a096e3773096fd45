#include "io/posture_schema.h"

namespace atb::io {

const std::vector<PostureField>& getPostureFields() {
    using K = PostureField::Kind;
    using P = Posture;
    const Dimension none = Dimension::Dimensionless;
    static const std::vector<PostureField> fields{
        {"base_position", K::Vector, Dimension::Length, false, &P::p_G_base_m},
        {"positioned_segment", K::Segment, none, false, &P::positioned_segment},
        {"segments", K::Orientations, none, false, &P::segments},
        {"base_velocity", K::Vector, Dimension::Velocity, true, &P::v_G_base_m_per_s},
        {"seat_on", K::Seating, none, false, &P::seating},
    };
    return fields;
}

const std::vector<OrientationField>& getOrientationFields() {
    using O = SegmentOrientation;
    static const std::vector<OrientationField> fields{
        {"yaw", Dimension::Angle, &O::ypr_rad, 0},
        {"pitch", Dimension::Angle, &O::ypr_rad, 1},
        {"roll", Dimension::Angle, &O::ypr_rad, 2},
        {"angular_velocity", Dimension::AngularVelocity, &O::w_S_rad_per_s,
         OrientationField::kWhole},
    };
    return fields;
}

const std::vector<SeatingField>& getSeatingFields() {
    using K = SeatingField::Kind;
    static const std::vector<SeatingField> fields{
        {"planes", K::Planes, true, &Seating::planes},
        {"clearance", K::Length, false, &Seating::clearance_m},
    };
    return fields;
}

}  // namespace atb::io
