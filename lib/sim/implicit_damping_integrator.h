#pragma once
// An integrator implicit in the stiff forces: ROS34PW2, the four-stage Rosenbrock W-method of
// Rang and Angermann (2005), applied to y = (q, u, z) with the frozen Jacobian
// A = [0, N; -M^-1 K N^+, -M^-1 D] in the (q, u) block, D = -df/du and K = -df/dq the force
// elements report (sim/force_jacobian.h). Why (docs/integrator.md): ATB's regularised laws (seat
// friction reaching full strength at 2 in/s, the contact rate factor, the joint-stop
// dissipation factor, the muscles' f_DE and f_v slope) act as dampers with time constants down
// to 0.2 ms (the pelvis on the seat), which cap an explicit Runge-Kutta's step; with them
// implicit, their springs' coupling must be implicit too, or the quasi-static damped modes
// carry large error constants. The muscle states z stay explicit (not stiff).
//
// Each stage solves (I - gamma h A) x = r through one dense KKT matrix
// W = [M + gamma h D + (gamma h)^2 K, G^T; G, 0] (G the constraint matrix and unit rows fixing
// prescribed or locked mobilities), factored once per step size. The method is third order for
// ANY A (W-method), with an embedded second-order solution for the error estimate, and L-stable,
// so the Jacobian's quality (tangent by differences, geometric terms left out, frozen over
// several steps) decides the stability, never the accuracy. (A second-order ROS2 was tried
// first: at the same accuracy it needed 6.8 times RK-Merson's steps on the 2 g study.)
// q advances through N(q) u. y1 is projected onto the constraints (Simbody's projectQ/U). The
// error estimate is filtered through (I - gamma h A)^-1 (stiff filter, attemptStep); then the
// error norm is
// Simbody's: the RMS norm of q (scaled through N Wu N^+), u and z errors, each with relative
// scaling min(w, 1/|y|), the largest of the three compared with `accuracy`, as for RK-Merson.
//
// Steps cross the stepTo() times as Simbody's integrators' steps do: a state inside the last
// step is its cubic Hermite interpolant (sim/hermite_interpolant.h) from the step's ends and
// their derivatives, projected onto the constraints and realized (to the stage its reader needs:
// setOutputStage, or the triggers' highest stage for an event's bracket), with the step start's
// discrete variables; steps end only at the final time (setFinalTime), at the stop times
// (setStopTimes), at events and at the maximum step.
// So the internal steps, and the states at every output time, do not depend on the output
// times. The auto-update discrete variables are swapped in at every step start, as Simbody's
// integrators do. Triggered events: the witnesses' signs at both ends of each accepted step are
// compared with their trigger masks; a transition is localized by regula falsi on the step's
// interpolated states until the bracket is narrower than accuracy x the System's time scale x
// the witness's localization window (Simbody's rule); the step is then re-taken once to the
// bracket's upper end (the interpolant's velocities are off by more than the accuracy there,
// retakeStep) and System::handleEvents runs there.
// Corners of the force laws (sim/law_corners.h): where one that starts a stiff branch lies, by
// its argument's trend over the last step, inside the next step, that step ends at it and
// the next starts with fresh force blocks (the frozen ones lack the branch's slope).

#include <functional>
#include <optional>
#include <vector>

#include "simbody_headers.h"

#include "sim/dense_lu.h"
#include "sim/force_jacobian.h"
#include "sim/integrator_work.h"
#include "sim/law_corners.h"

namespace atb::sim {

// The step's scheme: ROS34PW2 (above) or ARK4(3)6L[2]SA (sim/additive_runge_kutta_tableau.h),
// an additive Runge-Kutta pair of order 4 (embedded order 3) on the split
// f = (f - L (y - y0)) + L (y - y0), L the same frozen Jacobian A, its first part explicit, its
// second by an ESDIRK (gamma = 1/4): order 4 for any L, every implicit stage one solve with W,
// five new stage realizations a step where ROS34PW2 takes three (docs/integrator.md, "Fourth-order
// round").
enum class ImplicitScheme { Ros34pw2, Ark436L2SA };

class ImplicitDampingIntegrator {
public:
    // @param max_step_s  0 for no limit
    ImplicitDampingIntegrator(const SimTK::MultibodySystem& system,
                              std::vector<const ForceJacobianSource*> sources, double accuracy,
                              double max_step_s, ImplicitScheme scheme = ImplicitScheme::Ros34pw2);

