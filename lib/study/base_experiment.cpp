#include "study/base_experiment.h"

#include <algorithm>

#include "io/did_you_mean.h"
#include "io/experiment_loader.h"
#include "model/input_error.h"
#include "sim/model_system.h"
#include "sim/output_sampler.h"

namespace atb::study {

BaseExperiment loadBaseExperiment(const std::string& file,
                                  const std::vector<std::string>& overrides) {
    io::YamlNode root = io::YamlNode::loadFile(file);
    for (const std::string& o : overrides) root.applyOverride(o);
    BaseExperiment base{file, overrides, root, io::loadExperiment(root), {}};
    // The columns exist only once the system is assembled; building it is cheap next to a run.
    const sim::ModelSystem model(base.experiment);
    base.columns = sim::OutputSampler(model).getColumns();
    return base;
}

std::optional<std::string> findLoadError(const BaseExperiment& base,
                                         const std::vector<std::string>& extra_overrides) {
    std::vector<std::string> all = base.overrides;
    all.insert(all.end(), extra_overrides.begin(), extra_overrides.end());
    try {
        io::loadExperimentFile(base.file, all);
    } catch (const InputError& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

void checkColumn(const io::YamlNode& node, const BaseExperiment& base) {
    const std::string column = node.asString();
    if (std::find(base.columns.begin(), base.columns.end(), column) == base.columns.end())
        node.fail("not a time-series column of " + base.experiment.name +
                  io::didYouMean(column, base.columns));
}

}  // namespace atb::study
