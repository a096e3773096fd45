#include "fit/fit_loader.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "fit/fit_keys.h"
#include "fit/optimizer_method_names.h"
#include "fit/target_curve.h"
#include "io/did_you_mean.h"
#include "io/enum_parse.h"
#include "io/experiment_loader.h"
#include "io/input_kind.h"
#include "io/yaml_node.h"
#include "model/input_error.h"
#include "study/base_experiment.h"
#include "study/design_keys.h"
#include "study/design_loader.h"
#include "study/study_loader.h"
#include "study/text_hash.h"

namespace atb::fit {

namespace {

bool contains(const std::vector<std::string>& items, const std::string& item) {
    return std::find(items.begin(), items.end(), item) != items.end();
}

// A bound or start: a number in the unit of min.
double parseInUnit(const io::YamlNode& node, const std::string& unit) {
    const auto [value, u] = study::parseNumberAndUnit(node);
    if (u != unit)
        node.fail("must have the same unit as " + study::getFactorKeys().min + " ('" + unit + "')");
    return value;
}

FreeParameter parseParameter(const io::YamlNode& node, const study::BaseExperiment& base) {
    const study::FactorKeys& keys = study::getFactorKeys();
    const std::string& start = getFitParameterKeys().start;
    node.checkKeys({keys.name, keys.path, keys.parameter, keys.muscles, keys.min, keys.max, start});
    FreeParameter p;
    study::Factor& f = p.factor;
    study::parseFactorTarget(node, base, f);
    if (auto name = node.find(keys.name)) f.name = name->asString();
    if (f.name.empty() || f.name.find_first_of(",\"\n") != std::string::npos)
        node.fail("a parameter name is a CSV column: not empty, no commas, quotes or line breaks");
    const auto [lo, unit] = study::parseNumberAndUnit(node.at(keys.min));
    f.min = lo;
    f.unit = unit;
    f.max = parseInUnit(node.at(keys.max), unit);
    if (!(f.max > f.min)) node.at(keys.max).fail("must be greater than " + keys.min);
    p.start = parseInUnit(node.at(start), unit);
    if (p.start < f.min || p.start > f.max)
        node.at(start).fail("must lie within [" + keys.min + ", " + keys.max + "]");
    study::checkFactorLoads(node, f, study::DesignKind::LatinHypercube, base);
    return p;
}

std::vector<FreeParameter> parseParameters(const io::YamlNode& node,
                                           const study::BaseExperiment& base) {
    std::vector<FreeParameter> out;
    std::vector<std::string> names;
    for (const io::YamlNode& p : node.elements()) {
        out.push_back(parseParameter(p, base));
        if (contains(names, out.back().factor.name))
            p.fail("two parameters named '" + out.back().factor.name + "'; give one a '" +
                   study::getFactorKeys().name + "'");
        names.push_back(out.back().factor.name);
    }
    if (out.empty()) node.fail("expected at least one parameter");
    return out;
}

// The names a target may use: the base's metrics and, with a control case, its comparisons.
std::vector<std::string> getTargetNames(const ExperimentPlan& plan) {
    std::vector<std::string> names;
    for (const MetricSpec& m : plan.main.metrics) names.push_back(m.name);
    for (const ComparisonSpec& c : plan.comparisons) names.push_back(c.name);
    return names;
}

std::vector<MetricTarget> parseTargets(const io::YamlNode& node, const ExperimentPlan& plan,
                                       bool& needsControl) {
    const TargetKeys& keys = getTargetKeys();
    const std::vector<std::string> known = getTargetNames(plan);
    std::vector<MetricTarget> out;
    for (const io::YamlNode& t : node.elements()) {
        t.checkKeys({keys.metric, keys.value, keys.weight});
        const io::YamlNode metric = t.at(keys.metric);
        MetricTarget target{metric.asString(), t.at(keys.value).asDouble(), 1};
        if (!contains(known, target.metric))
            metric.fail("not a metric or comparison of " + plan.main.name +
                        io::didYouMean(target.metric, known));
        for (const MetricTarget& other : out)
            if (other.metric == target.metric) metric.fail("this metric has a target already");
        if (auto w = t.find(keys.weight)) target.weight = w->asDoubleIn(0, 1e12);
        for (const ComparisonSpec& c : plan.comparisons)
            if (c.name == target.metric) needsControl = true;
        out.push_back(target);
    }
    return out;
}

CurveTarget parseCurve(const io::YamlNode& node, const study::BaseExperiment& base) {
    const CurveKeys& keys = getCurveKeys();
    node.checkKeys({keys.quantity, keys.file, keys.weight});
    const io::YamlNode quantity = node.at(keys.quantity);
    study::checkColumn(quantity, base);
    const io::YamlNode file = node.at(keys.file);
    CurveTarget curve = loadTargetCurveFile(file, file.resolveRelativePath(file.asString()));
    curve.quantity = quantity.asString();
    if (auto w = node.find(keys.weight)) curve.weight = w->asDoubleIn(0, 1e12);
    return curve;
}

OptimizerSettings parseOptimizer(const io::YamlNode& node) {
    const OptimizerKeys& keys = getOptimizerKeys();
    node.checkKeys({keys.global, keys.global_evaluations, keys.local, keys.local_evaluations,
                    keys.seed, keys.local_step, keys.x_tolerance, keys.penalty});
    OptimizerSettings s;
    if (auto g = node.find(keys.global))
        s.global = io::parseEnum(*g, getGlobalMethodNames(), "global method");
    if (auto l = node.find(keys.local))
        s.local = io::parseEnum(*l, getLocalMethodNames(), "local method");
    if (auto n = node.find(keys.global_evaluations)) s.global_evaluations = n->asInt();
    if (auto n = node.find(keys.local_evaluations)) s.local_evaluations = n->asInt();
    if (s.global_evaluations < 1) node.at(keys.global_evaluations).fail("expected at least 1");
    if (s.local_evaluations < 1) node.at(keys.local_evaluations).fail("expected at least 1");
    if (auto seed = node.find(keys.seed)) s.seed = study::parseSeed(*seed);
    if (auto step = node.find(keys.local_step)) s.local_step = step->asDoubleIn(1e-6, 0.5);
    if (auto tol = node.find(keys.x_tolerance)) s.x_tolerance = tol->asDoubleIn(0, 0.5);
    if (auto p = node.find(keys.penalty)) s.penalty = p->asDoubleIn(1e-12, 1e300);
    if (s.global == GlobalMethod::None && s.local == LocalMethod::None)
        node.fail(keys.global + " and " + keys.local + " are both none: nothing would be searched");
    return s;
}

std::string formatHex(std::uint64_t h) {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

// What an evaluation's stored objective depends on besides the values: the base file's text,
// the overrides, the parameters' paths and units, the targets, the curve and the penalty. The
// bounds, starts and search settings are not in it: a changed search reuses the runs it repeats.
std::string calcDefinitionHash(const FitProblem& p) {
    std::uint64_t h = study::calcTextHash(std::to_string(p.base_text_hash) + "\n");
    for (const std::string& o : p.common_overrides) h = study::calcTextHash(o + "\n", h);
    for (const FreeParameter& f : p.parameters) {
        for (const std::string& path : f.factor.paths) h = study::calcTextHash(path + ",", h);
        h = study::calcTextHash(f.factor.unit + "\n", h);
    }
    char number[64];
    for (const MetricTarget& t : p.targets) {
        std::snprintf(number, sizeof number, "=%.17g*%.17g\n", t.target, t.weight);
        h = study::calcTextHash(t.metric + number, h);
    }
    if (p.curve) {
        h = study::calcTextHash(p.curve->quantity + "\n", h);
        for (std::size_t i = 0; i < p.curve->time_s.size(); ++i) {
            std::snprintf(number, sizeof number, "%.17g,%.17g,%.17g\n", p.curve->time_s[i],
                          p.curve->lower[i], p.curve->upper[i]);
            h = study::calcTextHash(number, h);
        }
        std::snprintf(number, sizeof number, "*%.17g\n", p.curve->weight);
        h = study::calcTextHash(number, h);
    }
    std::snprintf(number, sizeof number, "penalty %.17g\n", p.optimizer.penalty);
    return formatHex(study::calcTextHash(number, h));
}

}  // namespace

FitProblem loadFitFile(const std::string& path, const std::vector<std::string>& overrides) {
    io::YamlNode root = io::YamlNode::loadFile(path);
    io::checkInputKind(root, {io::InputKind::Fit}, "a fit");
    const FitKeys& keys = getFitKeys();
    const std::vector<std::string> baseOverrides = study::applyOwnOverrides(
        root, overrides, {keys.parameters, keys.targets, keys.curve, keys.optimizer});
    root.checkKeys({keys.name, keys.description, keys.base, keys.set, keys.parameters, keys.targets,
                    keys.curve, keys.optimizer});
    FitProblem p;
    p.file = path;
    p.name = study::parseName(root);
    if (auto d = root.find(keys.description)) p.description = d->asString();
    const io::YamlNode baseNode = root.at(keys.base);
    p.base_file = baseNode.resolveRelativePath(baseNode.asString());
    p.base_text_hash = study::hashBaseFile(baseNode, p.base_file);
    if (auto set = root.find(keys.set)) p.common_overrides = study::parseCommonOverrides(*set);
    p.common_overrides.insert(p.common_overrides.end(), baseOverrides.begin(), baseOverrides.end());
    const study::BaseExperiment base = study::loadBaseExperiment(p.base_file, p.common_overrides);
    const ExperimentPlan plan = io::loadExperimentPlan(p.base_file, p.common_overrides);
    p.parameters = parseParameters(root.at(keys.parameters), base);
    if (auto t = root.find(keys.targets)) p.targets = parseTargets(*t, plan, p.needs_control);
    if (auto c = root.find(keys.curve)) p.curve = parseCurve(*c, base);
    if (p.targets.empty() && !p.curve)
        throw InputError(path + ": a fit needs '" + keys.targets + "' or a '" + keys.curve +
                         "' to aim at");
    if (auto o = root.find(keys.optimizer)) p.optimizer = parseOptimizer(*o);
    p.definition_hash = calcDefinitionHash(p);
    return p;
}

}  // namespace atb::fit