    // Projects the State onto the constraints and realizes it to Stage::Acceleration.
    void initialize(const SimTK::State& s);
    // The stage a state inside a step at a stepTo() time is realized to (Stage::Acceleration
    // unless set; at least Stage::Velocity): what its reader needs (sim/output_sampler.h).
    void setOutputStage(SimTK::Stage stage) { m_output.stage = stage; }
    // No step ends past this time (by default none is set).
    void setFinalTime(double time_s) { m_finalTime = time_s; }
    // Steps end at each of these times (corners of the forcing in time, sim/forcing_stop_times.h)
    // instead of crossing them. Sorted on the way in.
    void setStopTimes(std::vector<double> times_s);
    // Advances to `time_s` (not before the time of the last stepTo), handling the events on the
    // way, calling afterStep(steps taken, time), if given, after every step (it may throw to end
    // the run); getState() is then the state at exactly `time_s`, interpolated if a step crossed
    // it. Throws std::runtime_error if the step size falls below the minimum.
    void stepTo(double time_s, const std::function<void(long, double)>& afterStep = {});
    // Realized to Stage::Acceleration at a step's end, to the output stage inside a step.
    const SimTK::State& getState() const { return *m_current; }

    long getNumStepsTaken() const { return m_steps; }
    long getNumRealizations() const { return m_realizationCounts.getTotal(); }
    // Where the realizations went, the rejected attempts, the corner steps, the refreshes of the
    // force blocks and of M, and the events handled (sim/integrator_work.h).
    ImplicitDampingWork getWork() const;
    // Realizations that stopped below Stage::Acceleration (not in getNumRealizations()): states
    // at output times and event brackets that needed no accelerations (setOutputStage, the
    // triggers' highest stage).
    long getNumPartialRealizations() const { return m_partialCounts.getTotal(); }
    // The rejected attempts and the accepted steps, by the kinds of law corner they crossed
    // (sim/law_corners.h), and the steps ended at a corner of a stiff branch.
    const CornerCounts& getRejectedCorners() const { return m_rejectedCorners; }
    const CornerCounts& getAcceptedCorners() const { return m_acceptedCorners; }
    long getNumCornerSteps() const { return m_cornerSteps; }

private:
    // A State kept between steps, with the number of events handled before the step start it
    // was last made from (copyStart), and the stage interpolate() realizes it to.
    struct KeptState {
        SimTK::State state;
        long events = -1;
        SimTK::Stage stage = SimTK::Stage::Acceleration;
    };
    // The last accepted step, for its interpolated states: its ends and their derivatives.
    struct StepEnds {
        double t0 = 0, t1 = 0;
        SimTK::Vector y0, f0, y1, f1;
    };

