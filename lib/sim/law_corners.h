#pragma once
// The corners of the force laws: the values of a law's argument at which the law is continuous
// but its slope jumps (a table's node, a one-sided damper, a contact's onset, a stop, the end of a
// friction's ramp). The implicit-damping integrator (sim/implicit_damping_integrator.h,
// docs/integrator.md "Rejections round") watches the laws' arguments: it counts its step
// attempts by the kinds of corner they crossed, and where a corner starts a stiff branch (a stop,
// a damper switching on: the step start's frozen Jacobian lacks its slope, so a step across it
// is explicit in it and its error jumps) and the argument's trend over the last step puts it
// inside the next, that step ends at it. ATB's laws are not changed: the corners are
// only read.

#include <array>
#include <optional>
#include <vector>

#include "simbody_headers.h"

namespace atb::sim {

enum class CornerKind {
    MuscleDamping,          // f_DE at zero lengthening speed (eq. 4: damps lengthening only)
    MuscleParallelElastic,  // f_PE at zero strain (eq. 2)
    ContactOnset,           // a plane contact's deflection reaching 0
    ContactForceTable,      // a node of the force-deflection table F(d) or of the damping C(d)
    ContactRateTable,       // a node of the rate factor h(ddot) (0: the damper acts while loading)
    ContactFriction,        // the friction's full strength at |v_slip| = v_full
    JointStop,              // a joint's flexure or torsion angle reaching its stop
    JointStopRate,          // the stop's dissipation factor X saturating at |rate| = 0.1 rad/s
    JointCoulomb,           // the joint's Coulomb friction at full strength
};
constexpr int kNumCornerKinds = 9;
const char* getCornerKindName(CornerKind kind);

// The first step on a stiff branch whose corner lies within 0.1 of the step from its start
// (mostly: the last step ended at it), as a fraction of the error controller's proposal (the
// integrator's calcCornerStep): the stop's dissipation band 0.1, the other corners that end
// steps (stop, contact onset, the rate table's nodes) 0.5. Measured on lateral_2gy
// (docs/integrator.md, "Corner steps at loose accuracy"): at 0.1 the band's first steps have a
// median error norm of 0.04, the others' 0.0015 to 0.006.
double getFirstStepFraction(CornerKind kind);

// One law's argument at one instant: its value x, the law's corners in x (sorted, owned by the
// element), whether the law acts there (a contact's rate law out of contact does not) and
// whether its corners start stiff branches, at which the integrator ends its steps.
struct LawArgument {
    CornerKind kind = CornerKind::MuscleDamping;
    double x = 0;
    const std::vector<double>* corners = nullptr;
    bool acting = true;
    bool ends_steps = false;
};

// A force element whose laws have corners.
class LawCornerSource {
public:
    virtual ~LawCornerSource() = default;
    // Appends its laws' arguments, the same ones in the same order for every State of a run
    // (realized to Stage::Velocity at least).
    virtual void appendLawArguments(const SimTK::State& s, std::vector<LawArgument>& out) const = 0;
};

// The corner {0} (one-sided laws, onsets).
const std::vector<double>& getZeroCorner();

// Corners crossed between two States' arguments (the same sources, in the same order): a corner
// strictly between an argument's two values, the law acting at either end (only the arguments
// that end steps if `ending_steps`). `fraction` is where the argument, taken linear in time
// between the ends, meets it: in (0, 1).
struct CornerCrossing {
    double fraction = 1;
    CornerKind kind = CornerKind::MuscleDamping;
};
std::vector<CornerCrossing> findCornerCrossings(const std::vector<LawArgument>& start,
                                                const std::vector<LawArgument>& end,
                                                bool ending_steps = false);
// The earliest of them, if any.
std::optional<CornerCrossing> findFirstCrossing(const std::vector<CornerCrossing>& crossings);

// Counts of step attempts by the kinds of corner they crossed (a diagnostic of the integrator).
struct CornerCounts {
    long attempts = 0;
    long with_crossing = 0;
    std::array<long, kNumCornerKinds> by_kind{};  // attempts that crossed a corner of each kind

    void add(const std::vector<CornerCrossing>& crossings);
};

}  // namespace atb::sim
