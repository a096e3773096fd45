#include "io/environment_schema.h"

#include <limits>

namespace atb::io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const NamedFunction* findFunction(const std::optional<NamedFunction>& f) {
    return f ? &*f : nullptr;
}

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
    using F = NamedFunction;
    static const std::vector<FunctionField<C>> fields{
        {"force", Dimension::Length, Dimension::Force, true, [](const C& c) { return &c.force; },
         [](C& c, const F& f) { c.force = f; }},
        {"damping", Dimension::Length, Dimension::Force, false,
         [](const C& c) { return findFunction(c.damping); },
         [](C& c, const F& f) { c.damping = f; }},
        {"rate_factor", Dimension::Velocity, Dimension::Dimensionless, false,
         [](const C& c) { return findFunction(c.rate_factor); },
         [](C& c, const F& f) { c.rate_factor = f; }},
        {"rate_force", Dimension::Velocity, Dimension::Force, false,
         [](const C& c) { return findFunction(c.rate_force); },
         [](C& c, const F& f) { c.rate_force = f; }},
        {"friction", Dimension::Length, Dimension::Dimensionless, true,
         [](const C& c) { return &c.friction; }, [](C& c, const F& f) { c.friction = f; }},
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
        {"force", Dimension::Dimensionless, Dimension::Force, true,
         [](const Belt& b) { return &b.force; },
         [](Belt& b, const NamedFunction& f) { b.force = f; }},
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
    using F = NamedFunction;
    static const std::vector<FunctionField<P>> fields{
        {"friction", Dimension::Dimensionless, Dimension::Dimensionless, false,
         [](const P& p) { return findFunction(p.friction); },
         [](P& p, const F& f) { p.friction = f; }},
        {"lateral_friction", Dimension::Dimensionless, Dimension::Dimensionless, false,
         [](const P& p) { return findFunction(p.lateral_friction); },
         [](P& p, const F& f) { p.lateral_friction = f; }},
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
        {"acceleration", Dimension::Time, Dimension::Acceleration, true,
         [](const P& p) { return &p.acceleration; },
         [](P& p, const NamedFunction& f) { p.acceleration = f; }},
    };
    return fields;
}

}  // namespace atb::io
