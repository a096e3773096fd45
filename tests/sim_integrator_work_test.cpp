// The integrators' accounting (sim/integrator_work.h). The implicit-damping integrator's
// realizations by purpose add up to its realizations, and those are the force evaluations a
// force element counts by itself; ROS34PW2 realizes 3 stages per attempt and 4 states per
// re-taken step; an output row costs one realization where a step crosses it and none where a
// step ends; every integrator's rejected attempts are its attempts minus its steps; summary.json
// carries all of it.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <vector>

#include "atb_test_paths.h"
#include "io/experiment_loader.h"
#include "support/free_slider.h"
#include "sim/implicit_damping_integrator.h"
#include "sim/run_budget.h"
#include "sim/run_outputs.h"
#include "sim/stepper.h"
#include "support/simulation_result_helpers.h"

namespace atb::sim {
namespace {

using SimTK::Vec3;

constexpr double kK = 1e4;       // N/m: w = 100 rad/s on 1 kg
constexpr double kC = 50;        // N s/m: decay 25 1/s, underdamped
constexpr double kStiffC = 2e3;  // N s/m: m / c = 0.5 ms, RK-Merson's steps stability-limited
constexpr double kAccuracy = 1e-4;

// F = -k x - c v on the slider, its exact Jacobian reported; counts its force evaluations (one
// per realization through Stage::Dynamics).
class CountedSpringDamper : public SimTK::Force::Custom::Implementation,
                            public ForceJacobianSource {
public:
    CountedSpringDamper(SimTK::MobilizedBody body, double c) : m_body(body), m_c(c) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
        ++evaluations;
        const double x = m_body.getOneQ(s, 0), v = m_body.getOneU(s, 0);
        m_body.applyForceToBodyPoint(s, Vec3(0), Vec3(-kK * x - m_c * v, 0, 0), bodyForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        const double x = m_body.getOneQ(s, 0);
        return 0.5 * kK * x * x;
    }
    bool dependsOnlyOnPositions() const override { return false; }
    void addForceJacobian(const SimTK::State& s, ForceJacobian& jacobian) const override {
        SimTK::Mat33 C(0), S(0);
        C(0, 0) = m_c;
        S(0, 0) = kK;
        jacobian.addPointBlock(m_body, m_body.getMatterSubsystem().getGround(),
                               m_body.getBodyOriginLocation(s), C, S);
    }
    mutable long evaluations = 0;

private:
    SimTK::MobilizedBody m_body;
    double m_c;
};

// Halves the slider's velocity whenever it passes x = 0 moving forwards (a state change, so
// the state after it is realized afresh).
class HalvingKick : public SimTK::TriggeredEventHandler {
public:
    explicit HalvingKick(SimTK::MobilizedBody body)
        : SimTK::TriggeredEventHandler(SimTK::Stage::Position), m_body(body) {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
    }
    SimTK::Real getValue(const SimTK::State& s) const override { return m_body.getOneQ(s, 0); }
    void handleEvent(SimTK::State& s, SimTK::Real, bool& terminate) const override {
        m_body.setOneU(s, 0, 0.5 * m_body.getOneU(s, 0));
        terminate = false;
    }

private:
    SimTK::MobilizedBody m_body;
};

// A 1 kg slider from x = 1 at rest on the spring-damper (damping c), with the kick if `kicked`.
struct SliderRig : testing::FreeSlider {
    const CountedSpringDamper* element = nullptr;

