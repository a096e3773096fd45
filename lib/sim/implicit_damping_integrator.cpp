#include "sim/implicit_damping_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/additive_runge_kutta_tableau.h"
#include "sim/hermite_interpolant.h"
#include "sim/stage_vector_ops.h"

namespace atb::sim {

using SimTK::Matrix;
using SimTK::Stage;
using SimTK::State;
using SimTK::Vector;

namespace {

// ROS34PW2 (Rang and Angermann, BIT 45 (2005) 761): 4 stages, third order for any A (a
// W-method), L-stable, with an embedded second-order solution; one W for all stages. Its
// published alpha, Gamma, b and b_hat, turned into the form without products by A (Hairer and
// Wanner, Solving ODEs II, IV.7): with u_i = h sum_j Gamma_ij k_j,
//   (I - gamma h A) u_i = gamma h [F(y0 + sum_j a_ij u_j) + sum_j c_ij u_j / h],
//   a = alpha Gamma^-1, c = -(Gamma^-1 below its diagonal), y1 = y0 + sum_j m_j u_j, m = b
//   Gamma^-1.
struct RosenbrockTableau {
    static constexpr int kStages = 4;
    double gamma = 0;
    double a[kStages][kStages] = {}, c[kStages][kStages] = {};
    double m[kStages] = {}, error[kStages] = {};  // y1's weights, y1 - y_hat's weights
    double time[kStages] = {};                    // the stages' time offsets / h
};

RosenbrockTableau makeRos34pw2() {
    constexpr int s = RosenbrockTableau::kStages;
    const double g = 4.3586652150845900e-01;
    const double alpha[s][s] = {{0, 0, 0, 0},
                                {8.7173304301691801e-01, 0, 0, 0},
                                {8.4457060015369423e-01, -1.1299064236484185e-01, 0, 0},
                                {0, 0, 1, 0}};
    const double Gamma[s][s] = {
        {g, 0, 0, 0},
        {-8.7173304301691801e-01, g, 0, 0},
        {-9.0338057013044082e-01, 5.4180672388095326e-02, g, 0},
        {2.4212380706095346e-01, -1.2232505839045147e+00, 5.4526025533510214e-01, g}};
    const double b[s] = {2.4212380706095346e-01, -1.2232505839045147e+00, 1.5452602553351020e+00,
                         4.3586652150845900e-01};
    const double bHat[s] = {3.7810903145819369e-01, -9.6042292212423178e-02, 5.0000000000000000e-01,
                            2.1793326075422950e-01};
    double inverse[s][s] = {};  // Gamma^-1 by forward substitution (lower triangular)
    for (int j = 0; j < s; ++j)
        for (int i = j; i < s; ++i) {
            double sum = i == j ? 1.0 : 0.0;
            for (int k = j; k < i; ++k) sum -= Gamma[i][k] * inverse[k][j];
            inverse[i][j] = sum / Gamma[i][i];
        }
    RosenbrockTableau t;
    t.gamma = g;
    for (int i = 0; i < s; ++i) {
        for (int j = 0; j < s; ++j) {
            for (int k = 0; k < s; ++k) t.a[i][j] += alpha[i][k] * inverse[k][j];
            if (j < i) t.c[i][j] = -inverse[i][j];
            t.m[j] += b[i] * inverse[i][j];
            t.error[j] += (b[i] - bHat[i]) * inverse[i][j];
            t.time[i] += alpha[i][j];
        }
    }
    return t;
}

const RosenbrockTableau kMethod = makeRos34pw2();
// Step-size controller for an error estimate of order h^(p+1) (p = 2 for ROS34PW2, 3 for
// ARK4(3)6L[2]SA; calcErrorRoot): after a rejection h_new = h max(kMinShrink, kSafety
// error^(-1/(p+1))); after an accepted step Gustafsson's predictive controller (Hairer and
// Wanner, Solving ODEs II, IV.8, (8.21)) where it asks for less, h_new = kSafety h (h / h_prev)
// (error_prev / error^2)^(1/(p+1)), then at most kMaxGrowth times h, and not above h right after
// a rejection.
constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5;
constexpr double kMinShrink = 0.1;
constexpr double kMinStep_s = 1e-12;
// The bracket of a localized event keeps this fraction clear of its ends (Simbody's buffer).
constexpr double kBracketBuffer = 0.1;
// Steps between fresh Jacobians (prepareStepStart).
constexpr int kJacobianSteps = 5;

// Simbody's relative scaling of u and z: min(w_i, 1/|y_i|).
Vector calcRelativeScaling(const Vector& y, const Vector& w) {
    const int n = y.size();
    Vector scale(n);
    if (n == 0) return scale;
    const double *py = &y[0], *pw = &w[0];
    double* ps = &scale[0];
    for (int i = 0; i < n; ++i) {
        const double yi = std::abs(py[i]);
        ps[i] = yi * pw[i] > 1 ? 1 / yi : pw[i];
    }
    return scale;
}

double calcScaledRMS(const Vector& scale, const Vector& error) {
    const int n = error.size();
    if (n == 0) return 0;
    const double *ps = &scale[0], *pe = &error[0];
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += (ps[i] * pe[i]) * (ps[i] * pe[i]);
    return std::sqrt(sum / n);
}

// The auto-update discrete variables: the only State values besides t and y that change from one
// step start to the next when no event is handled.
std::vector<SimTK::DiscreteVarKey> findAutoUpdateVariables(const State& s) {
    std::vector<SimTK::DiscreteVarKey> keys;
    for (SimTK::SubsystemIndex sx(0); sx < s.getNumSubsystems(); ++sx)
        for (SimTK::DiscreteVariableIndex dx(0); s.hasDiscreteVar({sx, dx}); ++dx)
            if (s.getDiscreteVarUpdateIndex(sx, dx).isValid()) keys.emplace_back(sx, dx);
    return keys;
}

// The rows of the velocity constraints: Simbody's G, then one unit row for every mobility whose
// motion is prescribed (locked joints, MobilizedBody::lock). G from its transpose, formed with one
// multiplyByGTranspose per constraint row (3 on the 2 g body) where calcG takes one multiplyByG
// per mobility (31): equal for non-working constraints (all of the project's: welds, balls).
Matrix calcConstraintRows(const SimTK::SimbodyMatterSubsystem& matter, const State& s) {
    Matrix Gt;
    matter.calcGTranspose(s, Gt);
    const Matrix G = ~Gt;
    std::vector<int> fixed;
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(b);
        if (mb.getUMotionMethod(s) == SimTK::Motion::Free) continue;
        for (int k = 0; k < mb.getNumU(s); ++k) fixed.push_back(mb.getFirstUIndex(s) + k);
    }
    Matrix rows(G.nrow() + static_cast<int>(fixed.size()), s.getNU(), 0.0);
    if (G.nrow() > 0) rows(0, 0, G.nrow(), s.getNU()) = G;
    for (std::size_t i = 0; i < fixed.size(); ++i)
        rows(G.nrow() + static_cast<int>(i), fixed[i]) = 1;
    return rows;
}

}  // namespace

