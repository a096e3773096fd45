#include "sim/law_corners.h"

#include <algorithm>
#include <stdexcept>

namespace atb::sim {

const char* getCornerKindName(CornerKind kind) {
    switch (kind) {
        case CornerKind::MuscleDamping:
            return "muscle f_DE at zero lengthening speed";
        case CornerKind::MuscleParallelElastic:
            return "muscle f_PE at zero strain";
        case CornerKind::ContactOnset:
            return "contact onset";
        case CornerKind::ContactForceTable:
            return "contact force or damping table node";
        case CornerKind::ContactRateTable:
            return "contact rate table node";
        case CornerKind::ContactFriction:
            return "contact friction full strength";
        case CornerKind::JointStop:
            return "joint stop";
        case CornerKind::JointStopRate:
            return "joint stop dissipation factor";
        case CornerKind::JointCoulomb:
            return "joint Coulomb friction full strength";
    }
    return "?";
}

double getFirstStepFraction(CornerKind kind) {
    return kind == CornerKind::JointStopRate ? 0.1 : 0.5;
}

const std::vector<double>& getZeroCorner() {
    static const std::vector<double> zero{0.0};
    return zero;
}

std::vector<CornerCrossing> findCornerCrossings(const std::vector<LawArgument>& start,
                                                const std::vector<LawArgument>& end,
                                                bool ending_steps) {
    if (start.size() != end.size())
        throw std::logic_error("findCornerCrossings: the States report different laws");
    std::vector<CornerCrossing> crossings;
    for (std::size_t i = 0; i < start.size(); ++i) {
        const LawArgument& a = start[i];
        const LawArgument& b = end[i];
        if (!(a.acting || b.acting) || a.x == b.x || (ending_steps && !a.ends_steps)) continue;
        const double low = std::min(a.x, b.x), high = std::max(a.x, b.x);
        const std::vector<double>& corners = *a.corners;
        // The corner nearest to the start's value among those strictly between the ends.
        const auto first = std::upper_bound(corners.begin(), corners.end(), low);
        const auto last = std::lower_bound(corners.begin(), corners.end(), high);
        if (first >= last) continue;
        const double corner = b.x > a.x ? *first : *(last - 1);
        crossings.push_back({(corner - a.x) / (b.x - a.x), a.kind});
    }
    return crossings;
}

std::optional<CornerCrossing> findFirstCrossing(const std::vector<CornerCrossing>& crossings) {
    if (crossings.empty()) return std::nullopt;
    return *std::min_element(
        crossings.begin(), crossings.end(),
        [](const CornerCrossing& l, const CornerCrossing& r) { return l.fraction < r.fraction; });
}

void CornerCounts::add(const std::vector<CornerCrossing>& crossings) {
    ++attempts;
    if (crossings.empty()) return;
    ++with_crossing;
    std::array<bool, kNumCornerKinds> seen{};
    for (const CornerCrossing& c : crossings) seen[static_cast<int>(c.kind)] = true;
    for (int k = 0; k < kNumCornerKinds; ++k) by_kind[k] += seen[k] ? 1 : 0;
}

}  // namespace atb::sim
