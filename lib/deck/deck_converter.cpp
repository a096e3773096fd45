#include "deck/deck_converter.h"

#include <cctype>

#include "deck/conversion_steps.h"

namespace atb::deck {

std::string ConversionContext::getSegmentName(int number, const CardSource& where,
                                              const std::string& field,
                                              const std::string& vehicle_name) const {
    const int count = deck.b.segment_count;
    if (number >= 1 && number <= count) return deck.b.segments[number - 1].name;
    if (number == count + 1 && !vehicle_name.empty()) return vehicle_name;
    failAtField(
            where, where.first_line, field,
            "segment " + std::to_string(number) + " is not a body segment 1.." +
                    std::to_string(count) +
                    (vehicle_name.empty() ? "" : " or the vehicle " + std::to_string(count + 1)));
}

std::string makeSlug(const std::string& title) {
    std::string slug;
    for (char ch : title) {
        const unsigned char u = static_cast<unsigned char>(ch);
        if (std::isalnum(u))
            slug += static_cast<char>(std::tolower(u));
        else if (!slug.empty() && slug.back() != '_')
            slug += '_';
    }
    while (!slug.empty() && slug.back() == '_') slug.pop_back();
    return slug;
}

std::string makeExperimentName(const std::string& deck_path) {
    const std::size_t slash = deck_path.find_last_of("/\\");
    std::string stem = slash == std::string::npos ? deck_path : deck_path.substr(slash + 1);
    const std::size_t dot = stem.find_last_of('.');
    if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    for (char& ch : stem)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
    return stem.empty() ? "deck" : stem;
}

DeckConversion convertDeck(const Deck& deck, const std::string& name,
                           const ConversionOptions& options) {
    DeckConversion out;
    const ConversionContext c{deck, DeckUnits(deck.a), out, options};
    out.experiment.name = name;
    convertSettings(c);
    convertBody(c);
    convertPosture(c);
    convertEnvironment(c);
    convertMusculature(c);
    convertOutputs(c);
    return out;
}

}  // namespace atb::deck
