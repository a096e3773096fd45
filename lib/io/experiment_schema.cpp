#include "io/experiment_schema.h"

namespace atb::io {

std::vector<std::string> ExperimentKeys::getAll() const {
    return {name,
            description,
            units,
            body,
            posture,
            musculature,
            muscle_parameters,
            voluntary_groups,
            loading,
            environment,
            simulation,
            outputs,
            metrics,
            control,
            comparisons,
            references};
}

std::vector<std::string> EnvironmentKeys::getAll() const {
    return {functions, planes, contacts, segment_contacts, belts, pulse, fixed_segments};
}

std::vector<std::string> OutputKeys::getAll() const {
    return {segments, points,      accelerometers, segment_angles,
            angular,  joint_loads, muscle_moments, sums};
}

std::vector<std::string> ControlKeys::getAll() const { return {name, description, set}; }

std::vector<std::string> ComparisonKeys::getAll() const {
    return {name, difference, lag, reference, reference_note};
}

std::vector<std::string> ComparisonKeys::getLagKeys() const { return {quantity, until, max_shift}; }

std::vector<std::string> ReferenceKeys::getAll() const { return {file, map}; }

std::vector<std::string> MusculatureEntryKeys::getAll() const {
    return {getSourceKeys().file, getSourceKeys().inline_data, side, include, corrections};
}

const MusculatureEntryKeys& getMusculatureEntryKeys() {
    static const MusculatureEntryKeys keys{"side", "include", "corrections", "both"};
    return keys;
}

const std::string& getUnitsKey() {
    static const std::string key = "units";
    return key;
}

const ControlKeys& getControlKeys() {
    static const ControlKeys keys{"name", "description", "set"};
    return keys;
}

const ComparisonKeys& getComparisonKeys() {
    static const ComparisonKeys keys{"name",           "difference", "lag",   "reference",
                                     "reference_note", "quantity",   "until", "max_shift"};
    return keys;
}

const ReferenceKeys& getReferenceKeys() {
    static const ReferenceKeys keys{"file", "map"};
    return keys;
}

const ExperimentKeys& getExperimentKeys() {
    static const ExperimentKeys keys{
        "name",    "description", getUnitsKey(),       "body",
        "posture", "musculature", "muscle_parameters", "voluntary_groups",
        "loading", "environment", "simulation",        "outputs",
        "metrics", "control",     "comparisons",       "references"};
    return keys;
}

const EnvironmentKeys& getEnvironmentKeys() {
    static const EnvironmentKeys keys{"functions", "planes", "contacts",      "segment_contacts",
                                      "belts",     "pulse",  "fixed_segments"};
    return keys;
}

const OutputKeys& getOutputKeys() {
    static const OutputKeys keys{"segments", "points",      "accelerometers", "segment_angles",
                                 "angular",  "joint_loads", "muscle_moments", "sums"};
    return keys;
}

const SourceKeys& getSourceKeys() {
    static const SourceKeys keys{"file", "inline"};
    return keys;
}

}  // namespace atb::io