ImplicitDampingIntegrator::ImplicitDampingIntegrator(
    const SimTK::MultibodySystem& system, std::vector<const ForceJacobianSource*> sources,
    double accuracy, double max_step_s, ImplicitScheme scheme)
    : m_system(system),
      m_sources(std::move(sources)),
      m_accuracy(accuracy),
      m_maxStep(max_step_s),
      m_scheme(scheme),
      m_gamma(scheme == ImplicitScheme::Ros34pw2 ? kMethod.gamma : getArk436L2SA().gamma),
      m_hNext(system.getDefaultTimeScale() / 10) {  // Simbody's first trial step
    if (!(accuracy > 0)) throw std::invalid_argument("implicit_damping: accuracy must be > 0");
    for (const ForceJacobianSource* source : m_sources)
        if (const auto* corners = dynamic_cast<const LawCornerSource*>(source))
            m_cornerSources.push_back(corners);
}

void ImplicitDampingIntegrator::realize(State& s, long& purpose) {
    if (s.getSystemStage() < Stage::Acceleration) ++purpose;
    m_system.realize(s, Stage::Acceleration);
}

// Below Stage::Acceleration a realization skips Simbody's forward dynamics (over half its cost on
// the 2 g body).
void ImplicitDampingIntegrator::realizeTo(State& s, Stage stage, long RealizationCounts::*purpose) {
    if (stage >= Stage::Acceleration) return realize(s, m_realizationCounts.*purpose);
    ++(m_partialCounts.*purpose);
    m_system.realize(s, stage);
}

