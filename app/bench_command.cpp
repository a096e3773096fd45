#include <chrono>
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "io/experiment_loader.h"
#include "muscle/force_terms.h"
#include "muscle/motor_units.h"
#include "sim/simulation.h"

namespace atb::app {

namespace {

const char* kHelp =
    "usage: atb bench [--experiment FILE] [--set PATH=VALUE ...] [--evaluations N]\n"
    "\n"
    "Measures (1) one evaluation of the pure muscle laws and (2) of one muscle's dynamics\n"
    "(path kinematics and laws, uncached), in ns, and (3) the wall time per simulated second, integrator\n"
    "steps and realizations of an experiment (default experiments/elbow_eccentric_60lb.yaml),\n"
    "and with segment contacts (4) one evaluation of their force element and of one pair.\n";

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
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
    std::printf("segment contacts (%zu pairs): %.1f ns per penetration solve of all pairs, %.1f ns "
                "per calcForce from them\n",
                contacts.getPairs().size(), std::chrono::duration<double>(middle - start).count() / n * 1e9,
                std::chrono::duration<double>(end - middle).count() / n * 1e9);
}

}  // namespace

int benchCommand(const std::vector<std::string>& args) {
    const CliArgs cli(args, {"--experiment", "--evaluations"}, {"--help"}, {"--set"});
    if (cli.has("--help")) return std::fputs(kHelp, stdout), 0;
    const long evaluations = static_cast<long>(cli.getNumber("--evaluations", 2e6));
    if (evaluations < 1) throw UsageError("--evaluations must be >= 1");
    std::printf("muscle laws (pure functions): %.1f ns per evaluation (%ld calls)\n",
                benchmarkLawEvaluation(evaluations), evaluations);
    const std::string file = cli.get("--experiment")
        .value_or(std::string(ATB_SOURCE_DIR) + "/experiments/elbow_eccentric_60lb.yaml");
    std::fflush(stdout);
    const Experiment experiment = io::loadExperimentFile(file, cli.getAll("--set"));
    const sim::ModelSystem model(experiment);
    if (!model.getMuscles().empty())
        std::printf("muscle dynamics (%s, path + laws, uncached): %.1f ns per evaluation\n",
                    model.getMuscles().front()->getConfig().id.c_str(),
                    benchmarkForceElement(model, evaluations / 4));
    const sim::SimulationResult r = sim::runSimulation(model);
    const sim::RunStatistics& st = r.statistics;
    std::printf("%s: %s, %.3f s simulated in %.3f s wall = %.3f s wall per simulated s, "
                "%ld steps, %ld realizations (%.1f us each)\n",
                experiment.name.c_str(), r.completed ? "completed" : "FAILED", st.simulated_s,
                st.wall_s, st.wall_s / st.simulated_s, st.steps, st.realizations,
                st.wall_s / static_cast<double>(st.realizations) * 1e6);
    if (model.getSegmentContacts()) benchmarkSegmentContacts(model, evaluations / 4);
    return r.completed ? 0 : 1;
}

}  // namespace atb::app
