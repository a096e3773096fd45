#pragma once
// The fields of a muscle in a muscle file besides its parameters (muscle_parameter_schema.h): its
// names and note, its FSCALE and its path of points fixed in segments (origin, via points,
// insertion), one entry each: the key, whether it is required (or its bounds) and where it lives.
// The musculature loader, the resolved writer and the tests' comparisons go through these lists, so
// a field is added here once; the corrections and the mirroring stay in the loader.

#include <string>
#include <vector>

#include "io/label_field.h"
#include "model/musculature.h"

namespace atb::io {

// A part of MuscleSpec::path, listed in path order: its first point, the points between (an
// optional list) or its last.
struct MusclePathField {
    enum class Place { Origin, Via, Insertion };
    std::string key;
    Place place;
};

// The keys of a path point (belt points add theirs): the segment it is fixed in ("ground" for
// Ground in a muscle file) and its position in that segment, a length.
struct PathPointKeys {
    std::string segment;
    std::string position;
};

const PathPointKeys& getPathPointKeys();

// FSCALE, the maximum isometric force: a plain number in the muscle file's force unit whose value
// as written lies within [lo, hi] (a correction may replace it).
struct MuscleForceField {
    std::string key;
    double lo;
    double hi;
    double MuscleSpec::*member;
};

const MuscleForceField& getMuscleForceField();

// The muscle's name, section, group and note; `table_row` is accepted and not kept.
const std::vector<LabelField<MuscleSpec>>& getMuscleLabelFields();
const std::vector<MusclePathField>& getMusclePathFields();
// A functional group's name and antagonists; `action` is accepted and not kept.
const std::vector<LabelField<MuscleGroup>>& getMuscleGroupLabelFields();
// The key of a muscle file's list of muscles.
const std::string& getMuscleListKey();

// The keys of a muscle file's top level besides its muscles, in the order the loader lists them:
// the region its muscles belong to, `table` and `source` (accepted as notes for the reader and not
// kept), its units, the side its points are published for, the defaults of its muscles'
// parameters and its functional groups.
struct MuscleFileKeys {
    std::string region;
    std::string table;
    std::string source;
    std::string units;
    std::string side;
    std::string defaults;
    std::string groups;
    std::vector<std::string> getAll() const;
};
const MuscleFileKeys& getMuscleFileKeys();

// A muscle's published alternatives (under `list`), which an experiment chooses by name: each has
// its name and a reason (required, and not kept) beside the FSCALE and path ends it replaces.
struct CorrectionKeys {
    std::string list;
    std::string name;
    std::string reason;
};
const CorrectionKeys& getCorrectionKeys();

}  // namespace atb::io
