#include "io/environment_schema.h"

#include <limits>

namespace atb::io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::vector<std::string> FunctionKeys::getAll() const {
    return {constant, table, quadratic_table, polynomial, half_sine, range, x_unit, y_unit, note};
}

const FunctionKeys& getFunctionKeys() {
    static const FunctionKeys keys{
        "constant", "table", "quadratic_table", "polynomial", "half_sine", "peak",
        "duration", "range", "x_unit",          "y_unit",     "note"};
    return keys;
}

const ContactKeys& getContactKeys() {
    static const ContactKeys keys{"plane", "segments", "segment", "other_segment"};
    return keys;
}

const BeltKeys& getBeltKeys() {
    static const BeltKeys keys{"name", "unit", "points"};
    return keys;
}

const std::string& getUnloadingKey() {
    static const std::string key = "unloading";
    return key;
}

const std::vector<PlaneCorner>& getPlaneCorners() {
    static const std::vector<PlaneCorner> corners{
        {"P1", &Plane::p1_m}, {"P2", &Plane::p2_m}, {"P3", &Plane::p3_m}};
    return corners;
}

const std::vector<PlaneField>& getPlaneFields() {
    using K = PlaneField::Kind;
    static const std::vector<PlaneField> fields{
        {"name", K::Name, true, &Plane::name},
        {"segment", K::Segment, false, &Plane::segment},
        {"points", K::Corners, true, &getPlaneCorners},
        {"unit", K::CornerUnit, false, std::monostate{}},
        {"bounded", K::Flag, false, &Plane::bounded},
        {"edge_rule", K::EdgeRule, false, &Plane::edge_rule},
    };
    return fields;
}

const std::vector<FunctionField<ContactLaw>>& getContactLawFunctionFields() {
    using C = ContactLaw;
    static const std::vector<FunctionField<C>> fields{
        {"force", Dimension::Length, Dimension::Force, true, &C::force},
        {"damping", Dimension::Length, Dimension::Force, false, &C::damping},
        {"rate_factor", Dimension::Velocity, Dimension::Dimensionless, false, &C::rate_factor},
        {"rate_force", Dimension::Velocity, Dimension::Force, false, &C::rate_force},
        {"friction", Dimension::Length, Dimension::Dimensionless, true, &C::friction},
    };
    return fields;
}

const std::vector<NumberField<ContactLaw>>& getContactLawNumberFields() {
    using C = ContactLaw;
    static const std::vector<NumberField<C>> fields{
        {"friction_velocity", Dimension::Velocity, 0, kInf, false, false,
         [](const C& c) { return c.friction_velocity_m_per_s; },
         [](C& c, double x) { c.friction_velocity_m_per_s = x; }},
        {"contact_point_fraction", Dimension::Dimensionless, 0, 1, true, false,
         [](const C& c) { return c.contact_point_fraction; },
         [](C& c, double x) { c.contact_point_fraction = x; }},
    };
    return fields;
}

const std::vector<UnloadingField>& getUnloadingFields() {
    static const std::vector<UnloadingField> fields{
        {"r_factor", true, &Unloading::r_factor},
        {"permanent_set", true, &Unloading::permanent_set},
        {"spike", false, &Unloading::spike}};
    return fields;
}

const std::vector<FunctionField<Belt>>& getBeltFunctionFields() {
    static const std::vector<FunctionField<Belt>> fields{
        {"force", Dimension::Dimensionless, Dimension::Force, true, &Belt::force},
    };
    return fields;
}

const std::vector<NumberField<Belt>>& getBeltNumberFields() {
    static const std::vector<NumberField<Belt>> fields{
        {"slack", Dimension::Length, -kInf, kInf, true, false,
         [](const Belt& b) { return b.slack_m; }, [](Belt& b, double x) { b.slack_m = x; }},
        {"max_iterations", Dimension::Dimensionless, 1, kInf, true, true,
         [](const Belt& b) { return static_cast<double>(b.max_iterations); },
         [](Belt& b, double x) { b.max_iterations = static_cast<int>(x); }},
        {"tolerance", Dimension::Length, 0, kInf, false, false,
         [](const Belt& b) { return b.tolerance_m; }, [](Belt& b, double x) { b.tolerance_m = x; }},
    };
    return fields;
}

const std::vector<FunctionField<BeltPoint>>& getBeltPointFunctionFields() {
    using P = BeltPoint;
    static const std::vector<FunctionField<P>> fields{
        {"friction", Dimension::Dimensionless, Dimension::Dimensionless, false, &P::friction},
        {"lateral_friction", Dimension::Dimensionless, Dimension::Dimensionless, false,
         &P::lateral_friction},
    };
    return fields;
}

const std::vector<FlagField<BeltPoint>>& getBeltPointFlagFields() {
    static const std::vector<FlagField<BeltPoint>> fields{
        {"on_ellipsoid", &BeltPoint::on_ellipsoid}, {"leaves_path", &BeltPoint::leaves_path}};
    return fields;
}

const std::vector<DirectionField<VehiclePulse>>& getPulseDirectionFields() {
    static const std::vector<DirectionField<VehiclePulse>> fields{
        {"direction", &VehiclePulse::direction_G}};
    return fields;
}

const std::vector<FunctionField<VehiclePulse>>& getPulseFunctionFields() {
    using P = VehiclePulse;
    static const std::vector<FunctionField<P>> fields{
        {"acceleration", Dimension::Time, Dimension::Acceleration, true, &P::acceleration},
    };
    return fields;
}

}  // namespace atb::io
