#pragma once
// What the conversion of a deck did with each card: converted exactly, approximated (and how),
// or not converted because the project cannot express it yet (and what physics that needs).
// Notes with the same kind and text are merged, keeping every card they came from.

#include <string>
#include <vector>

#include "deck/card_source.h"

namespace atb::deck {

enum class NoteKind { Exact, Approximated, Unsupported };

struct ConversionNote {
    NoteKind kind = NoteKind::Exact;
    std::string topic;   // what, e.g. "B.4 joint springs with K1 < 0 (E.7 joint functions)"
    std::string detail;  // how it was converted, or what is missing
    std::vector<CardSource> sources;

    // "B.4.a lines 70, 73, 76" (one card label) or "F.1.b line 311; F.3.b line 325".
    std::string describeSources() const;
};

class ConversionReport {
public:
    void add(NoteKind kind, const std::string& topic, const std::string& detail,
             const CardSource& source);
    const std::vector<ConversionNote>& getNotes() const { return m_notes; }
    std::vector<const ConversionNote*> getNotes(NoteKind kind) const;

private:
    std::vector<ConversionNote> m_notes;
};

}  // namespace atb::deck
