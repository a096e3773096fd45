// atb.run and atb.load_result: a run's results (atb.Result), in memory from the library's plan
// run (sim/plan_run.h, as atb run) or read back from a result folder atb run wrote.

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "compare/comparison_report.h"
#include "compare/run_references.h"
#include "experiment.h"
#include "io/input_file.h"
#include "io/output_folder.h"
#include "io/summary_schema.h"
#include "plot/result_table.h"
#include "sim/integrator_work_json.h"
#include "sim/plan_run.h"
#include "sim/run_outputs.h"
#include "tables.h"

namespace atb::python {

namespace {

struct Metric {
    double value = NAN;
    py::object unit = py::none();       // "1" for a pure number
    py::object reference = py::none();  // the report's value
    std::string reference_note;
    std::string note;           // why the value is NaN
    std::string difference_of;  // a comparison's metric (control minus case)
};

struct Result {
    std::string experiment;
    std::string status;  // completed or failed
    py::object error = py::none();
    py::dict metrics;      // name -> Metric
    py::dict comparisons;  // name -> Metric, with a control case
    py::list references;   // the ratings against the experiment's references: (summary.json's)
    py::list warnings;
    py::dict statistics;
    py::object timeseries = py::none();  // Table
    py::object control = py::none();     // Result
    py::dict summary;                    // summary.json's content
    py::object path = py::none();        // the result folder, when written
};

std::string getString(const py::dict& d, const char* key) {
    return d.contains(key) && !d[key].is_none() ? py::cast<std::string>(d[key]) : "";
}

py::object getOr(const py::dict& d, const char* key) {
    return d.contains(key) ? py::object(d[key]) : py::none();
}

py::dict getDict(const py::dict& d, const char* key) {
    return d.contains(key) && py::isinstance<py::dict>(d[key]) ? py::dict(d[key]) : py::dict();
}

Metric makeMetric(const py::dict& json) {
    Metric m;
    if (!getOr(json, "value").is_none()) m.value = py::cast<double>(json["value"]);
    m.unit = getOr(json, "unit");
    m.reference = getOr(json, "reference");
    m.reference_note = getString(json, "reference_note");
    m.note = getString(json, "note");
    m.difference_of = getString(json, "difference_of");
    return m;
}

// The library's values, exactly.
py::dict makeMetrics(const std::vector<sim::MetricValue>& values) {
    py::dict metrics;
    for (const sim::MetricValue& v : values) {
        Metric m;
        m.value = v.value;
        m.unit = py::str(v.unit);
        m.reference = v.reference ? py::object(py::float_(*v.reference)) : py::none();
        m.reference_note = v.reference_note;
        m.note = v.note;
        m.difference_of = v.difference_of;
        metrics[py::str(v.name)] = m;
    }
    return metrics;
}

py::dict makeMetrics(const py::dict& json) {
    py::dict metrics;
    for (const auto& [name, entry] : json) metrics[name] = makeMetric(py::cast<py::dict>(entry));
    return metrics;
}

py::dict makeStatistics(const sim::RunStatistics& s) {
    py::dict trips;
    for (const auto& [muscle, n] : s.reflex_trips) trips[py::str(muscle)] = n;
    py::dict d;
    d["simulated_time_s"] = s.simulated_s;
    d["wall_time_s"] = s.wall_s;
    d["steps"] = s.steps;
    d["realizations"] = s.realizations;
    d[py::str(io::getSummaryKeys().integrator_work)] =
        toPython(sim::makeIntegratorWorkJson(s.work, s.steps));
    d["clasp_knife_trips"] = trips;
    return d;
}

Result makeCaseResult(const std::string& name, const sim::SimulationResult& r,
                      const py::dict& summary) {
    Result result;
    result.experiment = name;
    result.status = r.completed ? "completed" : "failed";
    if (!r.completed) result.error = py::str(r.error);
    result.metrics = makeMetrics(r.metrics);
    for (const std::string& w : r.warnings) result.warnings.append(w);
    result.statistics = makeStatistics(r.statistics);
    result.timeseries = py::cast(Table::fromSeries(r.series));
    result.summary = summary;
    return result;
}

Result makePlanResult(const ExperimentPlan& plan, const sim::PlanResult& r,
                      const sim::PlanOutputs& outputs) {
    const py::dict summary =
        toPython(sim::makePlanSummary(outputs.main, outputs.getControl(), r.comparisons));
    Result result = makeCaseResult(plan.main.name, r.main, summary);
    if (plan.control && r.control) {
        result.control =
            py::cast(makeCaseResult(plan.control->name, *r.control, getDict(summary, "control")));
        result.comparisons = makeMetrics(r.comparisons);
    }
    return result;
}

// Refers to `progress`, so that copying the callback without the GIL copies no Python object.
sim::ProgressCallback makeProgress(const py::object& progress) {
    if (progress.is_none()) return {};
    return [&progress](double t) {
        py::gil_scoped_acquire gil;
        progress(t);
    };
}

Result run(const py::object& source, const py::object& set, const py::object& outputDir,
           const py::object& progress) {
    const std::shared_ptr<LoadedExperiment> loaded = loadSource(source, set);
    const ExperimentPlan& plan = loaded->plan;
    const std::optional<std::string> parent =
        outputDir.is_none() ? std::nullopt : std::optional<std::string>(toPath(outputDir));
    std::optional<sim::PlanResult> result;
    std::optional<sim::PlanOutputs> outputs;
    std::string path;
    std::vector<compare::ReferenceComparison> rated;
    callLibraryWithoutGil([&] {
        std::optional<io::OutputFolder>
            folder;  // opened first: a bad location is refused before the run
        if (parent) folder.emplace(*parent, plan.main.name);
        result = sim::runPlan(plan, makeProgress(progress));
        outputs.emplace(sim::makePlanOutputs(plan, *result));
        rated = compare::rateAgainstReferences(plan.references, result->main, plan.main.name);
        if (folder)
            path = sim::writeRunFolder(*folder, outputs->main, outputs->getControl(),
                                       result->comparisons, compare::makeReferencesSummary(rated));
    });
    Result r = makePlanResult(plan, *result, *outputs);
    for (const compare::ReferenceComparison& c : rated)
        r.references.append(toPython(compare::makeReferenceSummaryJson(c)));
    if (parent) r.path = py::str(path);
    return r;
}

// A case folder of atb run: summary.json, timeseries.csv.
Result readCaseFolder(const std::filesystem::path& folder) {
    std::string summaryText;
    plot::ResultTable series;
    callLibraryWithoutGil([&] {
        summaryText = io::readInputFile((folder / "summary.json").string(), "summary");
        series = plot::readResultTable((folder / "timeseries.csv").string());
    });
    const py::dict summary = py::module_::import("json").attr("loads")(summaryText);
    Result result;
    result.experiment = getString(summary, "experiment");
    result.status = getString(summary, "status");
    result.error = getOr(summary, "error");
    result.metrics = makeMetrics(getDict(summary, "metrics"));
    result.comparisons = makeMetrics(getDict(summary, "comparisons"));
    if (summary.contains("references")) result.references = py::list(summary["references"]);
    for (const py::handle w :
         getOr(summary, "warnings").is_none() ? py::list() : py::list(summary["warnings"]))
        result.warnings.append(w);
    result.statistics["simulated_time_s"] = getOr(summary, "simulated_time_s");
    result.statistics["wall_time_s"] = getOr(summary, "wall_time_s");
    result.statistics["steps"] = getOr(summary, "integrator_steps");
    result.statistics["realizations"] = getOr(summary, "realizations");
    const char* work = io::getSummaryKeys().integrator_work.c_str();
    result.statistics[work] = getOr(summary, work);
    result.timeseries = py::cast(Table::fromResultTable(series));
    result.summary = summary;
    return result;
}

Result loadResult(const py::object& dir) {
    const std::filesystem::path folder = toPath(dir);
    Result result = readCaseFolder(folder);
    if (std::filesystem::is_directory(folder / "control"))
        result.control = py::cast(readCaseFolder(folder / "control"));
    result.path = py::str(folder.string());
    return result;
}

std::string describeMetric(const Metric& m) {
    std::string text = "Metric(value=" + py::cast<std::string>(py::repr(py::float_(m.value)));
    if (!m.unit.is_none()) text += ", unit=" + py::cast<std::string>(py::repr(m.unit));
    if (!m.reference.is_none())
        text += ", reference=" + py::cast<std::string>(py::repr(m.reference));
    return text + ")";
}

std::string describeResult(const Result& r) {
    return "<atb.Result '" + r.experiment + "': " + r.status + ", " +
           std::to_string(py::len(r.metrics)) + " metrics" +
           (r.control.is_none() ? "" : ", with control") + ">";
}

void checkResult(const Result& r) {
    if (r.status != "completed")
        throw SimulationError(r.experiment + ": " +
                              (r.error.is_none() ? r.status : py::cast<std::string>(r.error)));
    if (!r.control.is_none()) checkResult(py::cast<const Result&>(r.control));
}

}  // namespace

void bindRun(py::module_& m) {
    py::class_<Metric>(m, "Metric",
                       "A metric or comparison: value (NaN when not evaluated, see note), "
                       "unit, the report's reference.")
        .def_readonly("value", &Metric::value)
        .def_readonly("unit", &Metric::unit)
        .def_readonly("reference", &Metric::reference)
        .def_readonly("reference_note", &Metric::reference_note)
        .def_readonly("note", &Metric::note)
        .def_readonly("difference_of", &Metric::difference_of)
        .def("__float__", [](const Metric& x) { return x.value; })
        .def("__repr__", &describeMetric);
    py::class_<Result>(m, "Result", "One run: its case, and its control case in .control.")
        .def_readonly("experiment", &Result::experiment)
        .def_readonly("status", &Result::status)
        .def_readonly("error", &Result::error)
        .def_readonly("metrics", &Result::metrics)
        .def_readonly("comparisons", &Result::comparisons)
        .def_readonly("references", &Result::references)
        .def_readonly("warnings", &Result::warnings)
        .def_readonly("statistics", &Result::statistics)
        .def_readonly("timeseries", &Result::timeseries)
        .def_readonly("control", &Result::control)
        .def_readonly("summary", &Result::summary)
        .def_readonly("path", &Result::path)
        .def(
            "check",
            [](const py::object& self) { return checkResult(py::cast<const Result&>(self)), self; },
            "returns the result, or raises atb.SimulationError if a case failed")
        .def("__repr__", &describeResult);
    m.def(
        "run", &run, py::arg("source"), py::arg("set") = py::none(),
        py::arg("output_dir") = py::none(), py::arg("progress") = py::none(),
        "Runs an experiment (path, YAML text, dict or Experiment) and its control case, as atb "
        "run;\n"
        "writes output_dir/<name>/ only when output_dir is given. progress(t) is called with the\n"
        "simulated time after each output row. Bad input raises atb.InputError.");
    m.def("load_result", &loadResult, py::arg("folder"), "Reads a result folder atb run wrote.");
}

}  // namespace atb::python
