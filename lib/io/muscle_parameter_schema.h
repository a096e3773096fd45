#pragma once
// The numeric per-muscle parameters (muscle files' defaults and muscles, experiments'
// muscle_parameters), one entry each: the key, the kind of quantity (the unit a bare number needs,
// docs/units.md), the bounds and where the value lives in MuscleSpec. The loader, the resolved
// writer and the tests' comparisons all go through this list, so a parameter is added here once.

#include <optional>
#include <string>
#include <vector>

#include "io/quantity.h"
#include "model/musculature.h"

namespace atb::io {

struct MuscleNumberField {
    std::string key;
    Dimension dimension;
    // Dimensionless: the value must lie within [lo, hi]. Dimensional: above lo (at or above if
    // lo_inclusive), else the error `bound_message`.
    double lo;
    double hi;
    bool lo_inclusive;
    std::string bound_message;
    std::optional<double> (*get)(const MuscleSpec&);  // none: not set (an optional parameter)
    void (*set)(MuscleSpec&, double);
    bool written;  // false for fscale_factor, folded into FSCALE before anything is written
};

const std::vector<MuscleNumberField>& getMuscleNumberFields();

// The parameters given beside the numeric ones: the muscle model's variant (model/enum_names.h)
// and whether the muscle starts recruited.
struct MuscleModelKeys {
    std::string variant;
    std::string start_recruited;
};

const MuscleModelKeys& getMuscleModelKeys();

// The parts of an experiment's muscle_parameters: for all muscles, per group name and per muscle
// id, applied in this order.
struct MuscleParameterPartKeys {
    std::string all;
    std::string groups;
    std::string muscles;
    std::vector<std::string> getAll() const;
};

const MuscleParameterPartKeys& getMuscleParameterParts();

}  // namespace atb::io
