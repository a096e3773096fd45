#include "study/design_loader.h"

#include <algorithm>

#include "io/did_you_mean.h"
#include "io/enum_parse.h"
#include "io/experiment_schema.h"
#include "io/muscle_parameter_schema.h"
#include "io/musculature_loader.h"
#include "study/design_keys.h"
#include "study/design_kind_names.h"
#include "study/muscle_selector.h"

namespace atb::study {

namespace {

DesignKind parseKind(const io::YamlNode& node) {
    return io::parseEnum(node, getDesignKindNames(), "design kind");
}

}  // namespace

std::uint64_t parseSeed(const io::YamlNode& node) {
    const std::string text = node.asString();
    std::size_t used = 0;
    unsigned long long seed = 0;
    try {
        seed = std::stoull(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || text.front() == '-')
        node.fail("expected a whole number >= 0");
    return seed;
}

namespace {

// The shorthand's paths: one layer of muscle_parameters for all or a group, else one per muscle.
std::vector<std::string> makeParameterPaths(const std::string& parameter,
                                            const MuscleSelection& s) {
    const io::MuscleParameterPartKeys& parts = io::getMuscleParameterParts();
    const std::string layer = io::getExperimentKeys().muscle_parameters + ".";
    if (s.kind == MuscleSelection::Kind::All) return {layer + parts.all + "." + parameter};
    if (s.kind == MuscleSelection::Kind::Group)
        return {layer + parts.groups + "." + s.group + "." + parameter};
    std::vector<std::string> paths;
    for (const std::string& id : s.ids)
        paths.push_back(layer + parts.muscles + "." + id + "." + parameter);
    return paths;
}

// The default column name's muscle part, e.g. all, group:elbow_flexors, brachialis_r+biceps_r.
std::string describeSelection(const std::optional<io::YamlNode>& muscles) {
    if (!muscles) return "all";
    if (!muscles->isSequence()) return muscles->asString();
    std::string joined;
    for (const std::string& id : muscles->asStringList())
        joined += (joined.empty() ? "" : "+") + id;
    return joined;
}

}  // namespace

void parseFactorTarget(const io::YamlNode& node, const BaseExperiment& base, Factor& f) {
    const FactorKeys& keys = getFactorKeys();
    if (node.has(keys.path) == node.has(keys.parameter))
        node.fail("a factor needs exactly one of '" + keys.path + "' or '" + keys.parameter + "'");
    if (auto path = node.find(keys.path)) {
        f.paths =
            path->isSequence() ? path->asStringList() : std::vector<std::string>{path->asString()};
        if (f.paths.empty()) path->fail("expected at least one path");
        if (node.has(keys.muscles))
            node.at(keys.muscles)
                .fail("'" + keys.muscles + "' goes with '" + keys.parameter + "', not '" +
                      keys.path + "'");
        f.name = f.paths.front();
        if (f.paths.size() > 1 && !node.has(keys.name))
            node.fail("a factor with several paths needs a '" + keys.name + "'");
        return;
    }
    const io::YamlNode parameter = node.at(keys.parameter);
    f.name = parameter.asString();
    const std::vector<std::string>& parameters = io::getMuscleParameterKeys();
    if (std::find(parameters.begin(), parameters.end(), f.name) == parameters.end())
        parameter.fail("unknown muscle parameter" + io::didYouMean(f.name, parameters));
    const std::optional<io::YamlNode> muscles = node.find(keys.muscles);
    const MuscleSelection selection =
        muscles ? parseMuscleSelection(*muscles, base.experiment) : MuscleSelection{};
    f.paths = makeParameterPaths(f.name, selection);
    f.name += "[" + describeSelection(muscles) + "]";
}

std::pair<double, std::string> parseNumberAndUnit(const io::YamlNode& node) {
    const std::string text = node.asString();
    const std::size_t space = text.find(' ');
    const std::string number = text.substr(0, space);
    std::size_t used = 0;
    double value = 0;
    try {
        value = std::stod(number, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != number.size()) node.fail("expected a number, optionally with a unit");
    const std::size_t unit =
        space == std::string::npos ? text.size() : text.find_first_not_of(' ', space);
    return {value, text.substr(std::min(unit, text.size()))};
}

namespace {

void parseFactorValues(const io::YamlNode& node, DesignKind kind, Factor& f) {
    const FactorKeys& keys = getFactorKeys();
    if (kind == DesignKind::Grid) {
        if (node.has(keys.min) || node.has(keys.max))
            node.fail("a grid factor takes '" + keys.values + "', not '" + keys.min + "'/'" +
                      keys.max + "'");
        for (const io::YamlNode& v : node.at(keys.values).elements()) f.values.push_back(v.text());
        if (f.values.empty()) node.at(keys.values).fail("expected at least one value");
        return;
    }
    if (node.has(keys.values))
        node.at(keys.values)
            .fail("a sampled factor takes '" + keys.min + "' and '" + keys.max + "', not '" +
                  keys.values + "'");
    const auto [lo, loUnit] = parseNumberAndUnit(node.at(keys.min));
    const io::YamlNode max = node.at(keys.max);
    const auto [hi, hiUnit] = parseNumberAndUnit(max);
    if (loUnit != hiUnit)
        max.fail("must have the same unit as " + keys.min + " ('" + loUnit + "')");
    if (!(hi > lo)) max.fail("must be greater than " + keys.min);
    f.min = lo;
    f.max = hi;
    f.unit = loUnit;
}

// The values tried, in order, to show that the factor's paths can be set at all. A sampled
// factor's cases lie between min and max, so its midpoint is tried: its ends alone would let a
// range without a unit through when one end is a bare 0, which needs none.
std::vector<std::string> getProbeValues(const Factor& f, DesignKind kind) {
    if (kind == DesignKind::Grid) return f.values;
    const std::string unit = f.unit.empty() ? "" : " " + f.unit;
    return {std::to_string(0.5 * (f.min + f.max)) + unit};
}

}  // namespace

void checkFactorLoads(const io::YamlNode& node, const Factor& f, DesignKind kind,
                      const BaseExperiment& base) {
    std::optional<std::string> firstError;
    for (const std::string& value : getProbeValues(f, kind)) {
        std::vector<std::string> overrides;
        for (const std::string& path : f.paths) overrides.push_back(path + "=" + value);
        const std::optional<std::string> error = findLoadError(base, overrides);
        if (!error) return;
        if (!firstError) firstError = error;
    }
    const FactorKeys& keys = getFactorKeys();
    node.fail(kind == DesignKind::Grid
                  ? "no value of this factor gives a valid experiment; with the first: " +
                        *firstError
                  : "the values between " + keys.min + " and " + keys.max +
                        " do not give a valid experiment; at their midpoint: " + *firstError);
}

namespace {

Factor parseFactor(const io::YamlNode& node, DesignKind kind, const BaseExperiment& base) {
    const FactorKeys& keys = getFactorKeys();
    node.checkKeys(
        {keys.name, keys.path, keys.parameter, keys.muscles, keys.values, keys.min, keys.max});
    Factor f;
    parseFactorTarget(node, base, f);
    if (auto name = node.find(keys.name)) f.name = name->asString();
    if (f.name.empty() || f.name.find_first_of(",\"\n") != std::string::npos)
        node.fail("a factor name is a CSV column: not empty, no commas, quotes or line breaks");
    parseFactorValues(node, kind, f);
    checkFactorLoads(node, f, kind, base);
    return f;
}

// The units of an ablation by group (the base's groups in the order their first muscle comes;
// muscles without a group stay in every case) or by muscle.
std::vector<AblationUnit> findAblationUnits(const Experiment& e, bool by_group) {
    std::vector<AblationUnit> units;
    for (const MuscleSpec& m : e.musculature.muscles) {
        const std::string name = by_group ? m.group : m.id;
        if (name.empty()) continue;
        auto it = std::find_if(units.begin(), units.end(),
                               [&](const AblationUnit& u) { return u.name == name; });
        if (it == units.end()) it = units.insert(units.end(), AblationUnit{name, {}});
        it->muscles.push_back(m.id);
    }
    return units;
}

// design: {kind: ablation, by: group | muscle, only: true | false}
Design parseAblation(const io::YamlNode& node, const BaseExperiment& base) {
    const DesignKeys& keys = getDesignKeys();
    node.checkKeys({keys.kind, keys.by, keys.only});
    Ablation a;
    a.by = node.at(keys.by).asString();
    if (a.by != "group" && a.by != "muscle")
        node.at(keys.by).fail("expected group or muscle" +
                              io::didYouMean(a.by, {"group", "muscle"}));
    if (auto only = node.find(keys.only)) a.only = only->asBool();
    a.muscles = getMuscleIds(base.experiment);
    a.units = findAblationUnits(base.experiment, a.by == "group");
    if (a.units.empty())
        node.fail(base.experiment.name + " has no " +
                  (a.by == "group" ? "muscle group" : "muscle") + " to leave out");
    if (auto control = base.root.find(io::getExperimentKeys().control)) {
        a.base_has_control = true;
        if (auto set = control->find(io::getControlKeys().set))
            for (const auto& [path, value] : set->entries())
                a.control_overrides.push_back(path + "=" + value.text());
    }
    Design d;
    d.kind = DesignKind::Ablation;
    d.ablation = std::move(a);
    return d;
}

}  // namespace

Design parseDesign(const io::YamlNode& node, const BaseExperiment& base) {
    const DesignKeys& keys = getDesignKeys();
    if (parseKind(node.at(keys.kind)) == DesignKind::Ablation) return parseAblation(node, base);
    node.checkKeys({keys.kind, keys.samples, keys.seed, keys.factors});
    Design d;
    d.kind = parseKind(node.at(keys.kind));
    if (d.kind == DesignKind::Grid) {
        for (const std::string& key : {keys.samples, keys.seed})
            if (node.has(key)) node.at(key).fail("a grid has no " + key);
    } else {
        d.samples = node.at(keys.samples).asInt();
        if (d.samples < 1) node.at(keys.samples).fail("expected at least 1 sample");
        d.seed = parseSeed(node.at(keys.seed));
    }
    const io::YamlNode factors = node.at(keys.factors);
    std::vector<std::string> names;
    for (const io::YamlNode& f : factors.elements()) {
        d.factors.push_back(parseFactor(f, d.kind, base));
        if (std::find(names.begin(), names.end(), d.factors.back().name) != names.end())
            f.fail("two factors named '" + d.factors.back().name + "'; give one a '" +
                   getFactorKeys().name + "'");
        names.push_back(d.factors.back().name);
    }
    if (d.factors.empty()) factors.fail("expected at least one factor");
    return d;
}

}  // namespace atb::study