// Prescribed motion and projection onto the constraints to accuracy / 10 (Simbody's default
// constraint tolerance), realized to Stage::Velocity.
void ImplicitDampingIntegrator::projectState(State& s) {
    const double tolerance = m_accuracy / 10;
    m_system.realize(s, Stage::Time);
    m_system.prescribeQ(s);
    m_system.realize(s, Stage::Position);
    m_system.projectQ(s, tolerance);
    m_system.prescribeU(s);
    m_system.realize(s, Stage::Velocity);
    m_system.projectU(s, tolerance);
    m_system.realize(s, Stage::Velocity);
}

// A step's end: projected, the auto-update discrete variables of the new step start swapped in
// (their updates are computed from the configuration at Stage::Position), then realized.
void ImplicitDampingIntegrator::finishState(State& s, long& purpose) {
    projectState(s);
    s.autoUpdateDiscreteVariables();
    realize(s, purpose);
}

void ImplicitDampingIntegrator::initialize(const State& s) {
    m_state = s;
    finishState(m_state, m_realizationCounts.step_ends);
    m_autoUpdateVariables = findAutoUpdateVariables(m_state);
    m_triggerStage = Stage::LowestValid;
    for (Stage g = Stage::LowestValid; g <= Stage::Acceleration; ++g)
        if (m_state.getNEventTriggersByStage(g) > 0) m_triggerStage = g;
    m_bracket.stage = m_triggerStage;
    m_events = 0;
    m_previousStep = 0;
    m_trial.events = m_bracket.events = m_output.events = -1;
    m_current = &m_state;
    m_last.t0 = m_last.t1 = m_state.getTime();
    m_startArguments.clear();
    prepareStepStart(true, true);
}

// M, the constraint rows and the force Jacobians cost several realizations to form, so they
// are kept for kJacobianSteps steps (a W-method keeps its order with any A; only the
// stability margin of the modes they describe changes slowly with the configuration) and
// formed afresh after an event (which may lock a joint or change the forces' laws); the force
// blocks alone also after a step that ended at a stiff branch's corner (`refreshForces`).
void ImplicitDampingIntegrator::prepareStepStart(bool refreshJacobian, bool refreshForces) {
    const SimTK::SimbodyMatterSubsystem& matter = m_system.getMatterSubsystem();
    const State& s = m_state;
    if (refreshJacobian || ++m_jacobianAge >= kJacobianSteps) {
        matter.calcM(s, m_M);
        ++m_massRefreshes;
        m_constraintRows = calcConstraintRows(matter, s);
        calcForceBlocks();
        m_jacobianAge = 0;
    } else if (refreshForces) {
        calcForceBlocks();
    }
    m_uScale = calcRelativeScaling(s.getU(), s.getUWeights());
    m_zScale = calcRelativeScaling(s.getZ(), s.getZWeights());
    m_witnesses = s.getEventTriggers();
    if (refreshJacobian || m_jacobianAge == 0) m_system.calcEventTriggerInfo(s, m_triggerInfo);
    std::vector<LawArgument> arguments = calcLawArguments(s);
    if (!m_startArguments.empty())
        m_acceptedCorners.add(findCornerCrossings(m_startArguments, arguments));
    m_previousArguments = std::move(m_startArguments);
    m_previousArgumentsTime = m_last.t0;
    m_startArguments = std::move(arguments);
}

void ImplicitDampingIntegrator::calcForceBlocks() {
    ForceJacobian jacobian(m_system.getMatterSubsystem(), m_state);
    for (const ForceJacobianSource* source : m_sources) source->addForceJacobian(m_state, jacobian);
    m_D = jacobian.getRowMajorD();
    m_K = jacobian.getRowMajorK();
    m_factoredStep = -1;
    ++m_forceRefreshes;
}

