#include <chrono>
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "deck/deck_converter.h"
#include "deck/deck_reader.h"
#include "io/experiment_loader.h"
#include "io/installed_data.h"
#include "model/enum_names.h"
#include "sim/metric_agreement.h"
#include "muscle/force_terms.h"
#include "muscle/motor_units.h"
#include "sim/simulation.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb bench [--experiment FILE] [--set PATH=VALUE ...] [--evaluations N]\n"
    "\n"
    "Measures (1) one evaluation of the pure muscle laws and (2) of one muscle's dynamics\n"
    "(path kinematics and laws, uncached), in ns, and (3) the wall time per simulated second, "
    "integrator\n"
    "steps and realizations of an experiment (default experiments/elbow_eccentric_60lb.yaml),\n"
    "and with segment contacts (4) one evaluation of their force element and of one pair.\n"
    "\n"
    "usage: atb bench --integrators [--experiment FILE.yaml|DECK.lin] [--set PATH=VALUE ...]\n"
    "                 [--implicit-accuracy A] [--implicit-integrator NAME]\n"
    "\n"
    "Runs each experiment (default: lateral_2gy with its control, lat2g.lin, human.lin and\n"
    "elbow_eccentric_60lb) with rk_merson and with implicit_damping (or NAME:\n"
    "implicit_damping_ark4) back to back, at the file's accuracy (the implicit one at A if\n"
    "given), and prints steps, realizations, us per realization, wall s per simulated s, a\n"
    "line of each run's work (rejected attempts; for the implicit one its realizations by\n"
    "purpose, corner steps, refreshes and events) and the ratios rk_merson / implicit; then\n"
    "both runs' metrics against rk_merson at accuracy 1e-6 (largest differences: angles deg,\n"
    "displacements mm, other metrics %).\n";

// The default experiments: an installed atb's (io/installed_data.h), else the checkout's; ends
// in '/'.
std::string getExperimentsFolder() {
    return io::findInstalledDataFolder().value_or(ATB_SOURCE_DIR) + "/experiments/";
}

