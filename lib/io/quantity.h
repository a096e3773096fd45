#pragma once
// Physical quantities in input files: "value unit" names its unit ("60 lb", "90 deg", "1 ms").
// A bare number is never taken as SI: it is refused unless it is zero, dimensionless, or its file
// declares the unit of its kind (`units:`, see DeclaredUnits). Data files (bodies, muscles) declare
// one unit system for all their numbers (UnitSystem). The rule and the unit names: docs/units.md.

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/yaml_node.h"
#include "model/vector3.h"

namespace atb::io {

enum class Dimension {
    Dimensionless,
    Length,
    Mass,
    Time,
    Angle,
    Force,
    Acceleration,
    Torque,
    Rate,
    Velocity,
    AngularVelocity
};

std::string getDimensionName(Dimension d);

// Factor from `unit` to SI for dimension d, or 0 if the unit is unknown for it.
double findUnitFactor(const std::string& unit, Dimension d);

// The dimension and factor of a unit name on its own (as in a function's x_unit); the first
// dimension that knows the name wins, so "g" is an acceleration here and "" dimensionless.
// Returns false if no dimension knows it.
bool findUnit(const std::string& unit, Dimension& d, double& factor);

// "a mass with its unit, e.g. '60 lb' or '27.2 kg'", for messages.
std::string describeExpectedQuantity(Dimension d);

// The units a file declares for its bare numbers: `units: SI`, or some of the base kinds
// `units: {length: in, mass: lb, time: s, force: lbf, angle: deg}`; a derived kind (velocity,
// acceleration, angular velocity, rate, torque) follows when its base kinds are declared.
struct DeclaredUnits {
    std::map<Dimension, double> base;  // factor to SI of each declared base kind

    static DeclaredUnits parse(const YamlNode& units);
    std::optional<double> find(Dimension d) const;  // factor to SI, if declared
};

// The factor to SI of a bare number of kind d in node's file, from the file's `units:`.
std::optional<double> findDeclaredUnit(const YamlNode& node, Dimension d);

// A quantity with its unit, or a bare number under the rule above; InputError otherwise.
double parseQuantity(const YamlNode& node, Dimension d);
// A comma-separated list of quantities given on a command line, e.g. "100,200,256,300ms" or
// "0.1 s, 250 ms": a unit after the last value applies to the values written without one (plain
// numbers are refused otherwise, zero excepted). Throws InputError naming `source_name`, the value
// and why.
std::vector<double> parseQuantityList(const std::string& text, Dimension d,
                                      const std::string& source_name);
// A list of three quantities, e.g. [0.39 in, 0, 5.5 in].
Vector3 parseVector3Quantity(const YamlNode& node, Dimension d);

// The SI unit written by the resolved-experiment writer.
std::string getSIUnitName(Dimension d);

// The base units a data file declares: `units: {length: in, force: lbf, time: s, angle: deg}`.
// Each derived quantity's factor to SI follows from the four. Every kind of `needed` (the kinds
// the file's numbers have) must be declared: a bare number is never taken as SI.
struct UnitSystem {
    double length_m = 1;
    double force_N = 1;
    double time_s = 1;
    double angle_rad = 1;

    static UnitSystem parse(const YamlNode& units, std::initializer_list<Dimension> needed);
    double mass() const;                     // weight given as a force: mass = weight / g0
    double inertia() const;                  // force * time^2 * length
    double torquePerAngle(int power) const;  // force * length / angle^power
    double viscousTorque() const;            // force * length * time / angle
    double torque() const { return force_N * length_m; }
    double angularVelocity() const { return angle_rad / time_s; }
};

// The SI system, as written to resolved files.
std::string describeSIUnitSystem();

}  // namespace atb::io
