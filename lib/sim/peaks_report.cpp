#include "sim/peaks_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/summary_schema.h"

namespace atb::sim {

using io::JsonValue;

namespace {

// The rows the terminal shows per kind: the largest peaks, and every one at an edge of the run.
constexpr std::size_t kShownContacts = 5;
constexpr std::size_t kShownMuscles = 3;

JsonValue makePeakJson(const Peak& p) {
    const io::SummaryPeakKeys& k = io::getSummaryPeakKeys();
    const io::SummaryMetricKeys& m = io::getSummaryMetricKeys();
    JsonValue::Object o{{k.name, p.name},     {k.quantity, p.column},
                        {m.value, p.value},   {m.unit, p.unit},
                        {k.time_s, p.time_s}, {m.peak_at, getPeakPlaceName(p.place)}};
    if (p.place != PeakPlace::Inside) o.emplace_back(m.note, describePeakPlace(p.place));
    return JsonValue(std::move(o));
}

JsonValue makePeakList(const std::vector<Peak>& peaks) {
    JsonValue::Array a;
    for (const Peak& p : peaks) a.push_back(makePeakJson(p));
    return JsonValue(std::move(a));
}

JsonValue makeDisplacementJson(const Displacement& d) {
    const io::SummaryPeakKeys& k = io::getSummaryPeakKeys();
    const io::SummaryMetricKeys& m = io::getSummaryMetricKeys();
    JsonValue::Object o{{k.segment, d.segment},
                        {k.quantity, d.columns + " from the first sample"},
                        {m.unit, "m"},
                        {k.peak, d.peak_m},
                        {k.peak_time_s, d.peak_time_s},
                        {m.peak_at, getPeakPlaceName(d.peak_place)}};
    if (d.peak_place != PeakPlace::Inside) o.emplace_back(m.note, describePeakPlace(d.peak_place));
    o.emplace_back(k.final, d.final_m);
    o.emplace_back(k.final_xyz, JsonValue(JsonValue::Array{d.final_xyz_m[0], d.final_xyz_m[1],
                                                           d.final_xyz_m[2]}));
    o.emplace_back(k.final_time_s, d.final_time_s);
    return JsonValue(std::move(o));
}

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string pad(const std::string& s, std::size_t width) {
    return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string formatRow(const std::string& label, std::size_t width, const std::string& value,
                      double time_s, const std::string& note) {
    std::string row =
        "  " + pad(label, width) + pad(value, 11) + pad(format("%g ms", 1000 * time_s), 10);
    row += note;
    while (!row.empty() && row.back() == ' ') row.pop_back();
    return row + "\n";
}

std::string formatValue(const Peak& p) {
    return format(p.unit == "g" ? "%.3g" : "%.4g", p.value) + " " + p.unit;
}

// The names of those of `peaks` that `pick` selects, comma-separated.
template <class Pick>
std::string joinNames(const std::vector<const Peak*>& peaks, Pick pick) {
    std::string names;
    for (const Peak* p : peaks)
        if (pick(*p)) names += (names.empty() ? "" : ", ") + p->name;
    return names;
}

// A row for each of the `shown` largest peaks; of the others, one line per place naming those at
// an edge of the run or constant throughout (a contact never touched), and a count of the rest.
std::string formatKind(const std::string& kind, const std::string& kinds,
                       const std::vector<Peak>& peaks, std::size_t shown, std::size_t width) {
    std::vector<const Peak*> byValue;
    for (const Peak& p : peaks) byValue.push_back(&p);
    std::stable_sort(byValue.begin(), byValue.end(), [](const Peak* a, const Peak* b) {
        return (a->place != PeakPlace::Constant && b->place == PeakPlace::Constant) ||
               ((a->place == PeakPlace::Constant) == (b->place == PeakPlace::Constant) &&
                a->value > b->value);
    });
    std::string out;
    std::vector<const Peak*> rest;
    for (const Peak* p : byValue) {
        if (p->place == PeakPlace::Constant || shown == 0) {
            rest.push_back(p);
            continue;
        }
        out += formatRow(kind + " " + p->name, width, formatValue(*p), p->time_s,
                         describePeakPlace(p->place));
        --shown;
    }
    const std::pair<std::string, std::string> lines[] = {
        {describePeakPlace(PeakPlace::FirstSample),
         joinNames(rest, [](const Peak& p) { return p.place == PeakPlace::FirstSample; })},
        {describePeakPlace(PeakPlace::LastSample),
         joinNames(rest, [](const Peak& p) { return p.place == PeakPlace::LastSample; })},
        {"zero throughout",
         joinNames(rest,
                   [](const Peak& p) { return p.place == PeakPlace::Constant && p.value == 0; })},
        {describePeakPlace(PeakPlace::Constant),
         joinNames(rest,
                   [](const Peak& p) { return p.place == PeakPlace::Constant && p.value != 0; })},
    };
    for (const auto& [place, names] : lines)
        if (!names.empty()) out += "  " + kinds + " " + place + ": " + names + "\n";
    const auto inside = std::count_if(rest.begin(), rest.end(),
                                      [](const Peak* p) { return p->place == PeakPlace::Inside; });
    if (inside > 0)
        out += "  (" + std::to_string(inside) + " more " + (inside == 1 ? kind : kinds) +
               " in summary.json)\n";
    return out;
}

std::string formatDisplacement(const Displacement& d, std::size_t width) {
    const std::string final = "final " + format("%.0f mm", 1000 * d.final_m) + " (x " +
                              format("%.0f", 1000 * d.final_xyz_m[0]) + ", y " +
                              format("%.0f", 1000 * d.final_xyz_m[1]) + ", z " +
                              format("%.0f", 1000 * d.final_xyz_m[2]) + ")";
    const std::string place = describePeakPlace(d.peak_place);
    return formatRow("head (" + d.segment + ") displacement", width,
                     format("%.4g mm", 1000 * d.peak_m), d.peak_time_s,
                     place.empty() ? final : place + "; " + final);
}

}  // namespace

JsonValue makePeaksJson(const RunPeaks& peaks) {
    const io::SummaryPeakKeys& k = io::getSummaryPeakKeys();
    JsonValue::Object o{{k.belts, makePeakList(peaks.belts)},
                        {k.plane_contacts, makePeakList(peaks.plane_contacts)},
                        {k.segment_contacts, makePeakList(peaks.segment_contacts)},
                        {k.accelerometers, makePeakList(peaks.accelerometers)},
                        {k.muscles, makePeakList(peaks.muscles)}};
    o.emplace_back(k.head_displacement,
                   peaks.head ? makeDisplacementJson(*peaks.head) : JsonValue());
    return JsonValue(std::move(o));
}

std::string formatPeaks(const RunPeaks& peaks) {
    std::vector<Peak> contacts = peaks.plane_contacts;
    contacts.insert(contacts.end(), peaks.segment_contacts.begin(), peaks.segment_contacts.end());
    std::size_t width = 30;  // the labels' column: "<kind> <name>"
    for (const std::vector<Peak>* kind :
         {&peaks.belts, static_cast<const std::vector<Peak>*>(&contacts), &peaks.accelerometers,
          &peaks.muscles})
        for (const Peak& p : *kind) width = std::max(width, p.name.size() + 10);
    std::string rows = formatKind("belt", "belts", peaks.belts, peaks.belts.size(), width) +
                       formatKind("contact", "contacts", contacts, kShownContacts, width) +
                       formatKind("accel", "accelerometers", peaks.accelerometers,
                                  peaks.accelerometers.size(), width) +
                       (peaks.head ? formatDisplacement(*peaks.head, width) : "") +
                       formatKind("muscle", "muscles", peaks.muscles, kShownMuscles, width);
    if (rows.empty()) return "";
    return "  " + pad("peak", width) + pad("value", 11) + "at\n" + rows;
}

}  // namespace atb::sim