std::vector<LawArgument> ImplicitDampingIntegrator::calcLawArguments(const State& s) const {
    std::vector<LawArgument> arguments;
    for (const LawCornerSource* source : m_cornerSources) source->appendLawArguments(s, arguments);
    return arguments;
}

// The step h from m_state, or shorter to end at the first corner of a stiff branch that the
// laws' arguments, extrapolated linearly from the last step, cross inside it (at least 0.1 h;
// a corner within 0.1 h of the start, mostly the one the last step ended at, is crossed by the
// first step on its branch, getFirstStepFraction).
// At, not past it: past it, the last stage would see the stiff branch the step start's Jacobian
// lacks; at it, the next step's Jacobian (fresh, its central differences straddling the
// corner) has half its slope at least.
double ImplicitDampingIntegrator::calcCornerStep(double h) const {
    const double t0 = m_state.getTime();
    if (m_previousArguments.size() != m_startArguments.size() || !(m_previousArgumentsTime < t0))
        return h;
    std::vector<LawArgument> predicted = m_startArguments;
    const double scale = h / (t0 - m_previousArgumentsTime);
    for (std::size_t i = 0; i < predicted.size(); ++i)
        predicted[i].x += scale * (m_startArguments[i].x - m_previousArguments[i].x);
    const auto first = findFirstCrossing(findCornerCrossings(m_startArguments, predicted, true));
    // A corner at the start (the last step ended at it, to round-off) still cuts the step: a
    // short first step on the stiff branch (measured: fewer realizations than none), 0.1 h on
    // the stop's dissipation band, half the proposal on the less stiff branches.
    if (!first) return h;
    if (first->fraction < kMinShrink) return h * getFirstStepFraction(first->kind);
    return h * first->fraction;
}

void ImplicitDampingIntegrator::factorize(double h) {
    const int nu = m_M.nrow();
    const int nc = m_constraintRows.nrow();
    const int n = nu + nc;
    std::vector<double> W(static_cast<std::size_t>(n * n), 0.0);  // row-major, as D and K
    const double gh = m_gamma * h;
    const double* pM = m_M.getContiguousScalarData();  // column-major; M is symmetric anyway
    for (int i = 0; i < nu; ++i)
        for (int l = 0; l < nu; ++l) {
            const std::size_t at = static_cast<std::size_t>(i * nu + l);
            W[static_cast<std::size_t>(i * n + l)] =
                pM[l * nu + i] + gh * m_D[at] + gh * gh * m_K[at];
        }
    for (int r = 0; r < nc; ++r)
        for (int l = 0; l < nu; ++l) {
            const double g = m_constraintRows(r, l);
            W[static_cast<std::size_t>((nu + r) * n + l)] = g;
            W[static_cast<std::size_t>(l * n + nu + r)] = g;
        }
    m_W.factor(n, std::move(W));
    m_factoredStep = h;
}

