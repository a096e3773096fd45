// The corners of the muscle's laws (sim/law_corners.h): f_DE at zero lengthening speed (eq. 4, or
// the Atb1989 listing's damping, both acting while lengthening only) and f_PE at zero strain
// (eq. 2). A latched muscle exerts no force, so its corners do not act. Neither ends steps: a
// step across them is rejected no more often than one across none (docs/integrator.md).
#include "muscle/muscle_force.h"

namespace atb::muscle {

void MuscleForceImpl::appendLawArguments(const SimTK::State& s,
                                         std::vector<sim::LawArgument>& out) const {
    const MuscleDynamics& d = getDynamics(s);
    const bool acting = !isLatched(s);
    out.push_back({sim::CornerKind::MuscleDamping, d.strain_rate_per_s, &sim::getZeroCorner(),
                   acting, false});
    out.push_back(
        {sim::CornerKind::MuscleParallelElastic, d.strain, &sim::getZeroCorner(), acting, false});
}

}  // namespace atb::muscle
