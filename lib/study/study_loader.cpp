#include "study/study_loader.h"

#include <algorithm>
#include <filesystem>

#include "io/did_you_mean.h"
#include "io/folder_name.h"
#include "io/input_file.h"
#include "io/input_kind.h"
#include "io/yaml_node.h"
#include "model/input_error.h"
#include "study/base_experiment.h"
#include "study/design_loader.h"
#include "study/sensitivity_loader.h"
#include "study/study_keys.h"
#include "study/text_hash.h"

namespace atb::study {

namespace {

bool contains(const std::vector<std::string>& items, const std::string& item) {
    return std::find(items.begin(), items.end(), item) != items.end();
}

void appendUnique(std::vector<std::string>& items, const std::string& item) {
    if (!contains(items, item)) items.push_back(item);
}

}  // namespace

std::string parseName(const io::YamlNode& root) {
    const std::string& key = getStudyKeys().name;
    const std::optional<io::YamlNode> node = root.find(key);
    const std::string name =
        node ? node->asString() : std::filesystem::path(root.file()).stem().string();
    if (const std::optional<std::string> problem = io::findFolderNameProblem(name)) {
        if (node) node->fail(*problem);
        throw InputError(root.file() + ": the file name is the study's folder name (" + *problem +
                         "): give a '" + key + "'");
    }
    return name;
}

std::uint64_t hashBaseFile(const io::YamlNode& baseNode, const std::string& path) {
    try {
        return calcTextHash(io::readInputFile(path));
    } catch (const InputError& e) {
        baseNode.fail(e.what());
    }
}

std::vector<std::string> parseCommonOverrides(const io::YamlNode& node) {
    std::vector<std::string> out;
    for (const auto& [path, value] : node.entries()) out.push_back(path + "=" + value.text());
    return out;
}

namespace {

std::vector<std::string> parseMetrics(const std::optional<io::YamlNode>& node,
                                      const Experiment& base) {
    std::vector<std::string> known;
    for (const MetricSpec& m : base.metrics) known.push_back(m.name);
    if (!node) return known;
    std::vector<std::string> out;
    for (const io::YamlNode& m : node->elements()) {
        const std::string name = m.asString();
        if (!contains(known, name))
            m.fail("not a metric of " + base.name + io::didYouMean(name, known));
        out.push_back(name);
    }
    return out;
}

void parseOutputs(const io::YamlNode& node, const BaseExperiment& base, Study& study) {
    const StudyOutputKeys& keys = getStudyOutputKeys();
    node.checkKeys({keys.per_case, keys.columns});
    if (auto p = node.find(keys.per_case)) study.per_case_outputs = p->asBool();
    if (auto columns = node.find(keys.columns))
        for (const io::YamlNode& c : columns->elements()) {
            checkColumn(c, base);
            appendUnique(study.curve_columns, c.asString());
        }
}

// A sensitivity study always keeps the force of each displaced muscle against the angle.
std::vector<std::string> getSensitivityColumns(const Sensitivity& s) {
    std::vector<std::string> columns{"time", s.angle_column};
    for (const std::string& id : s.muscles) columns.push_back("muscle." + id + ".force");
    return columns;
}

void parseVariation(const io::YamlNode& root, const BaseExperiment& base, Study& study) {
    const StudyKeys& keys = getStudyKeys();
    if (root.has(keys.design) == root.has(keys.sensitivity))
        throw InputError(root.file() + ": a study needs exactly one of '" + keys.design + "' or '" +
                         keys.sensitivity + "'");
    if (auto d = root.find(keys.design)) study.design = parseDesign(*d, base);
    if (auto s = root.find(keys.sensitivity)) {
        study.sensitivity = parseSensitivity(*s, base);
        study.curve_columns = getSensitivityColumns(*study.sensitivity);
    }
}

}  // namespace

std::vector<std::string> applyOwnOverrides(io::YamlNode& root,
                                           const std::vector<std::string>& overrides,
                                           const std::vector<std::string>& own_keys) {
    std::vector<std::string> rest;
    for (const std::string& o : overrides) {
        const std::string first = o.substr(0, o.find_first_of(".[="));
        if (contains(own_keys, first))
            root.applyOverride(o);
        else
            rest.push_back(o);
    }
    return rest;
}

Study loadStudyFile(const std::string& path, const std::vector<std::string>& overrides) {
    io::YamlNode root = io::YamlNode::loadFile(path);
    io::checkInputKind(root, {io::InputKind::Design, io::InputKind::Sensitivity}, "a study");
    const StudyKeys& keys = getStudyKeys();
    const std::vector<std::string> baseOverrides =
        applyOwnOverrides(root, overrides, {keys.design, keys.sensitivity});
    root.checkKeys({keys.name, keys.description, keys.base, keys.set, keys.design, keys.sensitivity,
                    keys.metrics, keys.outputs});
    Study study;
    study.name = parseName(root);
    if (auto d = root.find(keys.description)) study.description = d->asString();
    const io::YamlNode baseNode = root.at(keys.base);
    study.base_file = baseNode.resolveRelativePath(baseNode.asString());
    study.base_text_hash = hashBaseFile(baseNode, study.base_file);
    if (auto set = root.find(keys.set)) study.common_overrides = parseCommonOverrides(*set);
    study.common_overrides.insert(study.common_overrides.end(), baseOverrides.begin(),
                                  baseOverrides.end());
    const BaseExperiment base = loadBaseExperiment(study.base_file, study.common_overrides);
    parseVariation(root, base, study);
    study.metrics = parseMetrics(root.find(keys.metrics), base.experiment);
    if (auto o = root.find(keys.outputs)) parseOutputs(*o, base, study);
    if (!study.curve_columns.empty() && !contains(study.curve_columns, "time"))
        study.curve_columns.insert(study.curve_columns.begin(), "time");
    return study;
}

}  // namespace atb::study