// (I - gamma h A)^-1 F for a stage right-hand side F = (F_q, F_u, F_z), A the frozen Jacobian
// [0, N; -M^-1 K N^+, -M^-1 D] of (q, u) (z explicit). Eliminating k_q = F_q + gamma h N k_u:
// (M + gamma h D + gamma^2 h^2 K) k_u = M F_u - gamma h K N^+ F_q with the constraints G k_u = G
// F_u, solved for the change delta = k_u - F_u: W delta + G^T mu = -gamma h D F_u - (gamma h)^2 K
// F_u - gamma h K N^+ F_q, G delta = 0.
Vector ImplicitDampingIntegrator::solveStage(const Vector& F) const {
    const State& s0 = m_state;
    const int nq = s0.getNQ(), nu = s0.getNU();
    const SimTK::SimbodyMatterSubsystem& matter = m_system.getMatterSubsystem();
    const double gh = m_gamma * m_factoredStep;
    const Vector F_u = F(nq, nu);
    Vector w;
    matter.multiplyByNInv(s0, false, F(0, nq), w);
    std::vector<double> rhs(static_cast<std::size_t>(nu + m_constraintRows.nrow()), 0.0);
    std::vector<double> f(static_cast<std::size_t>(nu)), g(static_cast<std::size_t>(nu));
    for (int l = 0; l < nu; ++l) {
        f[l] = F_u[l];
        g[l] = gh * F_u[l] + w[l];
    }
    for (int i = 0; i < nu; ++i) {  // -gh (D F_u + K (gh F_u + w)), on the row-major blocks
        const double* D = &m_D[static_cast<std::size_t>(i * nu)];
        const double* K = &m_K[static_cast<std::size_t>(i * nu)];
        double sum = 0;
        for (int l = 0; l < nu; ++l) sum += D[l] * f[l] + K[l] * g[l];
        rhs[i] = -gh * sum;
    }
    m_W.solve(rhs);
    Vector k = F;
    for (int i = 0; i < nu; ++i) k[nq + i] += rhs[static_cast<std::size_t>(i)];
    Vector Nk;
    matter.multiplyByN(s0, false, k(nq, nu), Nk);
    addScaled(k, gh, Nk);
    return k;
}

double ImplicitDampingIntegrator::calcErrorNorm(const Vector& error) const {
    const State& s = m_state;
    const int nq = s.getNQ(), nu = s.getNU(), nz = s.getNZ();
    const SimTK::SimbodyMatterSubsystem& matter = m_system.getMatterSubsystem();
    // q errors as Simbody scales them: N Wu N^+ dq.
    Vector du, dqw;
    matter.multiplyByNInv(s, false, error(0, nq), du);
    const Vector& wu = s.getUWeights();
    for (int i = 0; i < nu; ++i) du[i] *= wu[i];
    matter.multiplyByN(s, false, du, dqw);
    const double qNorm = calcScaledRMS(Vector(nq, 1.0), dqw);
    const double uNorm = calcScaledRMS(m_uScale, error(nq, nu));
    const double zNorm = calcScaledRMS(m_zScale, error(nq + nu, nz));
    return std::max({qNorm, uNorm, zNorm}) / m_accuracy;
}

// `out` as the step start `start` (made after `startEvents` events) before its t and y are set:
// made from a start after the same number of events, it needs only the start's auto-update
// discrete variables; otherwise (or first) it is a full copy (about a realization's cost).
void ImplicitDampingIntegrator::copyStart(const State& start, long startEvents,
                                          KeptState& out) const {
    if (out.events != startEvents) {
        out.state = start;
        out.events = startEvents;
        return;
    }
    for (const SimTK::DiscreteVarKey& k : m_autoUpdateVariables)
        out.state.updDiscreteVariable(k.first, k.second) =
            start.getDiscreteVariable(k.first, k.second);
}

// The last step's state at time t (its start `start`, made after `startEvents` events) into
// `out`: the Hermite interpolant of its ends, projected and realized to out.stage with the
// start's discrete variables (as the step's stages were), like Simbody's interpolated states.
void ImplicitDampingIntegrator::interpolate(const State& start, long startEvents, double t,
                                            KeptState& out, long RealizationCounts::*purpose) {
    copyStart(start, startEvents, out);
    State& s = out.state;
    s.updTime() = t;
    Vector& y = s.updY();
    const HermiteStep step{m_last.t0,     m_last.t1,     &m_last.y0[0],   &m_last.f0[0],
                           &m_last.y1[0], &m_last.f1[0], m_last.y0.size()};
    calcHermiteInterpolation(step, t, &y[0]);
    projectState(s);
    realizeTo(s, out.stage, purpose);
}

