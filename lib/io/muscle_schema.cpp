#include "io/muscle_schema.h"

#include "io/experiment_schema.h"

namespace atb::io {

const PathPointKeys& getPathPointKeys() {
    static const PathPointKeys keys{"segment", "point"};
    return keys;
}

const MuscleForceField& getMuscleForceField() {
    static const MuscleForceField field{"fscale", 0, 1e9, &MuscleSpec::fscale_N};
    return field;
}

const std::vector<LabelField<MuscleSpec>>& getMuscleLabelFields() {
    using M = MuscleSpec;
    static const std::vector<LabelField<M>> fields{
        {"muscle", true, &M::muscle},           {"section", false, &M::section},
        {"table_row", false, std::monostate{}}, {"group", false, &M::group},
        {"note", false, &M::note, false, true},
    };
    return fields;
}

const std::string& getMuscleListKey() {
    static const std::string key = "muscles";
    return key;
}

std::vector<std::string> MuscleFileKeys::getAll() const {
    return {region, table, source, units, side, defaults, groups};
}

const MuscleFileKeys& getMuscleFileKeys() {
    static const MuscleFileKeys keys{"region", "table",    "source", getUnitsKey(),
                                     "side",   "defaults", "groups"};
    return keys;
}

const CorrectionKeys& getCorrectionKeys() {
    static const CorrectionKeys keys{"corrections", "name", "reason"};
    return keys;
}

const std::vector<LabelField<MuscleGroup>>& getMuscleGroupLabelFields() {
    using G = MuscleGroup;
    static const std::vector<LabelField<G>> fields{
        {"name", true, &G::name},
        {"action", false, std::monostate{}},
        {"antagonists", false, &G::antagonists},
    };
    return fields;
}

const std::vector<MusclePathField>& getMusclePathFields() {
    using P = MusclePathField::Place;
    static const std::vector<MusclePathField> fields{
        {"origin", P::Origin},
        {"via", P::Via},
        {"insertion", P::Insertion},
    };
    return fields;
}

}  // namespace atb::io
