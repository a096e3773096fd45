#pragma once
// The sections of an experiment file and of its `environment:` and `outputs:`, one key each in the
// order the loader lists them, and the keys of a body's or muscle file's source. The experiment and
// environment loaders, the resolved writer and the deck annotator's comment paths go through these,
// so a section is named here once; what a section holds is in its own field lists (the other
// *_schema.h).

#include <string>
#include <vector>

namespace atb::io {

struct ExperimentKeys {
    std::string name;
    std::string description;
    std::string units;
    std::string body;
    std::string posture;
    std::string musculature;
    std::string muscle_parameters;
    std::string voluntary_groups;
    std::string loading;
    std::string environment;
    std::string simulation;
    std::string outputs;
    std::string metrics;
    std::string control;
    std::string comparisons;
    std::string references;
    std::vector<std::string> getAll() const;
};

struct EnvironmentKeys {
    std::string functions;
    std::string planes;
    std::string contacts;
    std::string segment_contacts;
    std::string belts;
    std::string pulse;
    std::string fixed_segments;
    std::vector<std::string> getAll() const;
};

struct OutputKeys {
    std::string segments;
    std::string points;
    std::string accelerometers;
    std::string segment_angles;
    std::string angular;
    std::string joint_loads;
    std::string muscle_moments;
    std::string sums;
    std::vector<std::string> getAll() const;
};

// The keys of the source of the body and of each muscle file: a file (relative to the
// experiment), or its data inline.
struct SourceKeys {
    std::string file;
    std::string inline_data;
};

const ExperimentKeys& getExperimentKeys();
const EnvironmentKeys& getEnvironmentKeys();
const OutputKeys& getOutputKeys();
const SourceKeys& getSourceKeys();

}  // namespace atb::io