// One step from m_state to time t1 into `kept`; false if its error norm exceeds 1 (then `kept`
// is not finished) unless `anyError`. The ROS34PW2 step is here, the ARK4(3)6L[2]SA step in
// sim/implicit_damping_additive_step.cpp.
bool ImplicitDampingIntegrator::attemptStep(double t1, KeptState& kept, double& errorNorm,
                                            bool anyError) {
    if (m_scheme == ImplicitScheme::Ark436L2SA)
        return attemptAdditiveStep(t1, kept, errorNorm, anyError);
    const State& s0 = m_state;
    const double t0 = s0.getTime();
    const double h = t1 - t0;
    if (h != m_factoredStep) factorize(h);
    const Vector& y0 = s0.getY();
    Vector u[RosenbrockTableau::kStages];
    copyStart(s0, m_events, kept);
    State& out = kept.state;
    for (int i = 0; i < RosenbrockTableau::kStages; ++i) {
        Vector rhs;
        if (i == 0) {
            rhs = s0.getYDot();
        } else {
            Vector y = y0;
            for (int j = 0; j < i; ++j) addScaled(y, kMethod.a[i][j], u[j]);
            realizeStage(out, kMethod.time[i] == 1 ? t1 : t0 + kMethod.time[i] * h, y);
            rhs = out.getYDot();
        }
        for (int j = 0; j < i; ++j) addScaled(rhs, kMethod.c[i][j] / h, u[j]);
        u[i] = solveStage(rhs);
        scale(u[i], m_gamma * h);
    }
    // The stiff filter of the error estimate (Shampine; Hairer and Wanner, Solving ODEs II,
    // IV.8): the estimate through (I - gamma h A)^-1. On a damped mode in its quasi-steady state
    // (the velocity lagging its slow target by a / lambda) an embedded solution that is not
    // L-stable keeps part of that lag whatever h is: unfiltered, the estimate would cap the step
    // at the lag, not at the error. Modes with gamma h |lambda| << 1 are left as they are.
    Vector error(y0.size(), 0.0), y1 = y0;
    for (int j = 0; j < RosenbrockTableau::kStages; ++j) {
        addScaled(error, kMethod.error[j], u[j]);
        addScaled(y1, kMethod.m[j], u[j]);
    }
    return finishAttempt(t1, y1, error, kept, errorNorm, anyError);
}

// A stage's state: time t, y, the prescribed motion, realized to Stage::Acceleration (not
// projected: the stages' constraint errors are of the step's order).
void ImplicitDampingIntegrator::realizeStage(State& s, double t, const Vector& y) {
    s.updTime() = t;
    s.updY() = y;
    m_system.realize(s, Stage::Time);
    m_system.prescribeQ(s);
    m_system.realize(s, Stage::Position);
    m_system.prescribeU(s);
    realize(s, m_attemptStages);
}

// The end of an attempted step to t1 with solution y1 and raw error estimate `error`: the
// estimate's norm after the stiff filter, and, if the step is accepted (or `anyError`, a
// re-taken step), `kept` finished at (t1, y1). The attempt's stage realizations are booked here.
bool ImplicitDampingIntegrator::finishAttempt(double t1, const Vector& y1, const Vector& error,
                                              KeptState& kept, double& errorNorm, bool anyError) {
    errorNorm = calcErrorNorm(solveStage(error));
    State& out = kept.state;
    RealizationCounts& counts = m_realizationCounts;
    const long stages = std::exchange(m_attemptStages, 0);
    if (errorNorm > 1 && !anyError) {
        counts.rejected_stages += stages;
        ++m_rejectedAttempts;
        // `out` holds the last stage, at t1: the corners the attempt crossed.
        m_rejectedCorners.add(findCornerCrossings(m_startArguments, calcLawArguments(out)));
        return false;
    }
    (anyError ? counts.retaken_steps : counts.accepted_stages) += stages;
    out.updTime() = t1;
    out.updY() = y1;
    finishState(out, anyError ? counts.retaken_steps : counts.step_ends);
    return true;
}

// x^(1/(p+1)) for the scheme's error estimate of order h^(p+1).
double ImplicitDampingIntegrator::calcErrorRoot(double x) const {
    return m_scheme == ImplicitScheme::Ros34pw2 ? std::cbrt(x) : std::sqrt(std::sqrt(x));
}

