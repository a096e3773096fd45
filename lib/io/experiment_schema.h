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

// The control case (`control:`): its name and description and the overrides (path: value) that
// make it from the experiment.
struct ControlKeys {
    std::string name;
    std::string description;
    std::string set;
    std::vector<std::string> getAll() const;
};

// A comparison of the main case with the control (`comparisons:`): the difference of a metric or
// the lag of a quantity (its quantity, until and max_shift), and the report's value with its note.
struct ComparisonKeys {
    std::string name;
    std::string difference;
    std::string lag;
    std::string reference;
    std::string reference_note;
    std::string quantity;
    std::string until;
    std::string max_shift;
    std::vector<std::string> getAll() const;      // of a comparison
    std::vector<std::string> getLagKeys() const;  // of its lag
};

// A reference table (`references:`): its file and the map of its columns to the run's.
struct ReferenceKeys {
    std::string file;
    std::string map;
    std::vector<std::string> getAll() const;
};

// An entry of the experiment's musculature: a muscle file (getSourceKeys), the sides to simulate (a
// side's name, model/enum_names.h, or `both`), the muscles to include and the corrections to apply.
struct MusculatureEntryKeys {
    std::string side;
    std::string include;
    std::string corrections;
    std::string both;                         // the side value for both sides
    std::vector<std::string> getAll() const;  // with the source keys
};

const ExperimentKeys& getExperimentKeys();
const MusculatureEntryKeys& getMusculatureEntryKeys();
// The key of a file's declared units (an experiment, posture, body or muscle file, docs/units.md).
const std::string& getUnitsKey();
const ControlKeys& getControlKeys();
const ComparisonKeys& getComparisonKeys();
const ReferenceKeys& getReferenceKeys();
const EnvironmentKeys& getEnvironmentKeys();
const OutputKeys& getOutputKeys();
const SourceKeys& getSourceKeys();

}  // namespace atb::io