// The pure laws alone, evaluated on a sweep of strains, rates and recruitments.
double benchmarkLawEvaluation(long evaluations) {
    const muscle::RecruitmentCommand command;
    volatile double sink = 0;
    const auto start = std::chrono::steady_clock::now();
    for (long i = 0; i < evaluations; ++i) {
        const double strain = -0.3 + 0.6 * static_cast<double>(i % 1000) / 1000.0;
        const double rate = -2.0 + 4.0 * static_cast<double>(i % 977) / 977.0;
        const double n = 0.2 + 0.8 * static_cast<double>(i % 101) / 101.0;
        const double tc = muscle::calcContractionTime(n, command.n1, MuscleVariant::Freivalds);
        const muscle::ForceTerms terms = muscle::calcForceTerms(
            MuscleVariant::Freivalds, strain, rate, muscle::calcMaxStrainRate(tc), 0.9, n);
        sink = sink + muscle::combineForce(terms, MuscleVariant::Freivalds);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return seconds / static_cast<double>(evaluations) * 1e9;
}

// One muscle's dynamics on the experiment's initial State, computed afresh each call: path
// kinematics from the bodies' poses and velocities and every law (calcForce then only applies
// the cached tension).
double benchmarkForceElement(const sim::ModelSystem& model, long evaluations) {
    const SimTK::State s = model.makeInitialState();
    const muscle::MuscleForceImpl& m = *model.getMuscles().front();
    muscle::MuscleDynamics d;
    const auto start = std::chrono::steady_clock::now();
    for (long i = 0; i < evaluations; ++i) m.calcDynamics(s, d);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return seconds / static_cast<double>(evaluations) * 1e9;
}

// The segment-segment contact element on the experiment's initial State: the penetration solve
// over all pairs (pairs whose bounding spheres are apart skip the solver), done once per
// configuration, and one calcForce from those penetrations (velocities, laws, body forces).
void benchmarkSegmentContacts(const sim::ModelSystem& model, long evaluations) {
    const env::SegmentContactForce& contacts = *model.getSegmentContacts();
    const SimTK::State s = model.makeInitialState();
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(model.getMatter().getNumBodies());
    SimTK::Vector_<SimTK::Vec3> particleForces;
    SimTK::Vector mobilityForces(s.getNU());
    volatile std::size_t sink = 0;
    const auto start = std::chrono::steady_clock::now();
    for (long i = 0; i < evaluations; ++i) sink = sink + contacts.calcPenetrations(s).size();
    const auto middle = std::chrono::steady_clock::now();
    for (long i = 0; i < evaluations; ++i) {
        bodyForces.setToZero();
        contacts.calcForce(s, bodyForces, particleForces, mobilityForces);
    }
    const auto end = std::chrono::steady_clock::now();
    const double n = static_cast<double>(evaluations);
    std::printf(
        "segment contacts (%zu pairs): %.1f ns per penetration solve of all pairs, %.1f ns "
        "per calcForce from them\n",
        contacts.getPairs().size(), std::chrono::duration<double>(middle - start).count() / n * 1e9,
        std::chrono::duration<double>(end - middle).count() / n * 1e9);
}

struct BenchCase {
    std::string label;
    Experiment experiment;
};

std::vector<BenchCase> loadBenchCases(const std::string& file,
                                      const std::vector<std::string>& sets) {
    const bool deck = file.size() > 4 && file.substr(file.size() - 4) == ".lin";
    if (deck) {
        if (!sets.empty())
            throw UsageError("--set needs a YAML experiment: run atb import-deck first");
        return {{file, deck::convertDeck(deck::readDeckFile(file), deck::makeExperimentName(file))
                           .experiment}};
    }
    const ExperimentPlan plan = io::loadExperimentPlan(file, sets);
    std::vector<BenchCase> cases{{plan.main.name, plan.main}};
    if (plan.control) cases.push_back({plan.control->name, *plan.control});
    return cases;
}

sim::SimulationResult runWith(Experiment e, IntegratorKind kind, double accuracy) {
    e.simulation.integrator = kind;
    e.simulation.accuracy = accuracy;
    const sim::ModelSystem model(e);
    return sim::runSimulation(model);
}

void printRun(const char* integrator, const sim::SimulationResult& r) {
    const sim::RunStatistics& st = r.statistics;
    std::printf(
        "  %-17s %s %6ld steps %7ld realizations %6.1f us each %7.3f s wall per simulated s\n",
        integrator, r.completed ? "ok    " : "FAILED", st.steps, st.realizations,
        st.wall_s / static_cast<double>(st.realizations) * 1e6, st.wall_s / st.simulated_s);
    std::printf("  %-17s %s\n", "", sim::describeIntegratorWork(st.work, st.steps).c_str());
}

void printAgreement(const char* integrator, const sim::SimulationResult& r,
                    const sim::SimulationResult& reference) {
    const sim::MetricAgreement a = sim::compareMetrics(r.metrics, reference.metrics);
    std::printf(
        "  %-17s vs rk_merson 1e-6 (%d metrics): %.3f deg (%s), %.2f mm (%s), %.2f %% (%s): %s\n",
        integrator, a.compared, a.max_angle_deg, a.worst_angle.c_str(), a.max_displacement_mm,
        a.worst_displacement.c_str(), a.max_relative_percent, a.worst_relative.c_str(),
        sim::isWithin(a) ? "within 0.1 deg, 1 mm, 1 %" : "OUTSIDE 0.1 deg, 1 mm, 1 %");
}

// rk_merson and the implicit integrator `implicit` back to back on one case, as ratios, and their
// accuracy.
bool compareIntegrators(const BenchCase& c, IntegratorKind implicit, double implicitAccuracy) {
    const double accuracy = c.experiment.simulation.accuracy;
    if (!(implicitAccuracy > 0)) implicitAccuracy = accuracy;
    const char* name = getEnumName(getIntegratorNames(), implicit).c_str();
    std::printf("%s (%.3f s, rk_merson accuracy %g, %s accuracy %g):\n", c.label.c_str(),
                c.experiment.simulation.duration_s, accuracy, name, implicitAccuracy);
    std::fflush(stdout);
    const sim::SimulationResult rk =
        runWith(c.experiment, IntegratorKind::RungeKuttaMerson, accuracy);
    printRun("rk_merson", rk);
    std::fflush(stdout);
    const sim::SimulationResult id = runWith(c.experiment, implicit, implicitAccuracy);
    printRun(name, id);
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    std::printf(
        "  ratio rk_merson / %s: steps %.2f, realizations %.2f, us per realization "
        "%.2f, wall %.2f\n",
        name, ratio(rk.statistics.steps, id.statistics.steps),
        ratio(rk.statistics.realizations, id.statistics.realizations),
        ratio(rk.statistics.wall_s / rk.statistics.realizations,
              id.statistics.wall_s / id.statistics.realizations),
        ratio(rk.statistics.wall_s, id.statistics.wall_s));
    std::fflush(stdout);
    const sim::SimulationResult reference =
        runWith(c.experiment, IntegratorKind::RungeKuttaMerson, 1e-6);
    printAgreement("rk_merson", rk, reference);
    printAgreement(name, id, reference);
    return rk.completed && id.completed && reference.completed;
}

int benchIntegrators(const CliArgs& cli) {
    std::vector<std::string> files;
    if (const std::optional<std::string> file = cli.get("--experiment")) {
        files.push_back(*file);
    } else {
        const std::string dir = getExperimentsFolder();
        files = {dir + "lateral_2gy.yaml", dir + "atb_decks/lat2g.lin", dir + "atb_decks/human.lin",
                 dir + "elbow_eccentric_60lb.yaml"};
    }
    const double implicitAccuracy = cli.getNumber("--implicit-accuracy", 0);
    if (cli.has("--implicit-accuracy") && !(implicitAccuracy > 0))
        throw UsageError("--implicit-accuracy must be > 0");
    const std::string implicitName = cli.get("--implicit-integrator").value_or("implicit_damping");
    IntegratorKind implicit = IntegratorKind::ImplicitDamping;
    if (implicitName == "implicit_damping_ark4")
        implicit = IntegratorKind::ImplicitDampingArk4;
    else if (implicitName != "implicit_damping")
        throw UsageError(
            "--implicit-integrator must be implicit_damping or implicit_damping_ark4, "
            "not '" +
            implicitName + "'");
    bool ok = true;
    for (const std::string& file : files)
        for (const BenchCase& c : loadBenchCases(file, cli.getAll("--set")))
            ok = compareIntegrators(c, implicit, implicitAccuracy) && ok;
    return ok ? 0 : 1;
}

}  // namespace

