#include "deck/conversion_report.h"

#include <algorithm>

namespace atb::deck {

namespace {

std::string formatLines(const CardSource& s) {
    std::string text = std::to_string(s.first_line);
    if (s.last_line > s.first_line) text += "-" + std::to_string(s.last_line);
    return text;
}

}  // namespace

// Runs of the same card label share it: "B.4.a lines 70, 73; F.1.b line 311".
std::string ConversionNote::describeSources() const {
    std::vector<CardSource> sources = this->sources;
    std::stable_sort(sources.begin(), sources.end(), [](const CardSource& a, const CardSource& b) {
        return a.first_line < b.first_line;
    });
    std::string text;
    for (std::size_t i = 0; i < sources.size();) {
        std::size_t end = i + 1;
        while (end < sources.size() && sources[end].card == sources[i].card) ++end;
        const bool several = end - i > 1 || sources[i].last_line > sources[i].first_line;
        text += (text.empty() ? "" : "; ") + sources[i].card + (several ? " lines " : " line ");
        for (std::size_t k = i; k < end; ++k)
            text += (k == i ? "" : ", ") + formatLines(sources[k]);
        i = end;
    }
    return text;
}

void ConversionReport::add(NoteKind kind, const std::string& topic, const std::string& detail,
                           const CardSource& source) {
    for (ConversionNote& n : m_notes) {
        if (n.kind != kind || n.topic != topic || n.detail != detail) continue;
        const auto same = [&](const CardSource& s) {
            return s.card == source.card && s.first_line == source.first_line;
        };
        if (std::none_of(n.sources.begin(), n.sources.end(), same)) n.sources.push_back(source);
        return;
    }
    m_notes.push_back({kind, topic, detail, {source}});
}

std::vector<const ConversionNote*> ConversionReport::getNotes(NoteKind kind) const {
    std::vector<const ConversionNote*> out;
    for (const ConversionNote& n : m_notes)
        if (n.kind == kind) out.push_back(&n);
    return out;
}

}  // namespace atb::deck
