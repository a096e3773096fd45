#include "fit/best_experiment.h"

#include <filesystem>

#include "fit/evaluator.h"
#include "io/experiment_schema.h"
#include "io/yaml_node.h"

namespace atb::fit {

namespace fs = std::filesystem;

namespace {

// path=<the file `node` names, relative to `folder`>, or nothing if the node is absent.
void rebaseFile(io::YamlNode& root, const std::optional<io::YamlNode>& node,
                const std::string& path, const std::string& folder) {
    if (!node) return;
    const fs::path file = fs::absolute(node->resolveRelativePath(node->asString()));
    root.applyOverride(path + "=" + fs::relative(file, fs::absolute(folder)).generic_string());
}

// The body's, the posture's and each muscle file's `file:` (io::SourceKeys).
void rebaseFiles(io::YamlNode& root, const std::string& folder) {
    const io::ExperimentKeys& keys = io::getExperimentKeys();
    const std::string& file = io::getSourceKeys().file;
    for (const std::string& section : {keys.body, keys.posture})
        if (auto s = root.find(section))
            rebaseFile(root, s->find(file), section + "." + file, folder);
    if (auto musculature = root.find(keys.musculature)) {
        const std::vector<io::YamlNode> entries = musculature->elements();
        for (std::size_t i = 0; i < entries.size(); ++i)
            rebaseFile(root, entries[i].find(file),
                       keys.musculature + "[" + std::to_string(i) + "]." + file, folder);
    }
}

}  // namespace

std::string makeBestExperiment(const FitProblem& problem, const std::vector<double>& x,
                               const std::string& folder) {
    io::YamlNode root = io::YamlNode::loadFile(problem.base_file);
    rebaseFiles(root, folder);
    std::string header = "# The best point of `atb fit " + problem.file + "` (fit " + problem.name +
                         "), written by atb fit.\n# Base experiment: " + problem.base_file +
                         "; these values differ from it:\n";
    std::vector<std::string> changes = problem.common_overrides;
    const std::vector<std::string> fitted = makeParameterOverrides(problem, x);
    for (const std::string& o : changes) header += "#   " + o + "   (the fit's set:)\n";
    for (const std::string& o : fitted) header += "#   " + o + "   (fitted)\n";
    changes.insert(changes.end(), fitted.begin(), fitted.end());
    changes.push_back(io::getExperimentKeys().name + "=" + problem.name + "_best");
    for (const std::string& o : changes) root.applyOverride(o);
    return header + root.dump();
}

}  // namespace atb::fit