int benchCommand(const std::vector<std::string>& args) {
    const CliArgs cli(
        args, {"--experiment", "--evaluations", "--implicit-accuracy", "--implicit-integrator"},
        {"--help", "--integrators"}, {"--set"});
    if (cli.has("--help")) return std::fputs(kHelp, stdout), 0;
    if (cli.has("--integrators")) return benchIntegrators(cli);
    const long evaluations = static_cast<long>(cli.getNumber("--evaluations", 2e6));
    if (evaluations < 1) throw UsageError("--evaluations must be >= 1");
    // The experiment first: bad input is refused before anything is measured.
    const std::string file =
        cli.get("--experiment").value_or(getExperimentsFolder() + "elbow_eccentric_60lb.yaml");
    const Experiment experiment = io::loadExperimentFile(file, cli.getAll("--set"));
    std::printf("muscle laws (pure functions): %.1f ns per evaluation (%ld calls)\n",
                benchmarkLawEvaluation(evaluations), evaluations);
    std::fflush(stdout);
    const sim::ModelSystem model(experiment);
    if (!model.getMuscles().empty())
        std::printf("muscle dynamics (%s, path + laws, uncached): %.1f ns per evaluation\n",
                    model.getMuscles().front()->getConfig().id.c_str(),
                    benchmarkForceElement(model, evaluations / 4));
    const sim::SimulationResult r = sim::runSimulation(model);
    const sim::RunStatistics& st = r.statistics;
    std::printf(
        "%s: %s, %.3f s simulated in %.3f s wall = %.3f s wall per simulated s, "
        "%ld steps, %ld realizations (%.1f us each)\n",
        experiment.name.c_str(), r.completed ? "completed" : "FAILED", st.simulated_s, st.wall_s,
        st.wall_s / st.simulated_s, st.steps, st.realizations,
        st.wall_s / static_cast<double>(st.realizations) * 1e6);
    if (model.getSegmentContacts()) benchmarkSegmentContacts(model, evaluations / 4);
    return r.completed ? 0 : 1;
}

}  // namespace atb::app
