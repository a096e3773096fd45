#include "sim/integrator_work.h"

#include <cstdio>

namespace atb::sim {

long RealizationCounts::getTotal() const {
    return accepted_stages + rejected_stages + step_ends + outputs + event_brackets +
           retaken_steps + after_events;
}

namespace {

std::string formatRejections(const IntegratorWork& work, long steps) {
    char line[160];
    std::snprintf(line, sizeof line, "rejected %ld of %ld attempts (%ld by the error test)",
                  work.attempts - steps, work.attempts, work.error_test_failures);
    return line;
}

std::string formatImplicitDamping(const ImplicitDampingWork& w) {
    const RealizationCounts& r = w.realizations;
    const RealizationCounts& p = w.partial_realizations;
    char line[480];
    std::snprintf(line, sizeof line,
                  "; realizations: stages %ld accepted + %ld rejected, step ends %ld, outputs %ld, "
                  "event brackets %ld, re-taken steps %ld, after events %ld; below Acceleration: "
                  "outputs %ld, event brackets %ld; corner steps %ld, refreshes: force Jacobian "
                  "%ld, M %ld; events %ld",
                  r.accepted_stages, r.rejected_stages, r.step_ends, r.outputs, r.event_brackets,
                  r.retaken_steps, r.after_events, p.outputs, p.event_brackets, w.corner_steps,
                  w.force_jacobian_refreshes, w.mass_matrix_refreshes, w.events);
    return line;
}

}  // namespace

std::string describeIntegratorWork(const IntegratorWork& work, long steps) {
    std::string line = formatRejections(work, steps);
    if (work.projections) line += ", projections " + std::to_string(*work.projections);
    if (work.implicit_damping) line += formatImplicitDamping(*work.implicit_damping);
    return line;
}

}  // namespace atb::sim
