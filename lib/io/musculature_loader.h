#pragma once
// muscles/*.yaml -> MuscleSpecs (SI), mirrored to the side asked for, with the experiment's
// choice of muscles, corrections and parameter overrides applied.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/quantity.h"
#include "io/yaml_node.h"
#include "model/body.h"
#include "model/musculature.h"

namespace atb::io {

// One musculature entry of an experiment.
struct MuscleFileSelection {
    std::vector<Side> sides{Side::Right};
    // Full ids; none given = every muscle of the chosen sides, an empty list = no muscle.
    std::optional<std::vector<std::string>> include;
    std::map<std::string, std::vector<std::string>> corrections;  // muscle id -> correction names
};

// Reads one muscle file (its published side, mirrored as asked) and returns the selected
// muscles and the file's groups. Errors name the file, line and field.
Musculature loadMuscleFile(const YamlNode& root, const Body& body,
                           const MuscleFileSelection& selection, const YamlNode& selectionNode);

// Applies `muscle_parameters: {all: {...}, groups: {name: {...}}, muscles: {id: {...}}}`.
void applyMuscleParameters(const YamlNode& node, Musculature& musculature);

// FSCALE x fscale_factor for every muscle, once all parameter layers are applied (the factor is
// then 1, so a resolved file, which writes FSCALE, reads back the same).
void foldFscaleFactors(Musculature& musculature);

// The per-muscle keys shared by muscle files and experiment overrides; plain numbers are in `u`
// (the muscle file's units) or, without one (experiments), follow parseQuantity's rule; values
// with a unit name are converted from it.
void parseMuscleParameters(const YamlNode& node, MuscleSpec& spec, const UnitSystem* u);
const std::vector<std::string>& getMuscleParameterKeys();

std::string getSideSuffix(Side side);

}  // namespace atb::io