    void takeStep(const std::function<void(long, double)>& afterStep);
    double calcNextStop(double t) const;
    void prepareStepStart(bool refreshJacobian, bool refreshForces);
    void calcForceBlocks();
    std::vector<LawArgument> calcLawArguments(const SimTK::State& s) const;
    double calcCornerStep(double h) const;
    void copyStart(const SimTK::State& start, long startEvents, KeptState& out) const;
    void interpolate(const SimTK::State& start, long startEvents, double t, KeptState& out,
                     long RealizationCounts::*purpose);
    void projectState(SimTK::State& s);
    void finishState(SimTK::State& s, long& purpose);
    void factorize(double h);
    SimTK::Vector solveStage(const SimTK::Vector& F) const;
    bool attemptStep(double t1, KeptState& kept, double& errorNorm, bool anyError = false);
    bool attemptAdditiveStep(double t1, KeptState& kept, double& errorNorm, bool anyError);
    bool finishAttempt(double t1, const SimTK::Vector& y1, const SimTK::Vector& error,
                       KeptState& kept, double& errorNorm, bool anyError);
    void realizeStage(SimTK::State& s, double t, const SimTK::Vector& y);
    double calcErrorRoot(double x) const;
    void retakeStep(double t1, KeptState& kept);
    double calcErrorNorm(const SimTK::Vector& error) const;
    // Realizes s to Stage::Acceleration, counting it in `purpose` (one of m_realizationCounts',
    // or m_attemptStages) if that realized anything.
    void realize(SimTK::State& s, long& purpose);
    // Realizes a projected s (at Stage::Velocity) to `stage`; below Stage::Acceleration it counts
    // in m_partialCounts' `purpose`, otherwise in m_realizationCounts'.
    void realizeTo(SimTK::State& s, SimTK::Stage stage, long RealizationCounts::*purpose);
    SimTK::Vector calcWitnesses(const SimTK::State& s) const;
    std::vector<int> findTriggered(const SimTK::Vector& before, const SimTK::Vector& after) const;
    bool localizeAndHandleEvents(KeptState& kept);

    const SimTK::MultibodySystem& m_system;
    std::vector<const ForceJacobianSource*> m_sources;
    std::vector<const LawCornerSource*> m_cornerSources;  // those of m_sources with corners
    double m_accuracy;
    double m_maxStep;
    ImplicitScheme m_scheme;
    double m_gamma;  // the scheme's diagonal: W = M + gamma h D + (gamma h)^2 K
    double m_hNext;
    double m_finalTime = SimTK::Infinity;
    std::vector<double> m_stopTimes;  // increasing
    // The last accepted step and its error norm (at least 1e-2), for the predictive controller;
    // m_previousStep 0 when there is none.
    double m_previousStep = 0, m_previousError = 1;

    SimTK::State m_state;  // the current step start, realized to Stage::Acceleration
    long m_events = 0;     // events handled so far
    // The trial of the next step (after a step, the previous step start): kept States made from
    // a step start with no event between differ from it only in t, y and the auto-update
    // discrete variables, so they are refreshed with those, not copied (a copy costs about a
    // realization).
    KeptState m_trial;
    KeptState m_bracket;  // the interpolated states of an event's localization
    KeptState m_output;   // the interpolated state at a stepTo() time crossed by a step
    const SimTK::State* m_current = &m_state;
    StepEnds m_last;
    std::vector<SimTK::DiscreteVarKey> m_autoUpdateVariables;
    // Step-start data, kept across retries of the same step.
    SimTK::Matrix m_M, m_constraintRows;
    std::vector<double> m_D, m_K;  // row-major nu x nu (sim/force_jacobian.h)
    SimTK::Vector m_uScale, m_zScale, m_witnesses;
    SimTK::Array_<SimTK::EventTriggerInfo> m_triggerInfo;
    SimTK::Stage m_triggerStage = SimTK::Stage::Acceleration;  // the triggers' highest stage
    double m_factoredStep = -1;
    int m_jacobianAge = 0;
    DenseLU m_W;

    // The laws' arguments at the step start and at the one before (its time).
    std::vector<LawArgument> m_startArguments, m_previousArguments;
    double m_previousArgumentsTime = 0;
    CornerCounts m_rejectedCorners, m_acceptedCorners;
    long m_cornerSteps = 0;

    long m_steps = 0;
    RealizationCounts m_realizationCounts;
    RealizationCounts m_partialCounts;  // realizations below Stage::Acceleration
    long m_attemptStages = 0;  // the stages realized in the attempt, booked in finishAttempt
    long m_rejectedAttempts = 0, m_forceRefreshes = 0, m_massRefreshes = 0;
};

}  // namespace atb::sim
