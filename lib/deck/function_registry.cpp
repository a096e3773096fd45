#include "deck/function_registry.h"

#include "deck/deck_function.h"

namespace atb::deck {

namespace {

struct UseUnits {
    std::string key;   // e.g. "length->force"
    std::string name;  // suffix when needed
    double x = 1, y = 1;
};

UseUnits getUseUnits(FunctionUse use, const DeckUnits& u) {
    switch (use) {
        case FunctionUse::ContactForce: return {"length->force", "force", u.length(), u.force()};
        case FunctionUse::ContactDamping:
            return {"length->force", "damping", u.length(), u.force()};
        case FunctionUse::ContactRate: return {"velocity->1", "rate", u.velocity(), 1};
        case FunctionUse::ContactFriction: return {"length->1", "friction", u.length(), 1};
        case FunctionUse::BeltForce: return {"1->force", "belt", 1, u.force()};
    }
    return {};
}

}  // namespace

const DeckFunction& FunctionRegistry::getDeckFunction(int number, const CardSource& where,
                                                      const std::string& field) const {
    const auto it = m_context.deck.e.functions.find(number);
    if (it == m_context.deck.e.functions.end())
        failAtField(where, where.first_line, field,
                    "function " + std::to_string(number) + " is not defined on the E cards");
    return it->second;
}

NamedFunction FunctionRegistry::get(int number, FunctionUse use, const CardSource& where,
                                    const std::string& field) {
    const DeckFunction& f = getDeckFunction(number, where, field);
    const UseUnits units = getUseUnits(use, m_context.units);
    const auto key = std::make_pair(number, units.key);
    if (auto it = m_converted.find(key); it != m_converted.end()) return it->second;
    const auto first = m_firstUnits.emplace(number, units.key).first;
    NamedFunction named;
    named.name = "fn" + std::to_string(number) +
                 (makeSlug(f.title).empty() ? "" : "_" + makeSlug(f.title));
    if (first->second != units.key) named.name += "_as_" + units.name;
    const ConvertedFunction converted = convertDeckFunction(f, units.x, units.y);
    named.function = converted.function;
    if (converted.exact)
        m_context.note(NoteKind::Exact, "E functions",
                       "constant, polynomial with its range, or table; held beyond their ends as "
                       "ATB does",
                       f.source);
    else
        m_context.note(NoteKind::Approximated, "E function " + std::to_string(number),
                       converted.approximation, f.source);
    m_context.out.provenance.functions[named.name] = f.source;
    m_converted[key] = named;
    return named;
}

void FunctionRegistry::noteUnused() const {
    for (const auto& [number, f] : m_context.deck.e.functions)
        if (!m_firstUnits.count(number))
            m_context.note(NoteKind::Unsupported, "E functions no converted card uses",
                           "not written (they serve cards left out, or none)", f.source);
}

}  // namespace atb::deck