    explicit SliderRig(bool kicked, double c = kC) : FreeSlider(1.0) {
        auto* e = new CountedSpringDamper(slider, c);
        SimTK::Force::Custom(forces, e);
        element = e;
        if (kicked) system.addEventHandler(new HalvingKick(slider));
    }
    SimTK::State makeState() {
        SimTK::State s = system.realizeTopology();
        slider.setOneQ(s, 0, 1.0);
        return s;
    }
};

// 0.2 s (three kicks) with an output every ms, stepped by the integrator itself.
TEST(IntegratorWork, ImplicitDampingRealizationsAddUpByPurpose) {
    SliderRig rig(true);
    ImplicitDampingIntegrator integ(rig.system, {rig.element}, kAccuracy, 0);
    integ.setFinalTime(0.2);
    integ.initialize(rig.makeState());
    for (int k = 1; k <= 200; ++k) integ.stepTo(k / 1000.0);
    const ImplicitDampingWork w = integ.getWork();
    const RealizationCounts& r = w.realizations;
    const long steps = integ.getNumStepsTaken();
    EXPECT_EQ(r.getTotal(), integ.getNumRealizations());
    EXPECT_EQ(rig.element->evaluations, integ.getNumRealizations());
    EXPECT_EQ(w.events, 3);
    EXPECT_GT(w.rejected_attempts, 0);
    // The kick's witness is at Stage::Position, so its brackets stop there.
    EXPECT_EQ(r.event_brackets, 0);
    EXPECT_GT(w.partial_realizations.event_brackets, 0);
    EXPECT_EQ(w.partial_realizations.getTotal(), w.partial_realizations.event_brackets);
    EXPECT_EQ(r.accepted_stages, 3 * steps);
    EXPECT_EQ(r.rejected_stages, 3 * w.rejected_attempts);
    EXPECT_EQ(r.step_ends, steps + 1);  // and the initial state
    EXPECT_EQ(r.retaken_steps, 4 * w.events);
    EXPECT_EQ(r.after_events, w.events);
    EXPECT_EQ(r.outputs, 199);  // every output time but the final time, where a step ends
    // M with the constraint rows and the force blocks at the start, then every 5 steps and after
    // every event (no law corners here).
    EXPECT_EQ(w.corner_steps, 0);
    EXPECT_EQ(w.force_jacobian_refreshes, w.mass_matrix_refreshes);
    EXPECT_GE(w.mass_matrix_refreshes, 1 + steps / 5);
}

struct OutputRun {
    long realizations = 0, outputs = 0, steps = 0;
};

// To 0.1 s, through `outputs` on the way, steps ending at `stops`.
OutputRun runThrough(const std::vector<double>& outputs, const std::vector<double>& stops) {
    SliderRig rig(false);
    ImplicitDampingIntegrator integ(rig.system, {rig.element}, kAccuracy, 0);
    integ.setFinalTime(0.1);
    integ.setStopTimes(stops);
    integ.initialize(rig.makeState());
    for (double t : outputs) integ.stepTo(t);
    integ.stepTo(0.1);
    EXPECT_EQ(rig.element->evaluations, integ.getNumRealizations());
    return {integ.getNumRealizations(), integ.getWork().realizations.outputs,
            integ.getNumStepsTaken()};
}

TEST(IntegratorWork, AnOutputCostsOneRealizationWhereAStepCrossesItAndNoneWhereOneEnds) {
    const OutputRun none = runThrough({}, {});
    const OutputRun crossed = runThrough({0.05}, {});
    EXPECT_EQ(none.outputs, 0);
    EXPECT_EQ(crossed.steps, none.steps);  // the steps cross the output times
    EXPECT_EQ(crossed.outputs, 1);
    EXPECT_EQ(crossed.realizations, none.realizations + 1);
    const OutputRun stopped = runThrough({}, {0.05});
    const OutputRun ended = runThrough({0.05}, {0.05});
    EXPECT_EQ(ended.outputs, 0);
    EXPECT_EQ(ended.realizations, stopped.realizations);
}

// Through the Stepper interface, as the runs see it: rejected attempts = attempts - steps for
// Simbody's RK-Merson (its attempts failed only the error test here) and for implicit_damping.
void checkStepperWork(IntegratorKind kind) {
    SliderRig rig(false, kStiffC);
    SimulationSettings settings;
    settings.duration_s = 0.2;
    settings.integrator = kind;
    settings.accuracy = kAccuracy;
    const std::unique_ptr<Stepper> stepper = makeStepper(rig.system, settings, {rig.element});
    stepper->initialize(rig.makeState());
    RunBudget budget(settings.limits, settings.duration_s);
    for (int k = 1; k <= 200; ++k) stepper->stepTo(k / 1000.0, budget);
    const IntegratorWork work = stepper->getWork();
    const long steps = stepper->getNumStepsTaken();
    EXPECT_GT(work.error_test_failures, 0) << steps << " steps, " << work.attempts << " attempts";
    EXPECT_EQ(work.attempts - steps, work.error_test_failures);
    EXPECT_EQ(work.projections.has_value(), !isImplicitDamping(kind));
    ASSERT_EQ(work.implicit_damping.has_value(), isImplicitDamping(kind));
    if (work.implicit_damping) {
        EXPECT_EQ(work.implicit_damping->rejected_attempts, work.error_test_failures);
        EXPECT_EQ(work.implicit_damping->realizations.getTotal(), stepper->getNumRealizations());
        EXPECT_EQ(rig.element->evaluations, stepper->getNumRealizations());
    }
}

TEST(IntegratorWork, RejectedAttemptsAreAttemptsMinusStepsForRungeKuttaMerson) {
    checkStepperWork(IntegratorKind::RungeKuttaMerson);
}

TEST(IntegratorWork, RejectedAttemptsAreAttemptsMinusStepsForImplicitDamping) {
    checkStepperWork(IntegratorKind::ImplicitDamping);
}

// summary.json's integrator_work of a short eccentric elbow run, read back as JSON: the
// attempts and their rejections with either integrator, the realizations by purpose adding up
// to `realizations` with implicit_damping only, Simbody's projections with RK-Merson only.
YAML::Node runSummary(const std::string& integrator) {
    const Experiment e = io::loadExperimentFile(
        std::string(ATB_SOURCE_DIR) + "/experiments/elbow_eccentric_60lb.yaml",
        {"simulation.duration=0.05 s", "simulation.integrator=" + integrator});
    const SimulationResult r = testing::runToTheEnd(e);
    return YAML::Load(makeSummary(e, r).dump());
}

TEST(IntegratorWork, SummaryJsonCarriesIt) {
    const YAML::Node implicit = runSummary("implicit_damping");
    const YAML::Node& w = implicit["integrator_work"];
    ASSERT_TRUE(w.IsMap());
    EXPECT_EQ(w["rejected_attempts"].as<long>(),
              w["attempts"].as<long>() - implicit["integrator_steps"].as<long>());
    EXPECT_EQ(w["error_test_failures"].as<long>(), w["rejected_attempts"].as<long>());
    long sum = 0;
    for (const char* purpose : {"accepted_stages", "rejected_stages", "step_ends", "outputs",
                                "event_brackets", "retaken_steps", "after_events"})
        sum += w["realizations_by_purpose"][purpose].as<long>();
    EXPECT_EQ(sum, implicit["realizations"].as<long>());
    // The elbow's columns need no accelerations: its outputs stop at Stage::Dynamics.
    EXPECT_EQ(w["realizations_by_purpose"]["outputs"].as<long>(), 0);
    EXPECT_GT(w["partial_realizations_by_purpose"]["outputs"].as<long>(), 0);
    for (const char* key :
         {"corner_steps", "force_jacobian_refreshes", "mass_matrix_refreshes", "events"})
        EXPECT_TRUE(w[key].IsScalar()) << key;
    EXPECT_FALSE(w["projections"].IsDefined());

    const YAML::Node rk = runSummary("rk_merson");
    const YAML::Node& v = rk["integrator_work"];
    ASSERT_TRUE(v.IsMap());
    EXPECT_EQ(v["rejected_attempts"].as<long>(),
              v["attempts"].as<long>() - rk["integrator_steps"].as<long>());
    EXPECT_TRUE(v["projections"].IsScalar());
    EXPECT_FALSE(v["realizations_by_purpose"].IsDefined());
    EXPECT_FALSE(v["events"].IsDefined());
}

}  // namespace
}  // namespace atb::sim
