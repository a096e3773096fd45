#include "io/quantity.h"

#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "io/did_you_mean.h"
#include "io/experiment_schema.h"
#include "io/input_error.h"

namespace atb::io {

namespace {

constexpr double kInch_m = 0.0254;
constexpr double kPoundMass_kg = 0.45359237;
constexpr double kStandardGravity_m_per_s2 = 9.80665;
constexpr double kPoundForce_N = kPoundMass_kg * kStandardGravity_m_per_s2;
constexpr double kDegree_rad = 3.14159265358979323846 / 180.0;

using UnitTable = std::map<std::string, double>;

const UnitTable& getUnits(Dimension d) {
    static const std::map<Dimension, UnitTable> tables = {
        {Dimension::Dimensionless, {{"", 1.0}, {"%", 0.01}}},
        {Dimension::Length,
         {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", kInch_m}, {"ft", 12 * kInch_m}}},
        {Dimension::Mass, {{"kg", 1.0}, {"g", 0.001}, {"lb", kPoundMass_kg}}},
        {Dimension::Time, {{"s", 1.0}, {"ms", 0.001}, {"min", 60.0}}},
        {Dimension::Angle, {{"rad", 1.0}, {"deg", kDegree_rad}}},
        {Dimension::Force, {{"N", 1.0}, {"kN", 1000.0}, {"lbf", kPoundForce_N}}},
        {Dimension::Acceleration,
         {{"m/s^2", 1.0}, {"g", kStandardGravity_m_per_s2}, {"in/s^2", kInch_m}}},
        {Dimension::Torque,
         {{"N*m", 1.0}, {"N.m", 1.0}, {"Nm", 1.0}, {"lbf*in", kPoundForce_N * kInch_m}}},
        {Dimension::Rate, {{"1/s", 1.0}, {"/s", 1.0}, {"Hz", 1.0}}},
        {Dimension::Velocity, {{"m/s", 1.0}, {"mm/s", 0.001}, {"in/s", kInch_m}}},
        {Dimension::AngularVelocity, {{"rad/s", 1.0}, {"deg/s", kDegree_rad}}},
    };
    return tables.at(d);
}

std::vector<std::string> getUnitNames(Dimension d) {
    std::vector<std::string> names;
    for (const auto& [name, factor] : getUnits(d))
        if (!name.empty()) names.push_back(name);
    return names;
}

std::string listUnits(Dimension d) {
    std::string out;
    for (const std::string& n : getUnitNames(d)) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// A units map's unit of base dimension d, under d's name; 1 (SI) unless given.
double parseBaseUnit(const YamlNode& units, Dimension d) {
    const std::optional<YamlNode> node = units.find(getDimensionName(d));
    if (!node) return 1.0;
    const std::string name = node->asString();
    const double factor = findUnitFactor(name, d);
    if (factor == 0)
        node->fail("unknown " + getDimensionName(d) + " unit" + didYouMean(name, getUnitNames(d)) +
                   "; known: " + listUnits(d));
    return factor;
}

// The keys of a units map of these base dimensions: their names.
std::vector<std::string> getUnitKeys(std::initializer_list<Dimension> dimensions) {
    std::vector<std::string> keys;
    for (Dimension d : dimensions) keys.push_back(getDimensionName(d));
    return keys;
}

}  // namespace

std::string getDimensionName(Dimension d) {
    switch (d) {
        case Dimension::Dimensionless:
            return "dimensionless";
        case Dimension::Length:
            return "length";
        case Dimension::Mass:
            return "mass";
        case Dimension::Time:
            return "time";
        case Dimension::Angle:
            return "angle";
        case Dimension::Force:
            return "force";
        case Dimension::Acceleration:
            return "acceleration";
        case Dimension::Torque:
            return "torque";
        case Dimension::Rate:
            return "rate";
        case Dimension::Velocity:
            return "velocity";
        case Dimension::AngularVelocity:
            return "angular velocity";
    }
    return "";
}

double findUnitFactor(const std::string& unit, Dimension d) {
    const UnitTable& table = getUnits(d);
    const auto it = table.find(unit);
    return it == table.end() ? 0.0 : it->second;
}

bool findUnit(const std::string& unit, Dimension& d, double& factor) {
    for (Dimension candidate :
         {Dimension::Dimensionless, Dimension::Length, Dimension::Velocity, Dimension::Acceleration,
          Dimension::Time, Dimension::Force, Dimension::Mass, Dimension::Angle, Dimension::Torque,
          Dimension::Rate, Dimension::AngularVelocity}) {
        const double f = findUnitFactor(unit, candidate);
        if (f != 0) {
            d = candidate;
            factor = f;
            return true;
        }
    }
    return false;
}

std::string getSIUnitName(Dimension d) {
    switch (d) {
        case Dimension::Length:
            return "m";
        case Dimension::Mass:
            return "kg";
        case Dimension::Time:
            return "s";
        case Dimension::Angle:
            return "rad";
        case Dimension::Force:
            return "N";
        case Dimension::Acceleration:
            return "m/s^2";
        case Dimension::Torque:
            return "N*m";
        case Dimension::Rate:
            return "1/s";
        case Dimension::Velocity:
            return "m/s";
        case Dimension::AngularVelocity:
            return "rad/s";
        case Dimension::Dimensionless:
            return "";
    }
    return "";
}

namespace {

// "60 lb" or "27.2 kg": an example of each quantity kind in a non-SI and an SI unit.
std::string getExample(Dimension d) {
    switch (d) {
        case Dimension::Length:
            return "'10 in' or '0.254 m'";
        case Dimension::Mass:
            return "'60 lb' or '27.2 kg'";
        case Dimension::Time:
            return "'250 ms' or '0.25 s'";
        case Dimension::Angle:
            return "'90 deg' or '1.57 rad'";
        case Dimension::Force:
            return "'100 lbf' or '445 N'";
        case Dimension::Acceleration:
            return "'2 g' or '19.6 m/s^2'";
        case Dimension::Torque:
            return "'100 lbf*in' or '11.3 N*m'";
        case Dimension::Rate:
            return "'20 Hz' or '20 1/s'";
        case Dimension::Velocity:
            return "'100 in/s' or '2.54 m/s'";
        case Dimension::AngularVelocity:
            return "'100 deg/s' or '1.75 rad/s'";
        case Dimension::Dimensionless:
            return "'0.5'";
    }
    return "";
}

// The value of "value [unit]" in SI, or an empty optional with the reason in `why`. A bare
// number is dimensionless, zero, or in the `declared` unit (factor to SI) of its file; any
// other bare number is refused, never taken as SI.
std::optional<double> parseQuantityText(const std::string& text, Dimension d,
                                        std::optional<double> declared, std::string& why) {
    std::istringstream in(text);
    double value = 0;
    if (!(in >> value) || !std::isfinite(value)) {
        why = "expected " + describeExpectedQuantity(d);
        return std::nullopt;
    }
    std::string unit, extra;
    in >> unit;
    if (in >> extra) {
        why = "expected 'value unit' with one unit";
        return std::nullopt;
    }
    if (unit.empty()) {
        if (value == 0 || d == Dimension::Dimensionless) return value;
        if (declared) return value * *declared;
        why =
            "expected " + describeExpectedQuantity(d) +
            " (a bare number is not taken as SI; or declare the file's units:, see docs/units.md)";
        return std::nullopt;
    }
    const double factor = findUnitFactor(unit, d);
    if (factor != 0) return value * factor;
    why = "unknown " + getDimensionName(d) + " unit '" + unit + "'" +
          didYouMean(unit, getUnitNames(d)) + "; known: " + listUnits(d);
    return std::nullopt;
}

// The unit after the number of "300ms" or "300 ms"; empty for a plain number.
std::string getTrailingUnit(const std::string& item) {
    std::istringstream in(item);
    double value = 0;
    std::string unit;
    if (in >> value) in >> unit;
    return unit;
}

std::string trim(const std::string& s) {
    const std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

std::string describeExpectedQuantity(Dimension d) {
    const std::string name = getDimensionName(d);
    const bool vowel = name.find_first_of("aeiou") == 0;
    return std::string(vowel ? "an " : "a ") + name + " with its unit, e.g. " + getExample(d);
}

std::optional<double> findDeclaredUnit(const YamlNode& node, Dimension d) {
    const YamlNode root = node.root();
    if (!root.isMap()) return std::nullopt;
    const std::optional<YamlNode> units = root.find(getUnitsKey());
    if (!units) return std::nullopt;
    return DeclaredUnits::parse(*units).find(d);
}

double parseQuantity(const YamlNode& node, Dimension d) {
    std::string why;
    const std::optional<double> value =
        parseQuantityText(node.asString(), d, findDeclaredUnit(node, d), why);
    if (!value) node.fail(why);
    return *value;
}

std::vector<double> parseQuantityList(const std::string& text, const Dimension d,
                                      const std::string& source_name) {
    std::vector<std::string> items;
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');) items.push_back(trim(item));
    if (!text.empty() && text.back() == ',') items.push_back("");
    if (items.empty()) throw InputError(source_name + ": expected at least one value");
    const std::string shared = getTrailingUnit(items.back());
    const auto parse = [&](std::size_t i) {
        const bool bare = getTrailingUnit(items[i]).empty() && !shared.empty();
        std::string why;
        const std::optional<double> value =
            parseQuantityText(bare ? items[i] + " " + shared : items[i], d, std::nullopt, why);
        if (!value)
            throw InputError(source_name + " '" + text + "': value " + std::to_string(i + 1) +
                             " '" + items[i] + "': " + why);
        return *value;
    };
    parse(items.size() - 1);  // the shared unit's own value first, so a bad unit is named there
    std::vector<double> values;
    for (std::size_t i = 0; i < items.size(); ++i) values.push_back(parse(i));
    return values;
}

Vector3 parseVector3Quantity(const YamlNode& node, Dimension d) {
    const std::vector<YamlNode> items = node.elements();
    if (items.size() != 3)
        node.fail("expected a list of 3 " + getDimensionName(d) + " values [x, y, z]");
    return {parseQuantity(items[0], d), parseQuantity(items[1], d), parseQuantity(items[2], d)};
}

UnitSystem UnitSystem::parse(const YamlNode& units, std::initializer_list<Dimension> needed) {
    units.checkKeys(
        getUnitKeys({Dimension::Length, Dimension::Force, Dimension::Time, Dimension::Angle}));
    for (Dimension d : needed)
        if (!units.has(getDimensionName(d)))
            units.fail("missing '" + getDimensionName(d) +
                       "': a body or muscle file declares the unit of every "
                       "kind its numbers have (a bare number is not taken as SI), e.g. " +
                       describeSIUnitSystem());
    UnitSystem u;
    u.length_m = parseBaseUnit(units, Dimension::Length);
    u.force_N = parseBaseUnit(units, Dimension::Force);
    u.time_s = parseBaseUnit(units, Dimension::Time);
    u.angle_rad = parseBaseUnit(units, Dimension::Angle);
    return u;
}

DeclaredUnits DeclaredUnits::parse(const YamlNode& units) {
    const std::initializer_list<Dimension> dimensions{
        Dimension::Length, Dimension::Mass, Dimension::Time, Dimension::Force, Dimension::Angle};
    DeclaredUnits declared;
    if (units.isScalar() && units.asString() == "SI") {
        for (Dimension d : dimensions) declared.base[d] = 1.0;
        return declared;
    }
    if (!units.isMap()) units.fail("expected SI or a map such as {length: in, mass: lb, time: s}");
    units.checkKeys(getUnitKeys(dimensions));
    for (Dimension d : dimensions)
        if (units.has(getDimensionName(d))) declared.base[d] = parseBaseUnit(units, d);
    return declared;
}

std::optional<double> DeclaredUnits::find(Dimension d) const {
    const auto get = [&](Dimension b) {
        const auto it = base.find(b);
        return it == base.end() ? std::optional<double>() : it->second;
    };
    const auto ratio = [](std::optional<double> a, std::optional<double> b, int power) {
        return a && b ? std::optional<double>(*a / std::pow(*b, power)) : std::nullopt;
    };
    switch (d) {
        case Dimension::Velocity:
            return ratio(get(Dimension::Length), get(Dimension::Time), 1);
        case Dimension::Acceleration:
            return ratio(get(Dimension::Length), get(Dimension::Time), 2);
        case Dimension::AngularVelocity:
            return ratio(get(Dimension::Angle), get(Dimension::Time), 1);
        case Dimension::Rate:
            return ratio(std::optional<double>(1.0), get(Dimension::Time), 1);
        case Dimension::Torque:
            return ratio(get(Dimension::Force), get(Dimension::Length), -1);
        case Dimension::Dimensionless:
            return 1.0;
        default:
            return get(d);
    }
}

double UnitSystem::mass() const { return force_N / kStandardGravity_m_per_s2; }

double UnitSystem::inertia() const { return force_N * time_s * time_s * length_m; }

double UnitSystem::torquePerAngle(int power) const {
    return force_N * length_m / std::pow(angle_rad, power);
}

double UnitSystem::viscousTorque() const { return force_N * length_m * time_s / angle_rad; }

std::string describeSIUnitSystem() { return "{length: m, force: N, time: s, angle: rad}"; }

}  // namespace atb::io
