#include "study/muscle_selector.h"

#include <algorithm>
#include <functional>

#include "io/did_you_mean.h"

namespace atb::study {

namespace {

constexpr char kGroupPrefix[] = "group:";
constexpr char kRegionPrefix[] = "region:";

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

std::vector<std::string> collect(const Experiment& e,
                                 const std::function<std::string(const MuscleSpec&)>& field) {
    std::vector<std::string> out;
    for (const MuscleSpec& m : e.musculature.muscles)
        if (std::find(out.begin(), out.end(), field(m)) == out.end()) out.push_back(field(m));
    return out;
}

// The ids whose `field` equals `value`; fails naming the known values if there are none.
std::vector<std::string> selectBy(const io::YamlNode& node, const Experiment& e,
                                  const std::string& what, const std::string& value,
                                  const std::function<std::string(const MuscleSpec&)>& field) {
    std::vector<std::string> ids;
    for (const MuscleSpec& m : e.musculature.muscles)
        if (field(m) == value) ids.push_back(m.id);
    if (ids.empty())
        node.fail("no muscle of " + e.name + " is in " + what + " '" + value + "'" +
                  io::didYouMean(value, collect(e, field)));
    return ids;
}

std::string parseMuscleId(const io::YamlNode& node, const Experiment& e) {
    const std::string id = node.asString();
    const std::vector<std::string> ids = getMuscleIds(e);
    if (std::find(ids.begin(), ids.end(), id) == ids.end())
        node.fail("not a muscle of " + e.name + io::didYouMean(id, ids) +
                  " (or use all, group:<name>, region:<name>)");
    return id;
}

}  // namespace

std::vector<std::string> getMuscleIds(const Experiment& e) {
    return collect(e, [](const MuscleSpec& m) { return m.id; });
}

MuscleSelection parseMuscleSelection(const io::YamlNode& node, const Experiment& e) {
    MuscleSelection s;
    if (node.isSequence()) {
        s.kind = MuscleSelection::Kind::Muscles;
        for (const io::YamlNode& item : node.elements()) s.ids.push_back(parseMuscleId(item, e));
        if (s.ids.empty()) node.fail("expected at least one muscle");
        return s;
    }
    const std::string text = node.asString();
    if (text == "all") {
        s.ids = getMuscleIds(e);
        if (s.ids.empty()) node.fail(e.name + " has no muscles");
    } else if (startsWith(text, kGroupPrefix)) {
        s.kind = MuscleSelection::Kind::Group;
        s.group = text.substr(sizeof kGroupPrefix - 1);
        s.ids = selectBy(node, e, "group", s.group, [](const MuscleSpec& m) { return m.group; });
    } else if (startsWith(text, kRegionPrefix)) {
        s.kind = MuscleSelection::Kind::Muscles;
        s.ids = selectBy(node, e, "region", text.substr(sizeof kRegionPrefix - 1),
                         [](const MuscleSpec& m) { return m.region; });
    } else {
        s.kind = MuscleSelection::Kind::Muscles;
        s.ids = {parseMuscleId(node, e)};
    }
    return s;
}

}  // namespace atb::study