// The accepted step cut back to end at t1 < its end (an event's bracket), into `kept`, and the
// dense output's end with it. Re-taken, not interpolated: at lateral_2gy's events, where the
// muscle forces rise fastest, the interpolant's velocities are 1-3 times the accuracy off
// (error norm; the step's error control bounds its end, not the cubic's inside), the re-taken
// step's own estimate 0.1-0.3, and the state at an event starts what follows (an output's does
// not). Not for a kink: the latch acts only once handled (docs/integrator.md, "Cheaper events").
// A shorter step than an accepted one is kept whatever its error estimate.
void ImplicitDampingIntegrator::retakeStep(double t1, KeptState& kept) {
    double errorNorm = 0;
    attemptStep(t1, kept, errorNorm, true);
    m_last.t1 = t1;
    m_last.y1 = kept.state.getY();
    m_last.f1 = kept.state.getYDot();
}

// All witnesses, in the State's order (by stage), from a State realized to the triggers' highest
// stage (an event's bracket) or further.
Vector ImplicitDampingIntegrator::calcWitnesses(const State& s) const {
    Vector w(s.getNEventTriggers());
    int at = 0;
    for (Stage g = Stage::LowestValid; g <= m_triggerStage; ++g) {
        const Vector& byStage = s.getEventTriggersByStage(g);
        if (byStage.size() > 0) w(at, byStage.size()) = byStage;
        at += byStage.size();
    }
    return w;
}

// The triggers whose sign changed from `before` to `after` in a direction they watch.
std::vector<int> ImplicitDampingIntegrator::findTriggered(const Vector& before,
                                                          const Vector& after) const {
    std::vector<int> triggered;
    for (int i = 0; i < before.size(); ++i) {
        const SimTK::Event::Trigger seen =
            SimTK::Event::classifyTransition(SimTK::sign(before[i]), SimTK::sign(after[i]));
        if (SimTK::Event::maskTransition(seen, m_triggerInfo[i].calcTransitionMask()) !=
            SimTK::Event::NoEventTrigger)
            triggered.push_back(i);
    }
    return triggered;
}

// `kept` is the accepted step from m_state (m_last). If triggers changed sign over it, the
// earliest such time is bracketed on the step's interpolated states (regula falsi on the
// triggered witnesses, kept kBracketBuffer inside the bracket; one realization each, where a
// re-taken step costs four), the step is re-taken once to the bracket's upper end and the
// System's handlers run on its end.
bool ImplicitDampingIntegrator::localizeAndHandleEvents(KeptState& kept) {
    State& end = kept.state;
    Vector wHigh = calcWitnesses(end);
    std::vector<int> triggered = findTriggered(m_witnesses, wHigh);
    if (triggered.empty()) return false;
    double tLow = m_state.getTime(), tHigh = end.getTime();
    Vector wLow = m_witnesses;
    double window = SimTK::Infinity;
    for (int i : triggered)
        window = std::min(window, m_accuracy * m_system.getDefaultTimeScale() *
                                      m_triggerInfo[i].getRequiredLocalizationTimeWindow());
    while (tHigh - tLow > window) {
        const double width = tHigh - tLow;
        double estimate = tHigh;
        for (int i : triggered)
            estimate = std::min(estimate, tLow + width * wLow[i] / (wLow[i] - wHigh[i]));
        estimate =
            std::clamp(estimate, tLow + kBracketBuffer * width, tHigh - kBracketBuffer * width);
        interpolate(m_state, m_events, estimate, m_bracket, &RealizationCounts::event_brackets);
        const Vector w = calcWitnesses(m_bracket.state);
        const std::vector<int> now = findTriggered(m_witnesses, w);
        if (now.empty()) {
            tLow = estimate;
            wLow = w;
        } else {
            tHigh = estimate;
            wHigh = w;
            triggered = now;
        }
    }
    if (tHigh < end.getTime()) retakeStep(tHigh, kept);
    SimTK::Array_<SimTK::EventId> ids;
    for (int i : triggered) ids.push_back(m_triggerInfo[i].getEventId());
    SimTK::HandleEventsResults results;
    m_system.handleEvents(end, SimTK::Event::Cause::Triggered, ids,
                          SimTK::HandleEventsOptions(m_accuracy / 10), results);
    if (results.getExitStatus() == SimTK::HandleEventsResults::Failed)
        throw std::runtime_error("implicit_damping: an event handler failed at t = " +
                                 std::to_string(end.getTime()) + ": " + results.getMessage());
    realize(end, m_realizationCounts.after_events);
    return true;
}

