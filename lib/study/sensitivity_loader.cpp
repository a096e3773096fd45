#include "study/sensitivity_loader.h"

#include <algorithm>

#include "io/did_you_mean.h"
#include "io/folder_name.h"
#include "study/muscle_selector.h"
#include "study/sensitivity_keys.h"

namespace atb::study {

namespace {

std::string parseJoint(const io::YamlNode& node, const Body& body) {
    const std::string name = node.asString();
    if (body.findJoint(name)) return name;
    std::vector<std::string> names;
    for (const Joint& j : body.joints) names.push_back(j.name);
    node.fail("unknown joint" + io::didYouMean(name, names));
}

bool parseTowards(const io::YamlNode& node) {
    const std::string d = node.asString();
    if (d == "away") return false;
    if (d == "towards") return true;
    node.fail("unknown direction" + io::describeUnknownName(d, {"away", "towards"}));
}

// A fraction of the distance from the joint; below 1 so that moving towards the joint never
// reaches or passes it.
double parseFraction(const std::optional<io::YamlNode>& node) {
    return node ? node->asDoubleIn(0, 0.99) : 0.0;
}

std::vector<SensitivityCase> parseCases(const io::YamlNode& node) {
    std::vector<SensitivityCase> cases;
    const SensitivityCaseKeys& keys = getSensitivityCaseKeys();
    for (const io::YamlNode& c : node.elements()) {
        c.checkKeys({keys.id, keys.origin, keys.insertion});
        const io::YamlNode id = c.at(keys.id);
        SensitivityCase sc{id.asString(), parseFraction(c.find(keys.origin)),
                           parseFraction(c.find(keys.insertion))};
        if (const std::optional<std::string> problem = io::findFolderNameProblem(sc.id))
            id.fail(*problem);
        if (sc.id.find_first_of(",\"") != std::string::npos)
            id.fail("the " + keys.id + " is a CSV field: no commas or quotes");
        for (const SensitivityCase& earlier : cases)
            if (earlier.id == sc.id) id.fail("two cases with this " + keys.id);
        cases.push_back(sc);
    }
    if (cases.size() < 2) node.fail("expected at least two cases (one is the control)");
    return cases;
}

std::pair<double, double> parseAngleRange(const io::YamlNode& node) {
    const std::vector<io::YamlNode> ends = node.elements();
    if (ends.size() != 2) node.fail("expected [from, to] in the angle column's units");
    const std::pair<double, double> range{ends[0].asDouble(), ends[1].asDouble()};
    if (range.first == range.second) node.fail("the two ends must differ");
    return range;
}

void parseReference(const io::YamlNode& node, Sensitivity& s) {
    const SensitivityReferenceKeys& keys = getSensitivityReferenceKeys();
    node.checkKeys({keys.average_percent, keys.max_percent, keys.note});
    if (auto a = node.find(keys.average_percent))
        s.reference_average_percent = a->asDoubleIn(0, 1000);
    if (auto m = node.find(keys.max_percent)) s.reference_max_percent = m->asDoubleIn(0, 1000);
    if (auto n = node.find(keys.note)) s.reference_note = n->asString();
}

}  // namespace

Sensitivity parseSensitivity(const io::YamlNode& node, const BaseExperiment& base) {
    const SensitivityKeys& keys = getSensitivityKeys();
    node.checkKeys({keys.joint, keys.muscles, keys.direction, keys.angle, keys.control,
                    keys.angle_range, keys.cases, keys.reference});
    Sensitivity s;
    s.joint = parseJoint(node.at(keys.joint), base.experiment.body);
    const std::optional<io::YamlNode> muscles = node.find(keys.muscles);
    s.muscles = muscles ? parseMuscleSelection(*muscles, base.experiment).ids
                        : getMuscleIds(base.experiment);
    if (auto d = node.find(keys.direction)) s.towards_joint = parseTowards(*d);
    const io::YamlNode angle = node.at(keys.angle);
    checkColumn(angle, base);
    s.angle_column = angle.asString();
    s.cases = parseCases(node.at(keys.cases));
    const io::YamlNode control = node.at(keys.control);
    s.control = control.asString();
    std::vector<std::string> ids;
    for (const SensitivityCase& c : s.cases) ids.push_back(c.id);
    if (std::find(ids.begin(), ids.end(), s.control) == ids.end())
        control.fail("not one of the cases" + io::didYouMean(s.control, ids));
    if (auto r = node.find(keys.angle_range)) s.angle_range = parseAngleRange(*r);
    if (auto r = node.find(keys.reference)) parseReference(*r, s);
    return s;
}

}  // namespace atb::study
