#include "plot/run_folder_reader.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>

#include "io/experiment_schema.h"
#include "io/metric_schema.h"
#include "io/muscle_schema.h"
#include "io/output_schema.h"
#include "io/summary_schema.h"
#include "model/enum_names.h"
#include "model/input_error.h"

namespace atb::plot {

namespace fs = std::filesystem;

namespace {

const char* const kRunFiles[] = {"timeseries.csv", "summary.json", "experiment.resolved.yaml"};

void checkFiles(const fs::path& folder, const std::string& what) {
    std::string missing;
    for (const char* name : kRunFiles)
        if (!fs::is_regular_file(folder / name))
            missing += std::string(missing.empty() ? "" : ", ") + name;
    if (!missing.empty())
        throw InputError(
            folder.string() + ": not a complete " + what + " folder: missing " + missing +
            " (atb run writes timeseries.csv, summary.json and experiment.resolved.yaml)");
}

YAML::Node loadYaml(const fs::path& file) {
    try {
        return YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) {
        throw InputError(file.string() + ": cannot be read: " + e.what());
    }
}

// "0.096 s" (a resolved file's SI value with its unit) or a plain number.
double readSeconds(const YAML::Node& node) {
    return std::strtod(node.as<std::string>().c_str(), nullptr);
}

// The key of the metric field (io/metric_schema.h) that holds `member`.
template <class Member>
const std::string& getMetricKey(Member member) {
    return io::getMemberKey(io::getMetricFields(), member);
}

// A metric as the resolved writer writes it (io/metric_schema.h).
MetricMark readMetric(const YAML::Node& m) {
    MetricMark mark;
    mark.name = m[getMetricKey(&MetricSpec::name)].as<std::string>();
    mark.quantity = m[getMetricKey(&MetricSpec::quantity)].as<std::string>();
    if (const YAML::Node at = m[getMetricKey(&MetricSpec::time_s)]) mark.at_s = readSeconds(at);
    if (const YAML::Node peak = m[getMetricKey(&MetricSpec::kind)])
        mark.kind = peak.as<std::string>() == getEnumName(getMetricPeakNames(), MetricKind::Min)
                        ? MetricMark::Kind::PeakMin
                        : MetricMark::Kind::PeakMax;
    if (const YAML::Node when = m[getMetricKey(&io::getConditionFields)]) {
        mark.kind = MetricMark::Kind::When;
        mark.condition_quantity = when[io::getConditionFields().quantity_key].as<std::string>();
        for (const auto& [direction, key] : getCrossingDirectionNames())
            if (when[key]) {
                mark.rises_above = direction == CrossingDirection::RisesAbove;
                mark.threshold = when[key].as<double>();
            }
    }
    if (const YAML::Node relative = m[getMetricKey(&MetricSpec::relative_to_initial)])
        mark.relative_to_initial = relative.as<bool>();
    if (const YAML::Node scale = m[getMetricKey(&MetricSpec::scale)])
        mark.scale = scale.as<double>();
    return mark;
}

// Muscle ids are <muscle>[_<section>]_<r|l>: the resolved musculature gives each its group.
void readMuscleGroups(const YAML::Node& musculature, RunData& run) {
    const std::string& inlineKey = io::getSourceKeys().inline_data;
    const std::string& muscleKey =
        io::getMemberKey(io::getMuscleLabelFields(), &MuscleSpec::muscle);
    const std::string& sectionKey =
        io::getMemberKey(io::getMuscleLabelFields(), &MuscleSpec::section);
    const std::string& groupKey = io::getMemberKey(io::getMuscleLabelFields(), &MuscleSpec::group);
    std::map<std::string, std::string> byName;
    for (const YAML::Node& entry : musculature) {
        const YAML::Node muscles = entry[inlineKey] ? entry[inlineKey][io::getMuscleListKey()]
                                                    : entry[io::getMuscleListKey()];
        for (const YAML::Node& m : muscles) {
            if (!m[muscleKey] || !m[groupKey]) continue;
            const std::string name = m[muscleKey].as<std::string>() +
                                     (m[sectionKey] ? "_" + m[sectionKey].as<std::string>() : "");
            byName[name] = m[groupKey].as<std::string>();
        }
    }
    for (const std::string& column : run.main.columns) {
        if (column.rfind("muscle.", 0) != 0) continue;
        const std::string id = column.substr(7, column.find('.', 7) - 7);
        const auto g = byName.find(id.size() > 2 ? id.substr(0, id.size() - 2) : id);
        if (g != byName.end()) run.muscle_groups[id] = g->second;
    }
}

void readResolvedExperiment(const fs::path& file, RunData& run) {
    const io::ExperimentKeys& keys = io::getExperimentKeys();
    const std::string& angles = io::getOutputKeys().segment_angles;
    const std::string& included =
        io::getMemberKey(io::getSegmentAngleFields(), &SegmentAngleOutput::included);
    const std::string& angleName =
        io::getMemberKey(io::getSegmentAngleFields(), &SegmentAngleOutput::name);
    const YAML::Node e = loadYaml(file);
    try {
        run.name = e[keys.name].as<std::string>();
        for (const YAML::Node& m : e[keys.metrics]) run.metrics.push_back(readMetric(m));
        if (e[keys.outputs] && e[keys.outputs][angles])
            for (const YAML::Node& a : e[keys.outputs][angles])
                if (a[included] && a[included].as<bool>())
                    run.included_angles.push_back(a[angleName].as<std::string>());
        if (e[keys.musculature]) readMuscleGroups(e[keys.musculature], run);
    } catch (const YAML::Exception& x) {
        throw InputError(file.string() +
                         ": not a resolved experiment as atb run writes it: " + x.what());
    }
}

void readComparisons(const fs::path& file, RunData& run) {
    const io::SummaryKeys& keys = io::getSummaryKeys();
    const io::SummaryMetricKeys& metric = io::getSummaryMetricKeys();
    const YAML::Node s = loadYaml(file);
    try {
        if (s[keys.control] && s[keys.control][keys.experiment])
            run.control_name = s[keys.control][keys.experiment].as<std::string>();
        for (const auto& c : s[keys.comparisons]) {
            ComparisonMark mark{c.first.as<std::string>(), "", std::nullopt, ""};
            if (const YAML::Node of = c.second[metric.difference_of])
                mark.difference_of = of.as<std::string>();
            if (const YAML::Node reference = c.second[metric.reference])
                mark.reference = reference.as<double>();
            if (const YAML::Node note = c.second[metric.reference_note])
                mark.reference_note = note.as<std::string>();
            run.comparisons.push_back(mark);
        }
    } catch (const YAML::Exception& x) {
        throw InputError(file.string() + ": not a run summary as atb run writes it: " + x.what());
    }
}

}  // namespace

bool isRunFolder(const std::string& folder) {
    return fs::is_regular_file(fs::path(folder) / "summary.json") ||
           fs::is_regular_file(fs::path(folder) / "timeseries.csv");
}

RunData readRunFolder(const std::string& folder) {
    const fs::path dir(folder);
    checkFiles(dir, "run");
    RunData run;
    run.main = readResultTable((dir / "timeseries.csv").string());
    if (!run.main.hasColumn("time"))
        throw InputError((dir / "timeseries.csv").string() + ": has no 'time' column");
    readResolvedExperiment(dir / "experiment.resolved.yaml", run);
    readComparisons(dir / "summary.json", run);
    if (fs::exists(dir / "control")) {
        checkFiles(dir / "control", "control case");
        run.control = readResultTable((dir / "control" / "timeseries.csv").string());
        if (!run.control->hasColumn("time"))
            throw InputError((dir / "control" / "timeseries.csv").string() +
                             ": has no 'time' column");
        if (run.control_name.empty()) run.control_name = run.name + " control";
    }
    return run;
}

}  // namespace atb::plot