void ImplicitDampingIntegrator::stepTo(double time_s,
                                       const std::function<void(long, double)>& afterStep) {
    if (time_s < m_last.t0)
        throw std::invalid_argument("implicit_damping: stepTo(" + std::to_string(time_s) +
                                    ") before the last step's start " + std::to_string(m_last.t0));
    while (m_state.getTime() < time_s) takeStep(afterStep);
    if (m_state.getTime() == time_s) {
        m_current = &m_state;
        return;
    }
    // m_trial: the step's start
    interpolate(m_trial.state, m_trial.events, time_s, m_output, &RealizationCounts::outputs);
    m_current = &m_output.state;
}

ImplicitDampingWork ImplicitDampingIntegrator::getWork() const {
    return {
        m_realizationCounts, m_partialCounts, m_rejectedAttempts, m_cornerSteps, m_forceRefreshes,
        m_massRefreshes,     m_events};
}

void ImplicitDampingIntegrator::setStopTimes(std::vector<double> times_s) {
    std::sort(times_s.begin(), times_s.end());
    m_stopTimes = std::move(times_s);
}

// The first stop time after t, or the final time.
double ImplicitDampingIntegrator::calcNextStop(double t) const {
    const auto next = std::upper_bound(m_stopTimes.begin(), m_stopTimes.end(), t);
    return next == m_stopTimes.end() ? m_finalTime : std::min(*next, m_finalTime);
}

void ImplicitDampingIntegrator::takeStep(const std::function<void(long, double)>& afterStep) {
    const double t0 = m_state.getTime();
    const double stop = calcNextStop(t0);
    const double remaining = stop - t0;
    double h = std::min(m_hNext, m_maxStep > 0 ? m_maxStep : SimTK::Infinity);
    const bool clipped = h >= remaining;
    if (clipped) h = remaining;
    const double hCorner = calcCornerStep(h);
    const bool cornerCut = hCorner < h;
    h = hCorner;
    double errorNorm = 0;
    bool rejected = false;
    while (!attemptStep(clipped && h == remaining ? stop : t0 + h, m_trial, errorNorm)) {
        rejected = true;
        h *= std::max(kMinShrink, kSafety * calcErrorRoot(1 / errorNorm));
        if (h < kMinStep_s)
            throw std::runtime_error(
                "implicit_damping: step size below 1e-12 s at t = " + std::to_string(t0) + " s");
    }
    const double error = std::max(errorNorm, 1e-10);
    double factor = kSafety * calcErrorRoot(1 / error);
    if (m_previousStep > 0)
        factor = std::min(factor, kSafety * (h / m_previousStep) *
                                      calcErrorRoot(m_previousError / (error * error)));
    factor = std::clamp(factor, kMinShrink, rejected ? 1.0 : kMaxGrowth);
    m_previousStep = h;
    m_previousError = std::max(error, 1e-2);
    // A step cut short to land on a stop time or a corner says nothing against the longer step.
    m_hNext = (clipped && h == remaining) || (cornerCut && !rejected)
                  ? std::max(m_hNext, h * factor)
                  : h * factor;
    if (cornerCut) ++m_cornerSteps;
    ++m_steps;
    const State& end = m_trial.state;
    m_last.t0 = t0;
    m_last.t1 = end.getTime();
    m_last.y0 = m_state.getY();
    m_last.f0 = m_state.getYDot();
    m_last.y1 = end.getY();
    m_last.f1 = end.getYDot();
    const bool handled = localizeAndHandleEvents(m_trial);
    std::swap(m_state, m_trial.state);  // the old start becomes the next trial State
    m_trial.events = m_events;
    if (handled) {
        ++m_events;
        m_previousStep = 0;  // the predictive controller's history ends at a handled event
    }
    prepareStepStart(handled, cornerCut);
    if (afterStep) afterStep(m_steps, m_state.getTime());
}

}  // namespace atb::sim
