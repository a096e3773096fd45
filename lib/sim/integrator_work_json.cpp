#include "sim/integrator_work_json.h"

#include "io/summary_schema.h"

namespace atb::sim {

using io::JsonValue;

namespace {

JsonValue makeRealizationsByPurpose(const RealizationCounts& r) {
    const io::SummaryIntegratorWorkKeys& keys = io::getSummaryIntegratorWorkKeys();
    return JsonValue(JsonValue::Object{{keys.accepted_stages, r.accepted_stages},
                                       {keys.rejected_stages, r.rejected_stages},
                                       {keys.step_ends, r.step_ends},
                                       {keys.outputs, r.outputs},
                                       {keys.event_brackets, r.event_brackets},
                                       {keys.retaken_steps, r.retaken_steps},
                                       {keys.after_events, r.after_events}});
}

}  // namespace

JsonValue makeIntegratorWorkJson(const IntegratorWork& work, long steps) {
    const io::SummaryIntegratorWorkKeys& keys = io::getSummaryIntegratorWorkKeys();
    JsonValue::Object o{{keys.attempts, work.attempts},
                        {keys.rejected_attempts, work.attempts - steps},
                        {keys.error_test_failures, work.error_test_failures}};
    if (work.projections) o.emplace_back(keys.projections, *work.projections);
    if (const std::optional<ImplicitDampingWork>& w = work.implicit_damping) {
        o.emplace_back(keys.realizations_by_purpose, makeRealizationsByPurpose(w->realizations));
        o.emplace_back(keys.partial_realizations_by_purpose,
                       makeRealizationsByPurpose(w->partial_realizations));
        o.emplace_back(keys.corner_steps, w->corner_steps);
        o.emplace_back(keys.force_jacobian_refreshes, w->force_jacobian_refreshes);
        o.emplace_back(keys.mass_matrix_refreshes, w->mass_matrix_refreshes);
        o.emplace_back(keys.events, w->events);
    }
    return JsonValue(std::move(o));
}

}  // namespace atb::sim
