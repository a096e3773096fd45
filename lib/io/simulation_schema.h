#pragma once
// The numeric fields of `simulation:` (SimulationSettings and its RunLimits), one entry each:
// the key, how it is read (which gives its unit rule, docs/units.md, and its bounds) and where it
// lives. The loader, the resolved writer and the tests' comparisons go through this list; the
// integrator is an enum (model/enum_names.h) and the checks across fields stay in the loader.

#include <string>
#include <vector>

#include "model/experiment.h"

namespace atb::io {

struct SimulationField {
    enum class Kind { PositiveTime, NonNegativeTime, Number, Count };
    std::string key;
    Kind kind;
    double lo;  // Number and Count: the value lies within [lo, hi]
    double hi;
    double (*get)(const SimulationSettings&);
    void (*set)(SimulationSettings&, double);
    bool (*isWritten)(const SimulationSettings&);  // nullptr: always
};

const std::vector<SimulationField>& getSimulationFields();

// The integrator's key and the keys of the fields that the checks across fields and the run's
// limits name (the field list takes its keys from here).
struct SimulationKeys {
    std::string integrator;
    std::string duration;
    std::string output_interval;
    std::string fixed_step;
    std::string step_floor;
    std::string max_wall_time;
    std::string max_steps;
    std::string min_step;
    std::string max_output_rows;
};

const SimulationKeys& getSimulationKeys();
// The path of a field of `simulation:` in an experiment (as --set takes it), for messages.
std::string getSimulationPath(const std::string& key);

}  // namespace atb::io
