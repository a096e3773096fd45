#pragma once
// A converted deck as the project's YAML experiment: the document io::writeResolvedExperiment
// writes (which `atb run` accepts and loads back to the same Experiment), headed by what was
// converted exactly, approximated or left out, with the deck card and line of each item as a
// trailing comment, so a user can find every value again.

#include <string>

#include "deck/deck_converter.h"

namespace atb::deck {

std::string writeDeckExperimentYaml(const DeckConversion& conversion);

// The first bytes of every such document: atb import-deck replaces an existing file only if it
// begins with them.
inline const std::string kDeckExperimentSignature = "# Converted by atb import-deck from";

// The header alone: one "#" line per note, wrapped at 100 columns.
std::string formatConversionHeader(const DeckConversion& conversion);

}  // namespace atb::deck
