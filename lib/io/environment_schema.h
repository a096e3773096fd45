#pragma once
// The fields of the environment's planes, contact laws, unloading blocks, belts, belt points and
// vehicle pulse, one entry each: the key, how it is read (its unit rule, docs/units.md, and its
// bounds, or the argument and value of the function it names) and where it lives. The environment
// loader, the resolved writer and the tests' comparisons go through these lists, so a field is
// added here once; the checks across fields (damping with rate_factor, an end point that cannot
// slip, ...) stay in the loader.

#include <string>
#include <variant>
#include <vector>

#include "io/field_keys.h"
#include "io/quantity.h"
#include "model/environment.h"

namespace atb::io {

// A number: a plain dimensionless one within [lo, hi], an integer (`integer`) or a quantity with
// its unit (`dimension`), at or above lo (above if !lo_inclusive).
template <class T>
struct NumberField {
    std::string key;
    Dimension dimension;
    double lo;
    double hi;
    bool lo_inclusive;
    bool integer;
    double (*get)(const T&);
    void (*set)(T&, double);
};

// The name of a function of `x` giving `y` (environment.functions); belt points also take an
// inline number. A required function is a member of its own, an optional one a std::optional.
template <class T>
struct FunctionField {
    std::string key;
    Dimension x;
    Dimension y;
    bool required;
    std::variant<NamedFunction T::*, std::optional<NamedFunction> T::*> member;

    const NamedFunction* get(const T& owner) const {  // nullptr: not given
        if (auto m = std::get_if<NamedFunction T::*>(&member)) return &(owner.**m);
        const std::optional<NamedFunction>& f = owner.*std::get<1>(member);
        return f ? &*f : nullptr;
    }
    void set(T& owner, const NamedFunction& f) const {
        if (auto m = std::get_if<NamedFunction T::*>(&member))
            owner.** m = f;
        else
            owner.*std::get<1>(member) = f;
    }
};

// A flag that is false unless given.
template <class T>
struct FlagField {
    std::string key;
    bool T::*member;
};

// An F.9 unloading function of the loading function's argument: a factor (R, G: a number or a
// function, values within [0, 1]) or a force (the spike).
struct UnloadingField {
    std::string key;
    bool factor;
    std::optional<NamedFunction> Unloading::*member;
};

// A plane's corners P1, P2, P3 in the order of its `points:` list.
struct PlaneCorner {
    std::string name;
    Vector3 Plane::*member;
};

// A plane's fields in the order they are written; every value of Corners and CornerUnit is read
// and written with the corners (getPlaneCorners), the others are members.
struct PlaneField {
    enum class Kind {
        Name,
        Segment,     // the segment that carries the plane, or the vehicle
        Corners,     // P1, P2, P3 in the plane's unit, or each coordinate with its unit
        CornerUnit,  // the length unit of the corners
        Flag,
        EdgeRule,  // a bounded plane's edge rule (model/enum_names.h)
    };
    std::string key;
    Kind kind;
    bool required;
    std::variant<std::monostate, std::string Plane::*, bool Plane::*, PlaneEdgeRule Plane::*,
                 const std::vector<PlaneCorner>& (*)()>
        member;
};

// A direction: a vector that must not be zero, kept as its unit vector.
template <class T>
struct DirectionField {
    std::string key;
    Vector3 T::*member;
};

// The keys of a function of environment.functions: its kinds (exactly one is given), a half sine's
// peak and duration, a polynomial's range, the units of its argument and value, and a note for the
// reader.
struct FunctionKeys {
    std::string constant;
    std::string table;
    std::string quadratic_table;
    std::string polynomial;
    std::string half_sine;
    std::string peak;
    std::string duration;
    std::string range;
    std::string x_unit;
    std::string y_unit;
    std::string note;
    std::vector<std::string> getAll() const;  // the keys of the function's own map
};

// The keys that say what a contact's force law acts between: a plane and its segments (each one
// contact), or two segments.
struct ContactKeys {
    std::string plane;
    std::string segments;
    std::string segment;
    std::string other_segment;
};

// A belt's name, the length unit of its points and its list of points.
struct BeltKeys {
    std::string name;
    std::string unit;
    std::string points;
};

const FunctionKeys& getFunctionKeys();
const ContactKeys& getContactKeys();
const BeltKeys& getBeltKeys();
// The F.9 unloading block (getUnloadingFields) of a contact or belt.
const std::string& getUnloadingKey();
const std::vector<PlaneCorner>& getPlaneCorners();
const std::vector<PlaneField>& getPlaneFields();
const std::vector<FunctionField<ContactLaw>>& getContactLawFunctionFields();
const std::vector<NumberField<ContactLaw>>& getContactLawNumberFields();
const std::vector<UnloadingField>& getUnloadingFields();
const std::vector<FunctionField<Belt>>& getBeltFunctionFields();
const std::vector<NumberField<Belt>>& getBeltNumberFields();
const std::vector<FunctionField<BeltPoint>>& getBeltPointFunctionFields();
const std::vector<FlagField<BeltPoint>>& getBeltPointFlagFields();
const std::vector<DirectionField<VehiclePulse>>& getPulseDirectionFields();
const std::vector<FunctionField<VehiclePulse>>& getPulseFunctionFields();

}  // namespace atb::io
